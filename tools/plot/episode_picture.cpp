#include "episode_picture.hpp"

#include "world_picture.hpp"

#include "aloft/belief_t.hpp"
#include "aloft/config/config.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"
#include "bridge/world_checks.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdio>
#include <iterator>
#include <map>
#include <numbers>
#include <stdexcept>

namespace aloft::plot {
namespace {

const Rgb kTrack{0.05, 0.05, 0.05};
const Rgb kFootprint{0.95, 0.75, 0.10};
constexpr double kFootprintEvery_s = 5.0;

void polyline(Canvas& canvas, const std::vector<Vec2>& points) {
  cairo_t* cr = canvas.cr();
  cairo_new_path(cr);
  for (const Vec2& p : points) {
    const Vec2 q = canvas.to_picture(p);
    cairo_line_to(cr, q.x(), q.y());
  }
  cairo_stroke(cr);
}

void footprint(Canvas& canvas, const Camera& camera) {
  cairo_t* cr = canvas.cr();
  const Vec2 c = canvas.to_picture(camera.position());
  const double r = canvas.metres_to_picture(camera.range_m());
  // Picture y points down: a world angle a is −a on the picture.
  const double a0 = -(camera.heading_rad() + 0.5 * camera.fov_rad());
  const double a1 = -(camera.heading_rad() - 0.5 * camera.fov_rad());
  cairo_new_path(cr);
  cairo_move_to(cr, c.x(), c.y());
  cairo_arc(cr, c.x(), c.y(), r, a0, a1);
  cairo_close_path(cr);
  canvas.set_colour(kFootprint, 0.12);
  cairo_fill(cr);
}

// The score's terms (points) against time (s), in the legend column below the legend: a
// heading, the terms' names in their colours, then the chart down to `bottom`. Left out when the
// picture is too short to hold a readable chart.
void timeline(Canvas& canvas, const EpisodeScene& scene, double top, double bottom) {
  cairo_t* cr = canvas.cr();
  const std::vector<EpisodeTraceStep>& steps = scene.trace.steps;
  struct Term {
    const char* name;
    Rgb colour;
    double (*of)(const Score&);
  };
  const Term terms[] = {
      {"value", kTrack, [](const Score& s) { return s.value(); }},
      {"- time cost", {0.5, 0.5, 0.5}, [](const Score& s) { return -s.time_cost; }},
      {"- danger cost", kDanger, [](const Score& s) { return -s.danger_cost; }},
      {"classification reward", kTarget, [](const Score& s) { return s.classification_reward; }},
      {"finish reward", kFinishArea, [](const Score& s) { return s.finish_reward; }}};
  constexpr double kRow = 12.0, kHeading = 16.0;
  const double chart_top = top + kHeading + std::size(terms) * kRow + 8;
  if (steps.size() < 2 || bottom - chart_top < 60.0) return;
  canvas.text(Vec2(canvas.legend_left(), top + 10), "score's terms (points)", 10.0, kTrack);
  double label_y = top + kHeading + 10;
  for (const Term& term : terms) {
    canvas.text(Vec2(canvas.legend_left() + 8, label_y), term.name, 9.0, term.colour);
    label_y += kRow;
  }
  double lo = 0.0, hi = 1.0;
  for (const EpisodeTraceStep& step : steps) {
    for (const Term& term : terms) {
      lo = std::min(lo, term.of(step.score));
      hi = std::max(hi, term.of(step.score));
    }
  }
  const double left = canvas.legend_left() + 28, right = left + Canvas::kLegendWidth - 48;
  const double t_end = std::max(1e-9, steps.back().time_s);
  const auto x_of = [&](double t) { return left + (right - left) * t / t_end; };
  const auto y_of = [&](double v) { return bottom - (bottom - chart_top) * (v - lo) / (hi - lo); };
  canvas.set_colour({0.4, 0.4, 0.4});
  cairo_set_line_width(cr, 0.8);
  cairo_move_to(cr, left, chart_top);
  cairo_line_to(cr, left, bottom);
  cairo_move_to(cr, left, y_of(0.0));
  cairo_line_to(cr, right, y_of(0.0));
  cairo_stroke(cr);
  for (const Term& term : terms) {
    canvas.set_colour(term.colour);
    cairo_set_line_width(cr, 1.5);
    cairo_new_path(cr);
    for (const EpisodeTraceStep& step : steps)
      cairo_line_to(cr, x_of(step.time_s), y_of(term.of(step.score)));
    cairo_stroke(cr);
  }
  char text[48];
  const double label_x = canvas.legend_left() - 4;
  std::snprintf(text, sizeof text, "%.0f", hi);
  canvas.text(Vec2(label_x, chart_top + 8), text, 8.0, kTrack);
  canvas.text(Vec2(label_x + 10, y_of(0.0) + 3), "0", 8.0, kTrack);
  std::snprintf(text, sizeof text, "%.0f", lo);
  canvas.text(Vec2(label_x, bottom), text, 8.0, kTrack);
  canvas.text(Vec2(left - 3, bottom + 12), "0", 8.0, kTrack);
  std::snprintf(text, sizeof text, "%.0f s", t_end);
  canvas.text(Vec2(right - 16, bottom + 12), text, 8.0, kTrack);
  canvas.text(Vec2(left + 0.5 * (right - left) - 18, bottom + 12), "time", 8.0, kTrack);
}

}  // namespace

EpisodeScene episode_scene(const Scenario& scenario, std::uint64_t seed) {
  EpisodeScene scene;
  scene.scenario = scenario;
  const AloftConfig config;
  EpisodeOptions options;
  options.parameters = config.planner;
  options.dynamics = config.simulated_dynamics;
  options.executor = executor_options(config);
  scene.result = run_episode(scenario, options, seed, nullptr, &scene.trace);
  return scene;
}

namespace {

template <typename Message>
bool decode(Message& message, const lcm::LogEvent& event) {
  return message.decode(event.data, 0, event.datalen) == event.datalen;
}

// What a log's reading skipped, per channel: "ALOFT_SCORE: 2 skipped, the last: value: not finite".
class SkipCounts {
 public:
  void add(const std::string& channel, const std::string& why) {
    Count& count = counts_[channel];
    ++count.n;
    count.last = why;
  }
  void report(std::vector<std::string>& notes) const {
    for (const auto& [channel, count] : counts_) {
      notes.push_back(channel + ": " + std::to_string(count.n) +
                      " event(s) skipped, the last: " + count.last);
    }
  }

