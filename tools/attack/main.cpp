// aloft-attack: a hostile publisher on an aloft bus, for testing the defences
// (docs/reliability.md). It listens to the bus, waits for the vehicle, then sends one attack of
// `--attack NAME` and ends when the episode is over, after --duration-s, or on SIGINT/SIGTERM,
// printing what it sent as one JSON line. One thread. Only for buses you own: it is built to break
// missions.
#include "attacks.hpp"

#include "aloft/world/limits.hpp"
#include "bridge/mission_message.hpp"

#include "command_line.hpp"
#include "lcm_codec.hpp"
#include "signature.hpp"

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <optional>
#include <string>

namespace {

using aloft::attack::Attack;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop.store(true); }

const char* const kChannels[] = {"ALOFT_MISSION",        "ALOFT_VEHICLE_STATE", "ALOFT_DETECTIONS",
                                 "ALOFT_CLASSIFICATION", "ALOFT_COMMAND",       "ALOFT_STATUS",
                                 "ALOFT_PLAN",           "ALOFT_BELIEF",        "ALOFT_SCORE"};

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Options {
  std::string url = aloft::cli::default_lcm_url();
  std::string attack_name;
  double after_s = 2.0;
  double duration_s = 0.0;  // 0: until the episode is over
  double rate_hz = 0.0;     // 0: the attack's own
  int count = 1;
  double size_mib = 16.0;
  int obstacles = 10000;
  std::uint64_t seed = 1;
};

// The rate an attack repeats at unless --rate-hz says otherwise; 0: it is sent `count` times.
double default_rate_hz(Attack attack) {
  switch (attack) {
    case Attack::command_flood: return 2000.0;
    case Attack::mission_churn: return 50.0;
    case Attack::garbage: return 200.0;
    case Attack::replay: return -1.0;  // at the pace it was heard
    default: return 0.0;
  }
}

// What the attacker has heard, raw and decoded.
struct Ears {
  std::optional<aloft::mission_t> mission;
  std::optional<aloft::vehicle_state_t> vehicle;
  bool episode_over = false;
  std::vector<std::vector<std::uint8_t>> samples;  // a few raw messages per channel, for garbage
  std::map<std::string, int> sampled;
  bool capturing = true;  // replay: vehicle states are being kept
  std::deque<std::pair<double, std::vector<std::uint8_t>>> captured;  // (wall s, bytes)
  Clock::time_point start = Clock::now();

  void on_any(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    const auto* data = static_cast<const std::uint8_t*>(buffer->data);
    std::vector<std::uint8_t> bytes(data, data + buffer->data_size);
    if (sampled[channel]++ < 4) samples.push_back(bytes);
    // What it hears may be signed: the payload before the trailer, which it cannot check.
    const std::size_t payload_bytes = aloft::bus::payload_size_bytes(bytes);
    if (channel == "ALOFT_MISSION" && !mission) {
      mission = aloft::bus::decode<aloft::mission_t>(data, payload_bytes).message;
    } else if (channel == "ALOFT_VEHICLE_STATE") {
      auto decoded = aloft::bus::decode<aloft::vehicle_state_t>(data, payload_bytes);
      if (!decoded) return;
      const aloft::vehicle_state_t& message = *decoded.message;
      vehicle = message;
      episode_over = episode_over || message.episode_over;
      if (capturing) captured.emplace_back(seconds_since(start), std::move(bytes));
    }
  }
};

class Mouth {
 public:
  explicit Mouth(lcm::LCM& bus) : bus_(bus) {}
  void say(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    bus_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
    ++sent_;
    bytes_ += static_cast<std::int64_t>(bytes.size());
  }
  template <typename Message>
  void say(const std::string& channel, const Message& message) {
    say(channel, aloft::bus::encode(message));
  }
  std::int64_t sent() const { return sent_; }
  std::int64_t bytes() const { return bytes_; }

 private:
  lcm::LCM& bus_;
  std::int64_t sent_ = 0, bytes_ = 0;
};

// Sends the attack's k-th message.
void strike(Attack attack, const Options& options, Ears& ears, Mouth& mouth, std::int64_t k,
            std::mt19937_64& engine) {
  const std::int64_t now = utime_now();
  const auto& vehicle = *ears.vehicle;
  switch (attack) {
    case Attack::finished_state:
      mouth.say("ALOFT_VEHICLE_STATE", aloft::attack::finished_at_start(vehicle, now));
      break;
    case Attack::command_flood:
      mouth.say("ALOFT_COMMAND",
                aloft::attack::hover_command(vehicle, (std::int64_t{1} << 61) + k, now));
      break;
    case Attack::spoof_classification:
      for (const auto& message : aloft::attack::classify_every_target(*ears.mission, vehicle, now))
        mouth.say("ALOFT_CLASSIFICATION", message);
      break;
    case Attack::mission_churn:
      mouth.say("ALOFT_MISSION", aloft::attack::renamed(*ears.mission, k, now));
      break;
    case Attack::big_mission:
      mouth.say("ALOFT_MISSION",
                aloft::attack::padded_mission(
                    *ears.mission, static_cast<std::int64_t>(options.size_mib * 1024 * 1024), now));
      break;
    case Attack::many_obstacles:
      mouth.say("ALOFT_MISSION", aloft::attack::with_many_obstacles(*ears.mission, vehicle,
                                                                    options.obstacles, 10.0, now));
      break;
    case Attack::largest_mission:
      mouth.say("ALOFT_MISSION",
                aloft::bridge::to_message(aloft::limits::largest_valid_mission(), now));
      break;
    case Attack::garbage: {
      const std::size_t channels = std::size(kChannels);
      const char* channel =
          kChannels[std::uniform_int_distribution<std::size_t>(0, channels - 1)(engine)];
      mouth.say(channel, aloft::attack::garbage(ears.samples, 4096, engine));
      break;
    }
    case Attack::replay: break;  // run() paces it
  }
}

