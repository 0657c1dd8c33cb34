// The episode picture (tools/plot/episode_picture.*): the traced episode is the bench's own (same
// value as run_episode without a trace), sampled to its end, and drawn at the asked size with the
// buildings in their colour where they are (over the camera footprints); the SVG has the asked
// size; a daemon run is read back from its LCM log.
#include "episode_picture.hpp"
#include "log_reading.hpp"
#include "picture_test_support.hpp"
#include "world_picture.hpp"

#include "aloft/config/config.hpp"
#include "aloft/config/episode_options.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"
#include "bus_key.hpp"
#include "lcm_codec.hpp"
#include "signature.hpp"
#include "signed_bus.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace aloft::plot {
namespace {

using testing::kScenarios;
using testing::kWork;
using testing::Png;

TEST(PlotEpisode, TheTracedEpisodeIsTheBenchsAndIsDrawn) {
  const ScenarioLoadResult loaded = load_scenario_file(kScenarios + "default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const EpisodeScene scene = episode_scene(*loaded.scenario, 2);
  // Tracing reads, never draws: the same episode bit for bit.
  EXPECT_EQ(scene.result.value,
            run_episode(*loaded.scenario, episode_options(AloftConfig{}), 2).value);
  ASSERT_GT(scene.trace.steps.size(), 10u);
  EXPECT_EQ(scene.trace.steps.back().time_s, scene.result.sim_time_s);
  EXPECT_EQ(scene.trace.steps.back().score.value(), scene.result.value);
  const std::string file = kWork + "/episode.png";
  Canvas canvas(file, 900, 640);
  episode_picture(canvas, scene);

  const Png image(file);
  ASSERT_NO_FATAL_FAILURE(testing::expect_png(image, 900, 640));
  // Buildings are drawn over the footprints; only agents' tracks can cross them.
  EXPECT_EQ(testing::expect_buildings_drawn(image, canvas, scene.scenario.mission), 4);
  {
    Canvas svg(kWork + "/episode.svg", 700, 500);
    episode_picture(svg, scene);
  }
  testing::expect_svg(kWork + "/episode.svg", 700, 500);
}

TEST(PlotEpisode, ADaemonRunIsReadBackFromItsLcmLog) {
  const ScenarioLoadResult loaded = load_scenario_file(kScenarios + "default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const std::string file = kWork + "/run.lcmlog";
  {
    lcm::LogFile log(file, "w");
    ASSERT_TRUE(log.good());
    testing::write_event(log, "ALOFT_VEHICLE_STATE",
                         bridge::to_message(bridge::VehicleState{}, 1));  // too early
    testing::write_event(log, "ALOFT_MISSION", bridge::to_message(loaded.scenario->mission, 1));
    for (int k = 1; k <= 40; ++k) {  // 2 s of states at 20 Hz along x
      bridge::VehicleState state;
      state.time_s = 0.05 * k;
      state.position = {10.0 + k, 10.0};
      testing::write_event(log, "ALOFT_VEHICLE_STATE", bridge::to_message(state, 1));
      // The daemon's status after 0.5, 1.0 and 1.5 s: nominal, hovering, nominal again.
      if (k % 10 == 0 && k < 40) {
        status_t status{};
        status.failsafe_code = status_t::FAILSAFE_NONE;
        if (k == 20) status.failsafe_code = status_t::FAILSAFE_VEHICLE_STALE;
        status.failsafe_state = k == 20 ? "vehicle_stale: vehicle state 0.6 s old" : "nominal";
        testing::write_event(log, "ALOFT_STATUS", status);
      }
    }
    bridge::ScoreReport report;
    report.time_s = 2.0;
    report.score = {0.4, 0.0, 50.0, 0.0};
    report.classified_targets = 1;
    testing::write_event(log, "ALOFT_SCORE", bridge::to_message(report, 1));
    // Bad events, each skipped and counted: a state outside the world, a score that does not
    // decode.
    bridge::VehicleState far;
    far.time_s = 2.05;
    far.position = {1e6, 10.0};
    testing::write_event(log, "ALOFT_VEHICLE_STATE", bridge::to_message(far, 1));
    lcm::LogEvent garbage;
    garbage.eventnum = 0;
    garbage.timestamp = 0;
    garbage.channel = "ALOFT_SCORE";
    std::uint8_t bytes[5] = {1, 2, 3, 4, 5};
    garbage.datalen = 5;
    garbage.data = bytes;
    ASSERT_EQ(log.writeEvent(&garbage), 0);
  }
  const std::size_t whole = testing::read_all(file).size();
  {
    // A last event cut off mid-write, as when lcm-logger is killed: its sync word and half a
    // header.
    std::ofstream tail(file, std::ios::binary | std::ios::app);
    const unsigned char cut[] = {0xED, 0xA1, 0xDA, 0x01, 0, 0, 0, 0, 0, 0};
    tail.write(reinterpret_cast<const char*>(cut), sizeof cut);
  }
  EpisodeScene scene = episode_scene_from_log(file);
  ASSERT_EQ(scene.notes.size(), 4u);
  EXPECT_EQ(scene.notes[0], "1 event(s) before the first valid ALOFT_MISSION, not drawn");
  scene.notes.erase(scene.notes.begin());
  EXPECT_EQ(scene.notes[0],
            "ALOFT_SCORE: 1 event(s) skipped, the last: 5 bytes, too few for a score_t's "
            "fingerprint");
  EXPECT_EQ(scene.notes[1].rfind("ALOFT_VEHICLE_STATE: 1 event(s) skipped, the last: ", 0), 0u)
      << scene.notes[1];
  EXPECT_EQ(scene.notes[2],
            "the log cannot be read on from byte " + std::to_string(whole) + " of " +
                std::to_string(whole + 10) +
                ": its event 49 has a truncated header (10 byte(s) left); drawn: the 48 event(s) "
                "before it");
  EXPECT_EQ(scene.scenario.mission.name, loaded.scenario->mission.name);
  ASSERT_EQ(scene.failsafes.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.failsafes[0].begin_s, 1.0);
  EXPECT_DOUBLE_EQ(scene.failsafes[0].end_s, 1.5);
  EXPECT_EQ(scene.failsafes[0].state, "vehicle_stale: vehicle state 0.6 s old");
  // Sampled every 0.5 s from the first state after the mission (0.05 s), and the last one.
  ASSERT_EQ(scene.trace.steps.size(), 5u);
  EXPECT_DOUBLE_EQ(scene.trace.steps.front().time_s, 0.05);
  EXPECT_EQ(scene.trace.steps.back().vehicle, Vec2(50.0, 10.0));
  EXPECT_DOUBLE_EQ(scene.result.value, 49.6);
  EXPECT_EQ(scene.result.classified, 1);
  EXPECT_THROW(episode_scene_from_log(kWork + "/none.lcmlog"), std::invalid_argument);
}

// An event header as lcm-logger writes one (big-endian): sync, event number, utime, lengths.
std::string event_header(std::int64_t number, std::int32_t channel_bytes, std::int32_t data_bytes) {
  std::string bytes;
  const auto put = [&](std::uint64_t value, int size) {
    for (int shift = 8 * (size - 1); shift >= 0; shift -= 8)
      bytes.push_back(static_cast<char>((value >> shift) & 0xff));
  };
  put(0xEDA1DA01, 4);
  put(static_cast<std::uint64_t>(number), 8);
  put(0, 8);
  put(static_cast<std::uint32_t>(channel_bytes), 4);
  put(static_cast<std::uint32_t>(data_bytes), 4);
  return bytes;
}

TEST(PlotLog, AnEventClaimingTwoGibibytesIsReportedNotRead) {
  // liblcm's reader crashed on this event (issue 15): it is checked against the file first.
  const ScenarioLoadResult loaded = load_scenario_file(kScenarios + "default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const std::string file = kWork + "/unit-two-gib.lcmlog";
  {
    lcm::LogFile log(file, "w");
    ASSERT_TRUE(log.good());
    testing::write_event(log, "ALOFT_MISSION", bridge::to_message(loaded.scenario->mission, 1));
  }
  const std::size_t whole = testing::read_all(file).size();
  std::ofstream(file, std::ios::binary | std::ios::app)
      << event_header(1, 11, 0x7fffffff) << "ALOFT_SCORE" << std::string(64, '\0');
  std::vector<std::string> notes;
  long events = 0;
  read_log(
      file, [&](const lcm::LogEvent&) { ++events; }, notes);
  EXPECT_EQ(events, 1);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "the log cannot be read on from byte " + std::to_string(whole) + " of " +
                          std::to_string(whole + 28 + 11 + 64) +
                          ": its event 2 claims 11 + 2147483647 bytes of channel and data, but 75 "
                          "are left in the file; drawn: the 1 event(s) before it");
  // With nothing before it, the picture's own refusal says why as well.
  const std::string first = kWork + "/unit-two-gib-first.lcmlog";
  std::ofstream(first, std::ios::binary) << event_header(0, 11, 0x7fffffff) << "ALOFT_SCORE";
  try {
    episode_scene_from_log(first);
    ADD_FAILURE() << "an unreadable log was drawn";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(first + ": no valid ALOFT_MISSION"), std::string::npos) << message;
    EXPECT_NE(message.find("its event 1 claims 11 + 2147483647 bytes"), std::string::npos)
        << message;
  }
}

TEST(PlotLog, AFifoADeviceAndADirectoryAreRefusedWithoutBlocking) {
  const std::string fifo = kWork + "/unit-log.fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto refusal = [](const std::string& path) {
    std::vector<std::string> notes;
    try {
      read_log(
          path, [](const lcm::LogEvent&) {}, notes);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("read");
  };
  // Before the fix, the FIFO blocked in fopen and /dev/zero was scanned for ever.
  EXPECT_EQ(refusal(fifo), fifo + ": cannot read: is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(refusal("/dev/zero"),
            "/dev/zero: cannot read: is a character device, not a regular file");
  EXPECT_EQ(refusal(kWork), kWork + ": cannot read: is a directory");
  std::remove(fifo.c_str());
}

// A signed bus's log: read_log cuts each record's trailer (bus/signature.hpp) and the codec then
// takes the payload exactly; a record with a byte more after its trailer has no trailer to cut and
// is skipped for its trailing bytes.
TEST(PlotLog, SignedRecordsDecodeWithoutTheirTrailer) {
  const std::string file = kWork + "/signed.lcmlog";
  std::array<std::uint8_t, bus::kKeySize_bytes> key_bytes{};
  key_bytes.fill(7);
  const bus::BusKey key(key_bytes);
  bridge::VehicleState state;
  state.time_s = 1.5;
  state.position = {12.0, 34.0};
  const std::vector<std::uint8_t> payload = bus::encode(bridge::to_message(state, 1));
  std::vector<std::uint8_t> signed_bytes = payload;
  bus::append_signature(signed_bytes, "ALOFT_VEHICLE_STATE", key, {bus::kLinkAloftSim, 1});
  std::vector<std::uint8_t> longer = signed_bytes;
  longer.push_back(0);
  {
    lcm::LogFile log(file, "w");
    ASSERT_TRUE(log.good());
    for (std::vector<std::uint8_t>* bytes : {&signed_bytes, &longer}) {
      lcm::LogEvent event;
      event.eventnum = 0;
      event.timestamp = 0;
      event.channel = "ALOFT_VEHICLE_STATE";
      event.datalen = static_cast<std::int32_t>(bytes->size());
      event.data = bytes->data();
      ASSERT_EQ(log.writeEvent(&event), 0);
    }
  }
  SkipCounts skipped;
  std::vector<vehicle_state_t> states;
  std::vector<std::string> notes;
  read_log(
      file,
      [&](const lcm::LogEvent& event) {
        if (auto message = skipped.decoded<vehicle_state_t>(event)) states.push_back(*message);
      },
      notes);
  EXPECT_TRUE(notes.empty());
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].x_m, 12.0);
  EXPECT_EQ(states[0].y_m, 34.0);
  skipped.report(notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "ALOFT_VEHICLE_STATE: 1 event(s) skipped, the last: " +
                          std::to_string(bus::kTrailerSize_bytes + 1) +
                          " trailing bytes after a vehicle_state_t");
}

}  // namespace
}  // namespace aloft::plot
