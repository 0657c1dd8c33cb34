#include "live_world.hpp"

#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"

#include <poll.h>
#include <systemd/sd-daemon.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <exception>
#include <utility>

namespace aloft::sim_tool {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

// The scenario FILE or random:SEED names; its errors go to `err`.
std::optional<Scenario> load_live_scenario(const std::string& source, std::ostream& err) {
  ScenarioLoadResult loaded = load_scenario_source(source);
  for (const ScenarioError& error : loaded.errors) err << error.to_string() << '\n';
  return std::move(loaded.scenario);
}

}  // namespace

void stop_on_signals() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

bool stop_requested() { return g_stop.load(); }

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void CommandInbox::on_message(const std::string&, const std::uint8_t* data, std::size_t size) {
  if (std::optional<Command> command = intake_.file(data, static_cast<int>(size), now_s_)) {
    latest_ = std::move(*command);
    fresh_ = true;
  }
}

bool CommandInbox::take_fresh() {
  const bool was = fresh_;
  fresh_ = false;
  return was;
}

WorldPublisher::WorldPublisher(bus::SignedBus& bus, const Simulator& sim,
                               const CommandInbox& commands, const StepSchedule& schedule,
                               std::ostream& err)
    : bus_(bus), sim_(sim), commands_(commands), schedule_(schedule), err_(err) {}

void WorldPublisher::publish_mission() {
  const mission_t message = bridge::to_message(sim_.mission(), utime_now());
  bus_.publish(channels_.mission, message);
}

void WorldPublisher::publish_step(const StepResult& step) {
  const Mission& mission = sim_.mission();
  const std::int64_t utime = utime_now();
  for (const SensorFrame& frame : step.frames) {
    const detections_t detections = bridge::to_message(frame, mission, utime);
    bus_.publish(channels_.detections, detections);
  }
  for (const ClassificationEvent& event : step.classifications) {
    const classification_t classification = bridge::to_message(event, mission, utime);
    bus_.publish(channels_.classification, classification);
    classified_.push_back(event);
  }
  if (sim_.time_s() < next_mission_s_ - kPeriodTolerance_s) return;
  // The mission, then every classification so far again: a daemon that starts (or restarts)
  // mid-flight learns the mission's progress within a period, not only what happens next.
  publish_mission();
  for (const ClassificationEvent& event : classified_) {
    const classification_t again = bridge::to_message(event, mission, utime);
    bus_.publish(channels_.classification, again);
  }
  publish_score();
  next_mission_s_ += kMissionPeriod_s;
  // What the signed bus dropped, once a period at most, by channel.
  const bus::BusCounts counts = bus_.counts();
  if (counts.total.dropped() > drops_reported_.total.dropped()) {
    err_ << "aloft-sim: dropped from the bus by " << sim_.time_s()
         << " s: " << bus::describe_drops(drops_reported_, counts) << '\n';
    drops_reported_ = counts;
  }
  // The stalls that restarted the schedule (step_schedule.hpp), once a period and once a wall
  // second at most: at high rates a sim second is a millisecond, and wake-ups of a few are late.
  const StepSchedule::Clock::time_point now = StepSchedule::Clock::now();
  if (schedule_.restarts() > restarts_reported_ && now >= next_stall_report_) {
    next_stall_report_ = now + std::chrono::seconds(1);
    err_ << "aloft-sim: " << schedule_.restarts() - restarts_reported_ << " stall(s) by "
         << sim_.time_s() << " s: "
         << std::chrono::duration<double>(schedule_.not_flown() - not_flown_reported_).count()
         << " s of wall time not flown\n";
    restarts_reported_ = schedule_.restarts();
    not_flown_reported_ = schedule_.not_flown();
  }
}

void WorldPublisher::publish_score() {
  bridge::ScoreReport report{sim_.time_s(), sim_.score(), sim_.classified_count(),
                             sim_.episode_end() == EpisodeEnd::finished, refused_commands()};
  const score_t message = bridge::to_message(report, utime_now());
  bus_.publish(channels_.score, message);
}

long WorldPublisher::refused_commands() const {
  return sim_.refused_commands() + commands_.invalid();
}

EpisodeSummary WorldPublisher::summary() const {
  EpisodeSummary summary;
  summary.score = sim_.score();
  summary.sim_time_s = sim_.time_s();
  summary.refused_commands = static_cast<int>(refused_commands());
  summary.classified = sim_.classified_count();
  summary.finished = sim_.episode_end() == EpisodeEnd::finished;
  return summary;
}

