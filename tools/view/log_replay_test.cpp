// LogReplay: which events a move of the head passes, seeks both ways, and the end of the log;
// load_log on real lcm-logger-format files and on bad ones.
#include "log_replay.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace aloft::view {
namespace {

std::vector<LogEvent> events_at(std::initializer_list<double> seconds) {
  std::vector<LogEvent> events;
  for (const double s : seconds) {
    events.push_back({1'000'000 + static_cast<std::int64_t>(s * 1e6), "C", {1, 2, 3}});
  }
  return events;
}

std::vector<double> times(const std::vector<const LogEvent*>& passed) {
  std::vector<double> out;
  for (const LogEvent* e : passed) out.push_back(static_cast<double>(e->utime - 1'000'000) * 1e-6);
  return out;
}

TEST(LogReplay, PlayingPassesTheEventsUpToTheHead) {
  LogReplay replay(events_at({0.0, 0.5, 1.0, 2.0}));
  EXPECT_DOUBLE_EQ(replay.duration_s(), 2.0);
  EXPECT_EQ(times(replay.advance(0.0)), std::vector<double>({0.0}));
  EXPECT_EQ(times(replay.advance(0.75)), std::vector<double>({0.5}));
  replay.set_speed(2.0);
  EXPECT_EQ(times(replay.advance(0.25)), std::vector<double>({1.0}));  // head 1.25
  EXPECT_TRUE(replay.playing());
  EXPECT_EQ(times(replay.advance(10.0)), std::vector<double>({2.0}));
  EXPECT_FALSE(replay.playing());  // paused at the end
  EXPECT_DOUBLE_EQ(replay.position_s(), 2.0);
}

TEST(LogReplay, PausedTheHeadStaysAndASeekBackwardsStartsOver) {
  LogReplay replay(events_at({0.0, 1.0, 2.0, 3.0}));
  replay.advance(2.5);
  replay.pause();
  EXPECT_TRUE(replay.advance(5.0).empty());
  EXPECT_DOUBLE_EQ(replay.position_s(), 2.5);
  EXPECT_FALSE(replay.seek(2.9));  // forwards: only what lies between
  EXPECT_TRUE(replay.advance(0.0).empty());
  EXPECT_TRUE(replay.seek(1.5));  // backwards: from the beginning
  EXPECT_EQ(times(replay.advance(0.0)), std::vector<double>({0.0, 1.0}));
  EXPECT_FALSE(replay.seek(99.0));
  EXPECT_DOUBLE_EQ(replay.position_s(), 3.0);  // clamped
  EXPECT_TRUE(replay.seek(-5.0));
  EXPECT_DOUBLE_EQ(replay.position_s(), 0.0);
}

std::string temporary(const std::string& name) {
  const std::string file = name + "-" + std::to_string(getpid());
  return (std::filesystem::temp_directory_path() / file).string();
}

TEST(LoadLog, ReadsWhatLcmsLogWriterWrote) {
  const std::string path = temporary("view-log.lcmlog");
  {
    lcm::LogFile out(path, "w");
    ASSERT_TRUE(out.good());
    for (int i = 0; i < 3; ++i) {
      std::uint8_t bytes[2] = {static_cast<std::uint8_t>(i), 9};
      lcm::LogEvent event;
      event.eventnum = i;
      event.timestamp = 100 + i;
      event.channel = "ALOFT_SCORE";
      event.datalen = 2;
      event.data = bytes;
      ASSERT_EQ(out.writeEvent(&event), 0);
    }
  }
  const LoadedLog loaded = load_log(path);
  EXPECT_TRUE(loaded.error.empty()) << loaded.error;
  ASSERT_EQ(loaded.events.size(), 3u);
  EXPECT_EQ(loaded.events[2].utime, 102);
  EXPECT_EQ(loaded.events[2].channel, "ALOFT_SCORE");
  EXPECT_EQ(loaded.events[2].data, std::vector<std::uint8_t>({2, 9}));
  std::remove(path.c_str());
}

TEST(LoadLog, AMissingOrForeignFileIsAnErrorNamingIt) {
  EXPECT_NE(load_log("/nonexistent/x.lcmlog").error.find("/nonexistent/x.lcmlog: cannot open"),
            std::string::npos);
  const std::string path = temporary("view-not-a-log.txt");
  std::ofstream(path) << "this is not an LCM log\n";
  const LoadedLog loaded = load_log(path);
  EXPECT_TRUE(loaded.events.empty());
  EXPECT_NE(loaded.error.find(path), std::string::npos);
  std::remove(path.c_str());
}

TEST(LoadLog, AnEventClaimingTwoGibibytesStopsTheReadingWithANote) {
  // liblcm's reader crashed on this event (issue 15): it is checked against the file first.
  const std::string path = temporary("view-two-gib.lcmlog");
  {
    lcm::LogFile out(path, "w");
    ASSERT_TRUE(out.good());
    std::uint8_t bytes[2] = {1, 2};
    lcm::LogEvent event;
    event.eventnum = 0;
    event.timestamp = 100;
    event.channel = "C";
    event.datalen = 2;
    event.data = bytes;
    ASSERT_EQ(out.writeEvent(&event), 0);
  }
  const auto first_size = std::filesystem::file_size(path);
  {
    // sync, event 1, utime 0, channel 1 byte, data 0x7fffffff bytes; then "C" and 3 bytes.
    const unsigned char header[] = {0xED, 0xA1, 0xDA, 0x01, 0,    0,    0,   0, 0, 0, 0,
                                    1,    0,    0,    0,    0,    0,    0,   0, 0, 0, 0,
                                    0,    1,    0x7f, 0xff, 0xff, 0xff, 'C', 1, 2, 3};
    std::ofstream(path, std::ios::binary | std::ios::app)
        .write(reinterpret_cast<const char*>(header), sizeof header);
  }
  const LoadedLog loaded = load_log(path);
  EXPECT_TRUE(loaded.error.empty()) << loaded.error;
  EXPECT_EQ(loaded.events.size(), 1u);
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_EQ(loaded.notes[0], path + ": event 2 at byte " + std::to_string(first_size) + " of " +
                                 std::to_string(first_size + 32) +
                                 " claims 1 + 2147483647 bytes of channel and data, but 4 are "
                                 "left in the file; replayed: the 1 event(s) before it");
  std::remove(path.c_str());
}

TEST(LoadLog, AFifoADeviceAndADirectoryAreRefusedWithoutBlocking) {
  const std::string fifo = temporary("view-log.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Before the fix the FIFO blocked in fopen, and /dev/zero was scanned for ever.
  EXPECT_EQ(load_log(fifo).error,
            fifo + ": cannot read: is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(load_log("/dev/zero").error,
            "/dev/zero: cannot read: is a character device, not a regular file");
  const std::string directory = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(load_log(directory).error, directory + ": cannot read: is a directory");
  std::remove(fifo.c_str());
}

}  // namespace
}  // namespace aloft::view