int run(const Options& options, Attack attack) {
  lcm::LCM bus(options.url);
  if (!bus.good()) {
    std::fprintf(stderr, "aloft-attack: cannot start LCM on '%s'\n", options.url.c_str());
    return 1;
  }
  Ears ears;
  for (const char* channel : kChannels) bus.subscribe(channel, &Ears::on_any, &ears);
  Mouth mouth(bus);
  std::mt19937_64 engine(options.seed);
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);

  const bool needs_mission = attack == Attack::spoof_classification ||
                             attack == Attack::mission_churn || attack == Attack::big_mission ||
                             attack == Attack::many_obstacles || attack == Attack::largest_mission;
  std::optional<Clock::time_point> first_heard;
  while (!g_stop.load() && !first_heard) {
    bus.handleTimeout(10);
    if (ears.vehicle && (!needs_mission || ears.mission)) first_heard = Clock::now();
  }
  while (!g_stop.load() && seconds_since(*first_heard) < options.after_s) bus.handleTimeout(10);
  ears.capturing = false;
  const double rate_hz = options.rate_hz != 0.0 ? options.rate_hz : default_rate_hz(attack);
  const Clock::time_point began = Clock::now();
  std::fprintf(stderr, "aloft-attack: %s on '%s' from now\n", options.attack_name.c_str(),
               options.url.c_str());

  std::int64_t k = 0;
  const double replay_offset_s =
      ears.captured.empty() ? 0.0 : seconds_since(ears.start) - ears.captured.front().first;
  while (!g_stop.load() && !ears.episode_over) {
    const double elapsed_s = seconds_since(began);
    if (options.duration_s > 0.0 && elapsed_s >= options.duration_s) break;
    if (attack == Attack::replay) {
      if (ears.captured.empty()) break;
      // Each captured state again, as long after the capture began as it first came.
      while (!ears.captured.empty() &&
             ears.captured.front().first + replay_offset_s <= seconds_since(ears.start)) {
        mouth.say("ALOFT_VEHICLE_STATE", ears.captured.front().second);
        ears.captured.pop_front();
      }
    } else if (rate_hz > 0.0) {
      while (k <= static_cast<std::int64_t>(elapsed_s * rate_hz))
        strike(attack, options, ears, mouth, k++, engine);
    } else if (k < options.count) {
      strike(attack, options, ears, mouth, k++, engine);
    }  // a one-shot attack, sent, listens on until the episode is over or its duration ends
    bus.handleTimeout(rate_hz > 100.0 ? 0 : 1);
  }
  std::printf("{\"attack\":\"%s\",\"sent\":%lld,\"bytes\":%lld,\"seconds\":%.2f}\n",
              options.attack_name.c_str(), static_cast<long long>(mouth.sent()),
              static_cast<long long>(mouth.bytes()), seconds_since(began));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-attack: a hostile publisher on an aloft bus, to test aloftd's and "
      "aloft-sim's defences (docs/reliability.md). It waits for the vehicle's state, then "
      "attacks, and ends when the episode is over, after --duration-s or on SIGTERM. "
      "Only for a bus you own"};
  aloft::cli::add_version_flag(app, "aloft-attack");
  Options options;
  std::string names;
  for (const std::string& name : aloft::attack::attack_names())
    names += (names.empty() ? "" : ", ") + name;
  app.add_option("--attack", options.attack_name, "The attack: " + names)
      ->required()
      ->check(CLI::IsMember(aloft::attack::attack_names()));
  app.add_option("--lcm-url", options.url, "LCM URL (default: LCM's)")->type_name("URL");
  app.add_option("--after-s", options.after_s,
                 "Wall seconds to listen after the first vehicle state before attacking "
                 "(replay captures the vehicle's states meanwhile)")
      ->check(aloft::cli::finite_in(0, 3600));
  app.add_option("--duration-s", options.duration_s,
                 "Wall seconds of attack (default 0: until the episode is over)")
      ->check(aloft::cli::finite_in(0, 86400));
  app.add_option("--rate-hz", options.rate_hz,
                 "Messages a second (default: the attack's own: command-flood 2000, mission-churn "
                 "50, garbage 200; the others send --count messages)")
      ->check(aloft::cli::finite_in(0, 100000));
  app.add_option("--count", options.count, "Messages of a one-shot attack (default 1)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--size-mib", options.size_mib, "big-mission: its size (default 16)")
      ->check(aloft::cli::finite_in(0, 1024));
  app.add_option("--obstacles", options.obstacles, "many-obstacles: how many (default 10000)")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--seed", options.seed, "garbage: the random engine's seed (default 1)");
  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;
  return run(options, *aloft::attack::attack_from_name(options.attack_name));
}