 private:
  struct Count {
    long n = 0;
    std::string last;
  };
  std::map<std::string, Count> counts_;
};

}  // namespace

EpisodeScene episode_scene_from_log(const std::string& log_file) {
  lcm::LogFile log(log_file, "r");
  if (!log.good()) throw std::invalid_argument(log_file + ": cannot open as an LCM log");
  FILE* file = log.getFilePtr();
  EpisodeScene scene;
  bool have_mission = false;
  EpisodeTraceStep current;
  bool have_vehicle = false;
  const ChannelNames channels;
  SkipCounts skipped;
  const auto undecodable = [&](const lcm::LogEvent& event) {
    skipped.add(event.channel, "does not decode as its type");
  };
  long events = 0, before_mission = 0;
  off_t event_start = ftello(file);
  for (const lcm::LogEvent* event = log.readNextEvent(); event != nullptr;
       event_start = ftello(file), event = log.readNextEvent()) {
    ++events;
    const Mission& mission = scene.scenario.mission;
    if (event->channel == channels.mission && !have_mission) {
      mission_t message{};
      if (!decode(message, *event)) {
        undecodable(*event);
        continue;
      }
      bridge::MissionDecodeResult decoded = bridge::from_message(message);
      if (!decoded.mission) {
        skipped.add(event->channel, decoded.errors.empty() ? "invalid" : decoded.errors.front());
        continue;
      }
      scene.scenario.mission = std::move(*decoded.mission);
      current.belief_mean.assign(scene.scenario.mission.agents.size(), Vec2(NAN, NAN));
      have_mission = true;
    } else if (!have_mission) {
      ++before_mission;  // nothing before the mission can be checked; a daemon drops it too
    } else if (event->channel == channels.vehicle_state) {
      vehicle_state_t message{};
      if (!decode(message, *event)) {
        undecodable(*event);
        continue;
      }
      const bridge::Decoded<bridge::VehicleState> state = bridge::from_message(message, mission);
      if (!state.value) {
        skipped.add(event->channel, state.error);
        continue;
      }
      current.time_s = state.value->time_s;
      current.vehicle = state.value->position;
      have_vehicle = true;
      auto& steps = scene.trace.steps;
      if (steps.empty() || current.time_s >= steps.back().time_s + scene.trace.every_s - 1e-9)
        steps.push_back(current);
    } else if (event->channel == channels.detections) {
      detections_t message{};
      if (!decode(message, *event)) {
        undecodable(*event);
        continue;
      }
      const bridge::Decoded<SensorFrame> frame = bridge::from_message(message, mission);
      if (!frame.value) {
        skipped.add(event->channel, frame.error);
        continue;
      }
      current.camera = frame.value->camera;
    } else if (event->channel == channels.belief) {
      belief_t message{};
      if (!decode(message, *event)) {
        undecodable(*event);
        continue;
      }
      for (const agent_belief_t& agent : message.agents) {
        const Vec2 mean(agent.mean_x_m, agent.mean_y_m);
        if (!bridge::finite(mean) || !bridge::inside_world(mean, mission)) {
          skipped.add(event->channel, agent.agent_id + ": mean outside the world or not finite");
          continue;
        }
        for (std::size_t i = 0; i < mission.agents.size(); ++i) {
          if (mission.agents[i].id == agent.agent_id) current.belief_mean[i] = mean;
        }
      }
    } else if (event->channel == channels.score) {
      score_t message{};
      if (!decode(message, *event)) {
        undecodable(*event);
        continue;
      }
      const bridge::Decoded<bridge::ScoreReport> report = bridge::from_message(message);
      if (!report.value) {
        skipped.add(event->channel, report.error);
        continue;
      }
      current.score = report.value->score;
      scene.result.score = current.score;
      scene.result.value = current.score.value();
      scene.result.classified = report.value->classified_targets;
      scene.result.finished = report.value->finished;
      scene.result.sim_time_s = report.value->time_s;
    }
  }
  if (before_mission > 0) {
    scene.notes.push_back(std::to_string(before_mission) +
                          " event(s) before the first valid ALOFT_MISSION, not drawn");
  }
  skipped.report(scene.notes);
  // The reader stops at the first event it cannot frame; anything after it is not drawn.
  fseeko(file, 0, SEEK_END);
  const off_t size = ftello(file);
  if (event_start >= 0 && event_start < size) {
    scene.notes.push_back("the log cannot be read on from byte " + std::to_string(event_start) +
                          " of " + std::to_string(size) +
                          " (a truncated or corrupt event); drawn: the " + std::to_string(events) +
                          " event(s) before it");
  }
  if (!have_mission) throw std::invalid_argument(log_file + ": no valid ALOFT_MISSION in the log (an lcm-logger file of aloft's bus has one a second)");
  if (!have_vehicle) throw std::invalid_argument(log_file + ": no valid ALOFT_VEHICLE_STATE after its mission");
  scene.trace.steps.push_back(current);  // the last state, with the final score
  return scene;
}

void episode_picture(Canvas& canvas, const EpisodeScene& scene) {
  const Mission& mission = scene.scenario.mission;
  canvas.set_world(mission.bounds);
  draw_world(canvas, mission);
  cairo_t* cr = canvas.cr();
  // Footprints reach past the world's edge: keep them inside it.
  cairo_save(cr);
  const Vec2 lo = canvas.to_picture(Vec2(mission.bounds.min.x(), mission.bounds.max.y()));
  const Vec2 hi = canvas.to_picture(Vec2(mission.bounds.max.x(), mission.bounds.min.y()));
  cairo_rectangle(cr, lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y());
  cairo_clip(cr);
  double next_footprint = 0.0;
  for (const EpisodeTraceStep& step : scene.trace.steps) {
    if (step.time_s + 1e-9 < next_footprint || !(step.camera.range_m() > 0.0)) continue;
    footprint(canvas, step.camera);
    next_footprint = step.time_s + kFootprintEvery_s;
  }
  cairo_restore(cr);
  // Buildings stop the camera: a footprint drawn over one would say it saw inside.
  draw_obstacles(canvas, mission);
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    std::vector<Vec2> truth, believed;
    for (const EpisodeTraceStep& step : scene.trace.steps) {
      if (i < step.truth.size()) truth.push_back(step.truth[i]);
      if (i < step.belief_mean.size() && std::isfinite(step.belief_mean[i].x()))
        believed.push_back(step.belief_mean[i]);
    }
    const Rgb colour = mission.agents[i].kind == AgentKind::danger ? kDanger : kTarget;
    canvas.set_colour(colour);
    cairo_set_line_width(cr, 2.0);
    polyline(canvas, truth);
    const double dashes[] = {3.0, 3.0};
    cairo_set_dash(cr, dashes, 2, 0.0);
    canvas.set_colour(colour, 0.7);
    cairo_set_line_width(cr, 1.2);
    polyline(canvas, believed);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  std::vector<Vec2> flown;
  for (const EpisodeTraceStep& step : scene.trace.steps) flown.push_back(step.vehicle);
  canvas.set_colour(kTrack);
  cairo_set_line_width(cr, 2.5);
  polyline(canvas, flown);
  char title[160];
  std::snprintf(title, sizeof title, "%s: value %.2f in %.1f s (%s, %d classified)",
                mission.name.c_str(), scene.result.value, scene.result.sim_time_s,
                scene.result.finished ? "finished" : "not finished", scene.result.classified);
  canvas.title(title);
  canvas.scale_bar();
  // A daemon run's log has no truth (it is not on the bus): its legend says so.
  const bool has_truth = std::any_of(scene.trace.steps.begin(), scene.trace.steps.end(),
                                     [](const EpisodeTraceStep& step) { return !step.truth.empty(); });
  const std::string tracks = has_truth ? ": true / believed (dashed)" : ": believed (dashed)";
  const double legend_end =
      canvas.legend({{"flown track", kTrack, Swatch::line},
                     {"camera footprint (every 5 s)", kFootprint, Swatch::fill},
                     {"danger" + tracks, kDanger, Swatch::line},
                     {"target" + tracks, kTarget, Swatch::line},
                     {"finish area", kFinishArea, Swatch::fill},
                     {"building (no fly, no sight)", kBuilding, Swatch::fill},
                     {"no-fly zone (seen into)", kNoFlyZone, Swatch::outline},
                     {"sight blocker (overflown)", kSightBlocker, Swatch::fill},
                     {"road", kRoad, Swatch::line},
                     {"start", kStart, Swatch::triangle}});
  timeline(canvas, scene, legend_end + 16, canvas.panel_bottom() - 10);
  canvas.finish();
}

}  // namespace aloft::plot