void WorldPublisher::describe_end(std::ostream& err) const {
  err << (sim_.ended() ? "episode over" : "stopped") << " at " << sim_.time_s() << " s"
      << (sim_.episode_end() == EpisodeEnd::finished ? ", finished" : "") << "; "
      << commands_.invalid() << " invalid command(s)";
  if (bus_.signing()) {
    const bus::ChannelCounts dropped = bus_.counts().total;
    err << "; dropped from the bus: " << dropped.unsigned_messages << " unsigned, "
        << dropped.bad_signature << " wrongly signed, " << dropped.replayed << " replayed";
  }
  if (schedule_.restarts() > 0)
    err << "; " << schedule_.restarts() << " stall(s), "
        << std::chrono::duration<double>(schedule_.not_flown()).count()
        << " s of wall time not flown";
}

LiveWorldOpening LiveWorld::open(const LiveOptions& options, std::ostream& err) {
  std::optional<Scenario> scenario = load_live_scenario(options.scenario, err);
  if (!scenario) return {nullptr, 2};
  std::unique_ptr<LiveWorld> world;
  try {
    world.reset(new LiveWorld(options, std::move(*scenario), err));
  } catch (const std::exception& error) {
    err << options.scenario << ": cannot simulate: " << error.what() << '\n';
    return {nullptr, 2};
  }
  if (!world->lcm_.good()) {
    err << "aloft-sim: cannot start LCM on '" << options.lcm_url << "'\n";
    return {nullptr, 1};
  }
  stop_on_signals();
  return {std::move(world), 0};
}

LiveWorld::LiveWorld(const LiveOptions& options, Scenario scenario, std::ostream& err)
    : lcm_(options.lcm_url),
      sim_(std::move(scenario)),
      bus_(lcm_, options.bus_key, options.bus_link_id),
      commands_(sim_.mission()),
      rate_(options.rate),
      schedule_(kStep_s / rate_, StepSchedule::Clock::now()),
      publisher_(bus_, sim_, commands_, schedule_, err),
      err_(err) {
  bus_.subscribe(ChannelNames{}.command,
                 [this](const std::string& channel, const std::uint8_t* data, std::size_t size) {
                   commands_.on_message(channel, data, size);
                 });
}

void LiveWorld::start(const std::string& status) {
  publisher_.publish_mission();
  sd_notify(0, ("READY=1\nSTATUS=" + status).c_str());
  schedule_ = StepSchedule(kStep_s / rate_, StepSchedule::Clock::now());
}

bool LiveWorld::wait_for_step(const PolledInput* other) {
  pollfd fds[2] = {{lcm_.getFileno(), POLLIN, 0}, {other ? other->fd : -1, POLLIN, 0}};
  const nfds_t count = other ? 2 : 1;
  for (;;) {
    const StepSchedule::Clock::time_point now = StepSchedule::Clock::now();
    const bool due = schedule_.due(now) || stop_requested();
    const auto wait_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(schedule_.wait(now)).count();
    // Once due, one more look without waiting (timeout zero), whatever came before.
    const timespec timeout{due ? 0 : wait_ns / 1'000'000'000, due ? 0 : wait_ns % 1'000'000'000};
    const int ready = ppoll(fds, count, &timeout, nullptr);
    if (ready < 0) {
      if (errno == EINTR) continue;
      err_ << "aloft-sim: poll: " << std::strerror(errno) << '\n';
      return false;
    }
    if (fds[0].revents != 0) read_lcm();
    if (count == 2 && fds[1].revents != 0 && !other->read()) return false;
    if (due) break;
  }
  schedule_.advance(StepSchedule::Clock::now());
  return true;
}

void LiveWorld::read_lcm() {
  for (int message = 0; message < kMaxLcmMessagesPerWake; ++message)
    if (lcm_.handleTimeout(0) <= 0) return;  // nothing more (or LCM's error: the next wake)
}

void LiveWorld::report_invalid_commands() {
  if (commands_.invalid() <= invalid_reported_) return;
  err_ << "aloft-sim: refused " << commands_.invalid() - invalid_reported_
       << " invalid command(s), last: " << commands_.last_error() << '\n';
  invalid_reported_ = commands_.invalid();
}

}  // namespace aloft::sim_tool
