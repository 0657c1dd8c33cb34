// aloft-view as a user meets it: a real process on a real LCM bus, read over HTTP. What is
// published comes back in GET /state and GET /events with the same values; garbage is counted
// and the view keeps going; clients that vanish are forgotten; aloftd and aloft-sim may restart
// under it; a recorded log replays with pause and seek.
#include "hil_support.hpp"
#include "lcm_codec.hpp"

#include "aloft/mission_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <regex>
#include <string>

namespace aloft::hil {
namespace {

using nlohmann::json;

const std::string kSource = ALOFT_SOURCE_DIR;
const std::string kWork = VIEW_WORK_DIR;

template <typename T>
std::vector<std::uint8_t> encoded(const T& message) {
  return bus::encode(message);
}

std::string url_for(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

// aloft-view on a free HTTP port; `port()` is what it printed.
class View {
 public:
  View(const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> argv{ALOFT_VIEW_PATH, "--http", "127.0.0.1:0", "--max-runtime", "300"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_ = std::make_unique<ChildProcess>(argv, kWork + "/" + name);
    const std::regex serving("serving http://127\\.0\\.0\\.1:([0-9]+)/");
    BusProbe::wait_for(
        [&] {
          std::smatch match;
          const std::string out = process_->stdout_text();
          if (!std::regex_search(out, match, serving)) return false;
          port_ = std::stoi(match[1]);
          return true;
        },
        10.0);
  }
  int port() const { return port_; }
  ChildProcess& process() { return *process_; }

  json state() const {
    httplib::Client client("127.0.0.1", port_);
    const httplib::Result result = client.Get("/state");
    if (!result || result->status != 200) return json();
    return json::parse(result->body);
  }
  // Waits until /state satisfies `condition`.
  bool wait_state(const std::function<bool(const json&)>& condition, double timeout_s) const {
    return BusProbe::wait_for(
        [&] {
          const json s = state();
          return !s.is_null() && condition(s);
        },
        timeout_s);
  }

 private:
  std::unique_ptr<ChildProcess> process_;
  int port_ = 0;
};

vehicle_state_t vehicle(double t, double x, double y) {
  vehicle_state_t v{};
  v.sim_time_s = t;
  v.x_m = x;
  v.y_m = y;
  v.vx_mps = 1.5;
  v.camera_heading_rad = 0.25;
  v.mode = vehicle_state_t::MODE_FLYING;
  return v;
}

score_t score(double value) {
  score_t s{};
  s.sim_time_s = 3.0;
  s.value = value;
  s.time_cost = 1.25;
  s.classification_reward = 50.0;
  s.classified_targets = 1;
  return s;
}

// Reads /events until `count` data lines have come (or the timeout); each parsed.
std::vector<json> read_events(int port, std::size_t count, double timeout_s) {
  std::vector<json> updates;
  std::string buffer;
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(static_cast<time_t>(timeout_s), 0);
  const httplib::Result result = client.Get("/events", [&](const char* data, std::size_t size) {
    buffer.append(data, size);
    for (std::size_t end; (end = buffer.find("\n\n")) != std::string::npos;) {
      const std::string event = buffer.substr(0, end);
      buffer.erase(0, end + 2);
      if (event.rfind("data: ", 0) == 0) updates.push_back(json::parse(event.substr(6)));
    }
    return updates.size() < count;
  });
  if (updates.size() < count) {
    std::fprintf(stderr, "GET /events on port %d: %zu updates of %zu (%s)\n", port, updates.size(),
                 count, httplib::to_string(result.error()).c_str());
  }
  return updates;
}

TEST(View, StateAndEventsCarryWhatWasPublished) {
  const std::string url = url_for(7931);
  View view({"--lcm-url", url}, "view-values");
  ASSERT_GT(view.port(), 0) << view.process().stderr_text();
  BusProbe bus(url);
  // Before anything is published the page has nothing to draw, and says so.
  json empty = view.state();
  EXPECT_TRUE(empty["mission"].is_null());
  EXPECT_TRUE(empty["vehicle"].is_null());

  bus.publish_raw("ALOFT_VEHICLE_STATE", encoded(vehicle(2.5, 31.25, 47.5)));
  bus.publish_raw("ALOFT_SCORE", encoded(score(41.75)));
  ASSERT_TRUE(view.wait_state([](const json& s) { return !s["score"].is_null(); }, 5.0));
  const json s = view.state();
  EXPECT_DOUBLE_EQ(s["vehicle"]["sim_time_s"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(s["vehicle"]["position"][0].get<double>(), 31.25);
  EXPECT_DOUBLE_EQ(s["vehicle"]["position"][1].get<double>(), 47.5);
  EXPECT_DOUBLE_EQ(s["vehicle"]["velocity"][0].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(s["vehicle"]["camera_heading_rad"].get<double>(), 0.25);
  EXPECT_EQ(s["vehicle"]["mode"], "flying");
  EXPECT_DOUBLE_EQ(s["score"]["value"].get<double>(), 41.75);
  EXPECT_DOUBLE_EQ(s["score"]["time_cost"].get<double>(), 1.25);
  EXPECT_EQ(s["score"]["classified_targets"], 1);
  EXPECT_EQ(s["health"]["channels"]["ALOFT_VEHICLE_STATE"]["messages"], 1);

  // /events: the first update is the state now; a new message brings another with its values.
  std::thread publisher([&] {
    for (int i = 1; i <= 30; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      bus.publish_raw("ALOFT_VEHICLE_STATE", encoded(vehicle(2.5 + i, 31.25 + i, 47.5)));
    }
  });
  const std::vector<json> updates = read_events(view.port(), 5, 10.0);
  publisher.join();
  ASSERT_EQ(updates.size(), 5u);
  for (std::size_t i = 1; i < updates.size(); ++i) {
    EXPECT_GT(updates[i]["sequence"].get<std::uint64_t>(),
              updates[i - 1]["sequence"].get<std::uint64_t>());
    const double t = updates[i]["vehicle"]["sim_time_s"].get<double>();
    EXPECT_DOUBLE_EQ(updates[i]["vehicle"]["position"][0].get<double>(), 31.25 + (t - 2.5));
  }
  EXPECT_FALSE(updates.back().contains("mission"));
}

TEST(View, GarbageOnTheBusIsCountedAndThePageKeepsGoing) {
  const std::string url = url_for(7932);
  View view({"--lcm-url", url}, "view-garbage");
  ASSERT_GT(view.port(), 0);
  BusProbe bus(url);
  const std::vector<std::string> channels{
      "ALOFT_MISSION", "ALOFT_VEHICLE_STATE", "ALOFT_DETECTIONS",
      "ALOFT_BELIEF",  "ALOFT_PLAN",          "ALOFT_STATUS",
      "ALOFT_SCORE",   "ALOFT_COMMAND",       "ALOFT_CLASSIFICATION"};
  // Random bytes, an empty message, and a valid vehicle state on every other channel.
  std::vector<std::uint8_t> noise(300);
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<std::uint8_t>(i * 37 + 11);
  for (const std::string& channel : channels) {
    bus.publish_raw(channel, noise);
    bus.publish_raw(channel, {});
    if (channel != "ALOFT_VEHICLE_STATE") bus.publish_raw(channel, encoded(vehicle(1, 2, 3)));
  }
  const int expected = static_cast<int>(channels.size()) * 3 - 1;
  ASSERT_TRUE(view.wait_state(
      [&](const json& s) { return s["health"]["invalid_messages"] == expected; }, 5.0))
      << view.state()["health"].dump();
  const json s = view.state();
  for (const std::string& channel : channels) {
    EXPECT_EQ(s["health"]["channels"][channel]["messages"], 0) << channel;
  }
  EXPECT_TRUE(s["vehicle"].is_null());
  // A valid message after all that is shown.
  bus.publish_raw("ALOFT_VEHICLE_STATE", encoded(vehicle(4.0, 5.0, 6.0)));
  EXPECT_TRUE(view.wait_state([](const json& j) { return !j["vehicle"].is_null(); }, 5.0));
  EXPECT_FALSE(view.process().wait(0.0).has_value()) << "aloft-view exited";
}

TEST(View, ClientsThatGoAwayAreForgottenAndOthersAreStillServed) {
  const std::string url = url_for(7933);
  View view({"--lcm-url", url}, "view-clients");
  ASSERT_GT(view.port(), 0);
  BusProbe bus(url);
  std::atomic<bool> publishing{true};
  std::thread publisher([&] {
    for (int i = 0; publishing.load(); ++i) {
      bus.publish_raw("ALOFT_VEHICLE_STATE", encoded(vehicle(i * 0.05, i * 0.1, 0.0)));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  // More clients than the server has threads, each leaving after its first update, as a closed
  // browser tab does.
  for (int i = 0; i < 24; ++i) EXPECT_EQ(read_events(view.port(), 1, 5.0).size(), 1u);
  // Still answering, and it has counted every one out.
  EXPECT_EQ(read_events(view.port(), 3, 5.0).size(), 3u);
  EXPECT_FALSE(view.state().is_null());
  publishing.store(false);
  publisher.join();
  EXPECT_TRUE(BusProbe::wait_for(
      [&] { return view.process().stderr_text().find("client left (0 now)") != std::string::npos; },
      5.0));
  view.process().send(SIGTERM);
  EXPECT_EQ(view.process().wait(10.0), std::optional<int>(0)) << view.process().stderr_text();
}

TEST(View, KeepsWorkingWhileTheDaemonAndTheSimRestart) {
  const std::string url = url_for(7934);
  View view({"--lcm-url", url}, "view-restarts");
  ASSERT_GT(view.port(), 0);
  const std::string scenario = kSource + "/config/scenarios/default.yaml";
  const auto start_daemon = [&](const std::string& name) {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{ALOFTD_PATH, "--lcm-url", url, "--time-scale", "10", "--log-level",
                                 "warn"},
        kWork + "/" + name);
  };
  const auto start_sim = [&](const std::string& name) {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{ALOFT_SIM_PATH, "--scenario", scenario, "--rate", "10",
                                 "--lcm-url", url},
        kWork + "/" + name);
  };
  auto daemon = start_daemon("view-restarts-daemon-1");
  auto sim = start_sim("view-restarts-sim-1");
  ASSERT_TRUE(view.wait_state(
      [](const json& s) {
        return !s["vehicle"].is_null() && s["vehicle"]["sim_time_s"].get<double>() > 20.0 &&
               s["health"]["plans"].get<int>() > 0;
      },
      30.0))
      << view.state().dump().substr(0, 400);
  const int plans_before = view.state()["health"]["plans"];
  daemon.reset();  // SIGKILL, as a crash
  sim.reset();
  daemon = start_daemon("view-restarts-daemon-2");
  sim = start_sim("view-restarts-sim-2");
  // The new flight shows: its sim time started over, the daemon plans again.
  ASSERT_TRUE(view.wait_state(
      [&](const json& s) {
        const double t = s["vehicle"]["sim_time_s"];
        return t > 1.0 && t < 15.0 && s["health"]["plans"].get<int>() > plans_before;
      },
      30.0))
      << view.state().dump().substr(0, 400);
  const json s = view.state();
  EXPECT_FALSE(s["mission"].is_null());
  EXPECT_LT(s["track"].size(), 400u) << "the track should have started over";
  EXPECT_FALSE(view.process().wait(0.0).has_value()) << "aloft-view exited";
}

TEST(View, ReplaysALogWithPauseAndSeek) {
  const std::string path = kWork + "/view-replay.lcmlog";
  {
    lcm::LogFile log(path, "w");
    ASSERT_TRUE(log.good());
    for (int i = 0; i <= 100; ++i) {  // 10 s of vehicle states at 10 Hz
      const std::vector<std::uint8_t> bytes = encoded(vehicle(0.1 * i, 2.0 * i, 1.0));
      lcm::LogEvent event;
      event.eventnum = i;
      event.timestamp = 5'000'000 + 100'000 * i;
      event.channel = "ALOFT_VEHICLE_STATE";
      event.datalen = static_cast<int32_t>(bytes.size());
      event.data = const_cast<std::uint8_t*>(bytes.data());
      ASSERT_EQ(log.writeEvent(&event), 0);
    }
  }
  View view({"--log", path}, "view-replay");
  ASSERT_GT(view.port(), 0) << view.process().stderr_text();
  const json first = view.state();
  ASSERT_FALSE(first["replay"].is_null());
  EXPECT_DOUBLE_EQ(first["replay"]["duration_s"].get<double>(), 10.0);
  httplib::Client client("127.0.0.1", view.port());
  const auto control = [&](const std::string& query) {
    const httplib::Result result = client.Post("/control?" + query);
    return result ? result->status : -1;
  };
  ASSERT_EQ(control("action=pause"), 200);
  ASSERT_EQ(control("action=seek&position_s=5"), 200);
  json s = view.state();
  EXPECT_FALSE(s["replay"]["playing"].get<bool>());
  EXPECT_DOUBLE_EQ(s["replay"]["position_s"].get<double>(), 5.0);
  EXPECT_NEAR(s["vehicle"]["sim_time_s"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(s["vehicle"]["position"][0].get<double>(), 100.0, 1e-9);
  // Paused, the head stays.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_DOUBLE_EQ(view.state()["replay"]["position_s"].get<double>(), 5.0);
  // Backwards: the state starts over from the log's beginning (the track too).
  ASSERT_EQ(control("action=seek&position_s=2"), 200);
  s = view.state();
  EXPECT_NEAR(s["vehicle"]["position"][0].get<double>(), 40.0, 1e-9);
  EXPECT_EQ(s["track"].size(), 21u);
  // Playing at 10x reaches the end within a second or so, and pauses there.
  ASSERT_EQ(control("action=speed&speed=10"), 200);
  ASSERT_EQ(control("action=play"), 200);
  EXPECT_TRUE(
      view.wait_state([](const json& j) { return !j["replay"]["playing"].get<bool>(); }, 5.0));
  EXPECT_NEAR(view.state()["vehicle"]["position"][0].get<double>(), 200.0, 1e-9);
  // Bad requests are refused with a reason.
  EXPECT_EQ(control("action=seek&position_s=nan"), 400);
  EXPECT_EQ(control("action=speed&speed=-1"), 400);
  EXPECT_EQ(control("action=jump"), 400);
}

TEST(View, BadInputExitsWithAMessageNamingIt) {
  ChildProcess missing({ALOFT_VIEW_PATH, "--log", "/nonexistent/flight.lcmlog"},
                       kWork + "/view-bad-log");
  EXPECT_EQ(missing.wait(10.0), std::optional<int>(2));
  EXPECT_NE(missing.stderr_text().find("/nonexistent/flight.lcmlog: cannot open"),
            std::string::npos);
  const std::string text = kWork + "/view-not-a-log.txt";
  std::ofstream(text) << "not a log\n";
  ChildProcess foreign({ALOFT_VIEW_PATH, "--log", text}, kWork + "/view-foreign-log");
  EXPECT_EQ(foreign.wait(10.0), std::optional<int>(2));
  EXPECT_NE(foreign.stderr_text().find(text), std::string::npos);
  ChildProcess address({ALOFT_VIEW_PATH, "--http", "localhost"}, kWork + "/view-bad-address");
  EXPECT_EQ(address.wait(10.0), std::optional<int>(2));
  EXPECT_NE(address.stderr_text().find("is not ADDR:PORT"), std::string::npos);
  ChildProcess root({ALOFT_VIEW_PATH, "--web-root", "/nonexistent"}, kWork + "/view-bad-root");
  EXPECT_EQ(root.wait(10.0), std::optional<int>(2));
  EXPECT_NE(root.stderr_text().find("no index.html in '/nonexistent'"), std::string::npos);
}

}  // namespace
}  // namespace aloft::hil
