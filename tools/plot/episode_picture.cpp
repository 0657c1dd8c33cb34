#include "episode_picture.hpp"

#include "log_reading.hpp"
#include "world_picture.hpp"

#include "aloft/belief_t.hpp"
#include "aloft/config/config.hpp"
#include "aloft/config/episode_options.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "bridge/sim_messages.hpp"
#include "bridge/world_checks.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace aloft::plot {
namespace {

const Rgb kTrack{0.05, 0.05, 0.05};
const Rgb kFootprint{0.95, 0.75, 0.10};
const Rgb kFailsafe{0.95, 0.45, 0.10};
constexpr double kFootprintEvery_s = 5.0;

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
  // The daemon's hovering failsafes, as bands behind the terms.
  for (const FailsafeInterval& failsafe : scene.failsafes) {
    const double x0 = x_of(failsafe.begin_s);
    cairo_rectangle(cr, x0, chart_top, std::max(1.0, x_of(failsafe.end_s) - x0),
                    bottom - chart_top);
    canvas.set_colour(kFailsafe, 0.35);
    cairo_fill(cr);
  }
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
  if (lo < -0.5) {  // else the zero label is there already
    std::snprintf(text, sizeof text, "%.0f", lo);
    canvas.text(Vec2(label_x, bottom), text, 8.0, kTrack);
  }
  canvas.text(Vec2(left - 3, bottom + 12), "0", 8.0, kTrack);
  std::snprintf(text, sizeof text, "%.0f s", t_end);
  canvas.text(Vec2(right - 16, bottom + 12), text, 8.0, kTrack);
  canvas.text(Vec2(left + 0.5 * (right - left) - 18, bottom + 12), "time", 8.0, kTrack);
}

}  // namespace

EpisodeScene episode_scene(const Scenario& scenario, std::uint64_t seed) {
  EpisodeScene scene;
  scene.scenario = scenario;
  scene.result = run_episode(scenario, episode_options(AloftConfig{}), seed, nullptr, &scene.trace);
  return scene;
}

namespace {

// Builds an EpisodeScene from a log's events, one at a time, each checked by daemon/bridge as
// aloftd checks it; what fails is skipped and counted.
class LogEpisodeReader {
 public:
  void read(const lcm::LogEvent& event) {
    if (event.channel == channels_.mission) {
      if (!have_mission_) on_mission(event);
    } else if (!have_mission_) {
      ++before_mission_;  // nothing before the mission can be checked; aloftd drops it too
    } else if (event.channel == channels_.vehicle_state) {
      on_vehicle(event);
    } else if (event.channel == channels_.detections) {
      on_detections(event);
    } else if (event.channel == channels_.belief) {
      on_belief(event);
    } else if (event.channel == channels_.score) {
      on_score(event);
    } else if (event.channel == channels_.status) {
      on_status(event);
    }
  }

  // The scene; throws std::invalid_argument, naming `log_file`, without a mission or a state.
  EpisodeScene finish(const std::string& log_file) {
    if (!have_mission_) {
      throw std::invalid_argument(log_file +
                                  ": no valid ALOFT_MISSION in the log (an "
                                  "lcm-logger file of aloft's bus has one a second)");
    }
    if (!have_vehicle_)
      throw std::invalid_argument(log_file + ": no valid ALOFT_VEHICLE_STATE after its mission");
    if (before_mission_ > 0) {
      scene_.notes.push_back(std::to_string(before_mission_) +
                             " event(s) before the first valid ALOFT_MISSION, not drawn");
    }
    skipped_.report(scene_.notes);
    scene_.trace.steps.push_back(current_);  // the last state, with the final score
    if (in_failsafe_) scene_.failsafes.back().end_s = current_.time_s;  // still on at the end
    return std::move(scene_);
  }

 private:
  const Mission& mission() const { return scene_.scenario.mission; }

  void on_mission(const lcm::LogEvent& event) {
    std::optional<Mission> loaded = mission_of(event, skipped_);
    if (!loaded) return;
    scene_.scenario.mission = std::move(*loaded);
    current_.belief_mean.assign(mission().agents.size(), Vec2(NAN, NAN));
    have_mission_ = true;
  }

  void on_vehicle(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<vehicle_state_t>(event);
    if (!message) return;
    const auto state = skipped_.checked(bridge::from_message(*message, mission()), event);
    if (!state) return;
    current_.time_s = state->time_s;
    current_.vehicle = state->position;
    have_vehicle_ = true;
    if (scene_.trace.due(current_.time_s)) scene_.trace.steps.push_back(current_);
  }

  void on_detections(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<detections_t>(event);
    if (!message) return;
    const auto frame = skipped_.checked(bridge::from_message(*message, mission()), event);
    if (frame) current_.camera = frame->camera;
  }

