#include "live_world.hpp"

#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>

namespace aloft::sim_tool {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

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

std::optional<Scenario> load_live_scenario(const std::string& source, std::ostream& err) {
  ScenarioLoadResult loaded = load_scenario_source(source);
  for (const ScenarioError& error : loaded.errors) err << error.to_string() << '\n';
  return std::move(loaded.scenario);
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

StepSchedule::StepSchedule(double rate)
    : period_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(kStep_s / rate))),
      next_(Clock::now() + period_) {}

int StepSchedule::wait_ms() const {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next_ - Clock::now());
  return static_cast<int>(std::clamp<long long>(left.count(), 1, 1000));
}

WorldPublisher::WorldPublisher(bus::SignedBus& bus, const Simulator& sim,
                               const CommandInbox& commands, std::ostream& err)
    : bus_(bus), sim_(sim), commands_(commands), err_(err) {}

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
  if (sim_.time_s() < next_mission_s_) return;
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
}

}  // namespace aloft::sim_tool
