// lib/core/file_checks.*: a file that is not a regular one is refused without blocking, and an
// lcm-logger event header is checked against what is left of the file (issue 15: a FIFO hung
// aloftd, aloft-sim and aloft-plot; an event claiming 2 GiB crashed liblcm's reader).
#include "aloft/core/file_checks.hpp"

#include "aloft/config/config.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace aloft::files {
namespace {

// A fresh directory of this test's own, removed at the end.
class FileChecks : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aloft_file_checks_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string fifo() const {
    const std::string path = (dir_ / "fifo").string();
    if (!std::filesystem::exists(path)) {
      EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
    }
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(FileChecks, AFifoIsRefusedWithoutWaitingForAWriter) {
  // Before the fix this open blocked for ever: the test would never return.
  EXPECT_EQ(not_regular_file(fifo()), "cannot read: is a FIFO (named pipe), not a regular file");
}

TEST_F(FileChecks, DevicesDirectoriesAndSocketsAreRefused) {
  EXPECT_EQ(not_regular_file("/dev/zero"),
            "cannot read: is a character device, not a regular file");
  EXPECT_EQ(not_regular_file("/dev/null"),
            "cannot read: is a character device, not a regular file");
  EXPECT_EQ(not_regular_file(dir_.string()), "cannot read: is a directory");
  EXPECT_EQ(not_regular_file((dir_ / "none").string()), "cannot open: no such file");
  const std::string socket_path = (dir_ / "socket").string();
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, socket_path.c_str(), sizeof address.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(not_regular_file(socket_path), "cannot read: is a socket, not a regular file");
  ::close(fd);
}

TEST_F(FileChecks, ARegularFileIsReadWhole) {
  const std::string path = (dir_ / "file").string();
  std::ofstream(path) << "abc";
  EXPECT_EQ(not_regular_file(path), std::nullopt);
  RegularFile file(path);
  ASSERT_TRUE(file.ok()) << file.problem();
  EXPECT_EQ(file.size_bytes(), 3u);
  std::array<char, 8> buffer{};
  EXPECT_EQ(file.read(buffer), 3u);
  EXPECT_EQ(std::string(buffer.data(), 3), "abc");
}

TEST_F(FileChecks, TheLoadersRefuseAFifoWithTheirLocatedMessage) {
  const ScenarioLoadResult scenario = load_scenario_file(fifo());
  ASSERT_EQ(scenario.errors.size(), 1u);
  EXPECT_EQ(scenario.errors[0].to_string(),
            fifo() + ": cannot read: is a FIFO (named pipe), not a regular file");
  const ConfigResult config = load_config_file(fifo());
  ASSERT_EQ(config.errors.size(), 1u);
  EXPECT_EQ(config.errors[0].reason, "cannot read: is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(load_config_file("/dev/zero").errors.at(0).reason,
            "cannot read: is a character device, not a regular file");
}

// A header as liblcm writes one.
std::vector<std::uint8_t> header(std::uint32_t sync, std::int32_t channel_bytes,
                                 std::int32_t data_bytes) {
  std::vector<std::uint8_t> bytes;
  const auto put32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
      bytes.push_back(static_cast<std::uint8_t>(v >> shift));
  };
  put32(sync);
  put32(0), put32(7);        // event number 7
  put32(0), put32(1000000);  // utime 1 s
  put32(static_cast<std::uint32_t>(channel_bytes));
  put32(static_cast<std::uint32_t>(data_bytes));
  return bytes;
}

TEST(LogEventHeader, AnEventThatFitsTheFileIsRead) {
  const LogEventCheck check = check_log_event_header(header(kLogSyncWord, 13, 100), 28 + 113);
  ASSERT_TRUE(check.header.has_value()) << check.problem;
  EXPECT_EQ(check.header->event_number, 7);
  EXPECT_EQ(check.header->utime, 1000000);
  EXPECT_EQ(check.header->channel_bytes, 13);
  EXPECT_EQ(check.header->data_bytes, 100);
}

TEST(LogEventHeader, AnEventClaimingMoreThanTheFileHoldsIsRefused) {
  const LogEventCheck two_gib = check_log_event_header(header(kLogSyncWord, 13, 0x7fffffff), 200);
  EXPECT_FALSE(two_gib.header.has_value());
  EXPECT_EQ(two_gib.problem,
            "claims 13 + 2147483647 bytes of channel and data, but 172 are left in the file");
  EXPECT_FALSE(check_log_event_header(header(kLogSyncWord, 13, 101), 28 + 113).header);
  EXPECT_EQ(check_log_event_header(header(kLogSyncWord, 13, -1), 1000).problem,
            "has a negative data length (-1)");
  EXPECT_EQ(check_log_event_header(header(kLogSyncWord, 0, 1), 1000).problem,
            "has a channel name of 0 bytes (1 to 999 allowed)");
  EXPECT_EQ(check_log_event_header(header(kLogSyncWord, 1000, 1), 5000).problem,
            "has a channel name of 1000 bytes (1 to 999 allowed)");
  EXPECT_EQ(check_log_event_header(header(0x12345678, 13, 1), 1000).problem,
            "has no sync word (not an event)");
  EXPECT_EQ(check_log_event_header(header(kLogSyncWord, 13, 1), 10).problem,
            "has a truncated header (10 byte(s) left)");
}

}  // namespace
}  // namespace aloft::files