  void on_belief(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<belief_t>(event);
    if (!message) return;
    for (const agent_belief_t& agent : message->agents) {
      const Vec2 mean(agent.mean_x_m, agent.mean_y_m);
      if (!bridge::finite(mean) || !bridge::inside_world(mean, mission())) {
        skipped_.add(event.channel, agent.agent_id + ": mean outside the world or not finite");
        continue;
      }
      for (std::size_t i = 0; i < mission().agents.size(); ++i) {
        if (mission().agents[i].id == agent.agent_id) current_.belief_mean[i] = mean;
      }
    }
  }

  void on_score(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<score_t>(event);
    if (!message) return;
    const auto report = skipped_.checked(bridge::from_message(*message), event);
    if (!report) return;
    current_.score = report->score;
    EpisodeResult& result = scene_.result;
    result.score = report->score;
    result.value = report->score.value();
    result.classified = report->classified_targets;
    result.finished = report->finished;
    result.sim_time_s = report->time_s;
  }

  // A failsafe that makes the vehicle hover (a stale vehicle state or plan) opens an interval at
  // the sim time of the latest vehicle state; the next status without one closes it.
  void on_status(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<status_t>(event);
    if (!message || !have_vehicle_) return;
    const std::int32_t code = message->failsafe_code;
    if (code < status_t::FAILSAFE_NONE || code > status_t::FAILSAFE_FINISHED) {
      skipped_.add(event.channel, "failsafe_code: " + std::to_string(code) + " unknown");
      return;
    }
    const bool hovering =
        code == status_t::FAILSAFE_VEHICLE_STALE || code == status_t::FAILSAFE_PLAN_STALE;
    if (hovering && !in_failsafe_) {
      scene_.failsafes.push_back({current_.time_s, current_.time_s, message->failsafe_state});
    } else if (!hovering && in_failsafe_) {
      scene_.failsafes.back().end_s = current_.time_s;
    }
    in_failsafe_ = hovering;
  }

  const ChannelNames channels_;
  EpisodeScene scene_;
  EpisodeTraceStep current_;
  bool have_mission_ = false, have_vehicle_ = false, in_failsafe_ = false;
  long before_mission_ = 0;
  SkipCounts skipped_;
};

}  // namespace

EpisodeScene episode_scene_from_log(const std::string& log_file) {
  LogEpisodeReader reader;
  return scene_from_log(log_file, reader);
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
    canvas.stroke_polyline(truth);
    const double dashes[] = {3.0, 3.0};
    cairo_set_dash(cr, dashes, 2, 0.0);
    canvas.set_colour(colour, 0.7);
    cairo_set_line_width(cr, 1.2);
    canvas.stroke_polyline(believed);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  std::vector<Vec2> flown;
  for (const EpisodeTraceStep& step : scene.trace.steps) flown.push_back(step.vehicle);
  canvas.set_colour(kTrack);
  cairo_set_line_width(cr, 2.5);
  canvas.stroke_polyline(flown);
  char title[200];
  std::snprintf(title, sizeof title, "%s: value %.2f in %.1f s (%s, %d classified%s)",
                mission.name.c_str(), scene.result.value, scene.result.sim_time_s,
                scene.result.finished ? "finished" : "not finished", scene.result.classified,
                scene.failsafes.empty()
                    ? ""
                    : ("; " + std::to_string(scene.failsafes.size()) + " failsafe(s)").c_str());
  canvas.title(title);
  canvas.scale_bar();
  // A daemon run's log has no truth (it is not on the bus): its legend says so.
  const bool has_truth =
      std::any_of(scene.trace.steps.begin(), scene.trace.steps.end(),
                  [](const EpisodeTraceStep& step) { return !step.truth.empty(); });
  const std::string tracks = has_truth ? ": true / believed (dashed)" : ": believed (dashed)";
  // The episode's own layers, then the world's under them.
  std::vector<LegendEntry> legend = {{"flown track", kTrack, Swatch::line},
                                     {"camera footprint (every 5 s)", kFootprint, Swatch::fill},
                                     {"danger" + tracks, kDanger, Swatch::line},
                                     {"target" + tracks, kTarget, Swatch::line}};
  const std::vector<LegendEntry> world = world_legend();
  legend.insert(legend.end(), world.begin(), world.end());
  if (!scene.failsafes.empty())
    legend.push_back({"failsafe: hovering (timeline)", kFailsafe, Swatch::fill});
  const double legend_end = canvas.legend(legend);
  timeline(canvas, scene, legend_end + 16, canvas.panel_bottom() - 10);
  canvas.finish();
}

}  // namespace aloft::plot
