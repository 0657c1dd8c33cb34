// The checks every aloft program makes of a file it is given before reading it (issue 15): that it
// is a regular file, and, for an lcm-logger file, that each event's header fits what is left of
// the file. Shared by the scenario and config loaders (yaml_reading's read_capped_file),
// aloft-plot, aloft-view --log and aloft-bench's CSV inputs, so that none blocks on a FIFO,
// reads /dev/zero for ever or hands liblcm an event that claims 2 GiB.
//
// Pure functions of their arguments (the one file named, opened without blocking and closed
// again); any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>

namespace aloft::files {

// Why the file at `path` cannot be read as a regular file, or nothing when it can. It is opened
// O_RDONLY | O_NONBLOCK (a FIFO's plain open waits for a writer for ever) and fstat'ed:
// "cannot open: no such file", "cannot open: permission denied or unreadable",
// "cannot read: is a directory", "cannot read: is a FIFO (named pipe), not a regular file",
// "cannot read: is a character device, not a regular file" (/dev/zero, /dev/null), likewise a
// block device or a socket.
std::optional<std::string> not_regular_file(const std::string& path);

// A regular file opened for reading, or why not (not_regular_file's reasons). Owns the descriptor.
class RegularFile {
 public:
  explicit RegularFile(const std::string& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  bool ok() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  std::uint64_t size_bytes() const { return size_bytes_; }
  // Reads up to `buffer.size()` bytes; returns how many (0 at the end), or nothing on an I/O error.
  std::optional<std::size_t> read(std::span<char> buffer);

 private:
  int fd_ = -1;
  std::string problem_;
  std::uint64_t size_bytes_ = 0;
};

// ---- lcm-logger files ----

// An event's header in an lcm-logger file, as liblcm writes it (all big-endian): the sync word
// 0xEDA1DA01, the event number (int64), the timestamp (int64, µs), the channel's length (int32)
// and the data's (int32); the channel's bytes and the data follow.
inline constexpr std::size_t kLogEventHeaderBytes = 28;
inline constexpr std::uint32_t kLogSyncWord = 0xEDA1DA01;
// liblcm's own bound on a channel name (lcm_eventlog_read_next_event refuses 1000 and more).
inline constexpr std::int32_t kMaxLogChannelBytes = 999;

struct LogEventHeader {
  std::int64_t event_number = 0;
  std::int64_t utime = 0;
  std::int32_t channel_bytes = 0;
  std::int32_t data_bytes = 0;
};

struct LogEventCheck {
  std::optional<LogEventHeader> header;  // set when the event fits the file
  // Otherwise what is wrong with the event, to follow "event N at byte B": "claims 13 +
  // 2147483647 bytes of channel and data, but 172 are left in the file", "has a truncated
  // header (10 byte(s) left)", "has no sync word (not an event)", ...
  std::string problem;
};

// Checks the header at the start of `bytes` (at least kLogEventHeaderBytes of them) of an event
// whose header and body have `bytes_left` bytes of the file from its first byte on: the sync word,
// a channel length in 1..kMaxLogChannelBytes, a data length >= 0, and both within what is left.
LogEventCheck check_log_event_header(std::span<const std::uint8_t> bytes, std::uint64_t bytes_left);

// check_log_event_header of the event at `file`'s position, in a file of `file_size_bytes`; the
// position is left where it was, so that liblcm's lcm_eventlog_read_next_event (lcm::LogFile's
// readNextEvent, on the same FILE) reads next the event that was checked.
LogEventCheck check_next_log_event(std::FILE* file, std::uint64_t file_size_bytes);

}  // namespace aloft::files
