#include "aloft/core/file_checks.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace aloft::files {
namespace {

std::string kind_problem(mode_t mode) {
  if (S_ISDIR(mode)) return "cannot read: is a directory";
  if (S_ISFIFO(mode)) return "cannot read: is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode)) return "cannot read: is a character device, not a regular file";
  if (S_ISBLK(mode)) return "cannot read: is a block device, not a regular file";
  if (S_ISSOCK(mode)) return "cannot read: is a socket, not a regular file";
  return "cannot read: not a regular file";
}

std::string open_problem(int error, const std::string& path) {
  if (error == ENOENT || error == ENOTDIR) return "cannot open: no such file";
  if (error == EACCES || error == EPERM) return "cannot open: permission denied or unreadable";
  // A socket does not open (ENXIO); say what it is rather than what open(2) says.
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
    return kind_problem(status.st_mode);
  return std::string("cannot open: ") + std::strerror(error);
}

std::uint32_t big_endian_32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::uint64_t big_endian_64(const std::uint8_t* p) {
  return (std::uint64_t{big_endian_32(p)} << 32) | big_endian_32(p + 4);
}

}  // namespace

RegularFile::RegularFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO would otherwise wait for a writer; a regular file ignores it.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) {
    problem_ = open_problem(errno, path);
    return;
  }
  struct stat status {};
  if (::fstat(fd_, &status) != 0) {
    problem_ = std::string("cannot read: ") + std::strerror(errno);
  } else if (!S_ISREG(status.st_mode)) {
    problem_ = kind_problem(status.st_mode);
  } else {
    size_bytes_ = static_cast<std::uint64_t>(status.st_size);
    return;
  }
  ::close(fd_);
  fd_ = -1;
}

RegularFile::~RegularFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<std::size_t> RegularFile::read(std::span<char> buffer) {
  if (fd_ < 0) return std::nullopt;
  std::size_t filled = 0;
  while (filled < buffer.size()) {
    const ssize_t got = ::read(fd_, buffer.data() + filled, buffer.size() - filled);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return std::nullopt;
    if (got == 0) break;
    filled += static_cast<std::size_t>(got);
  }
  return filled;
}

std::optional<std::string> not_regular_file(const std::string& path) {
  const RegularFile file(path);
  if (file.ok()) return std::nullopt;
  return file.problem();
}

LogEventCheck check_log_event_header(std::span<const std::uint8_t> bytes,
                                     std::uint64_t bytes_left) {
  LogEventCheck check;
  if (bytes.size() < kLogEventHeaderBytes || bytes_left < kLogEventHeaderBytes) {
    check.problem = "has a truncated header (" + std::to_string(bytes_left) + " byte(s) left)";
    return check;
  }
  if (big_endian_32(bytes.data()) != kLogSyncWord) {
    check.problem = "has no sync word (not an event)";
    return check;
  }
  LogEventHeader header;
  header.event_number = static_cast<std::int64_t>(big_endian_64(bytes.data() + 4));
  header.utime = static_cast<std::int64_t>(big_endian_64(bytes.data() + 12));
  header.channel_bytes = static_cast<std::int32_t>(big_endian_32(bytes.data() + 20));
  header.data_bytes = static_cast<std::int32_t>(big_endian_32(bytes.data() + 24));
  const std::uint64_t body_left = bytes_left - kLogEventHeaderBytes;
  if (header.channel_bytes < 1 || header.channel_bytes > kMaxLogChannelBytes) {
    check.problem = "has a channel name of " + std::to_string(header.channel_bytes) +
                    " bytes (1 to " + std::to_string(kMaxLogChannelBytes) + " allowed)";
  } else if (header.data_bytes < 0) {
    check.problem = "has a negative data length (" + std::to_string(header.data_bytes) + ")";
  } else if (static_cast<std::uint64_t>(header.channel_bytes) +
                 static_cast<std::uint64_t>(header.data_bytes) >
             body_left) {
    check.problem = "claims " + std::to_string(header.channel_bytes) + " + " +
                    std::to_string(header.data_bytes) + " bytes of channel and data, but " +
                    std::to_string(body_left) + " are left in the file";
  } else {
    check.header = header;
  }
  return check;
}

LogEventCheck check_next_log_event(std::FILE* file, std::uint64_t file_size_bytes) {
  const off_t at = ::ftello(file);
  if (at < 0) return {std::nullopt, "cannot be located in the file"};
  std::array<std::uint8_t, kLogEventHeaderBytes> bytes{};
  const std::size_t got = std::fread(bytes.data(), 1, bytes.size(), file);
  std::clearerr(file);  // a short read at the end is the check's to report, not liblcm's
  ::fseeko(file, at, SEEK_SET);
  const std::uint64_t offset = static_cast<std::uint64_t>(at);
  const std::uint64_t left = file_size_bytes > offset ? file_size_bytes - offset : 0;
  return check_log_event_header({bytes.data(), got}, left);
}

}  // namespace aloft::files
