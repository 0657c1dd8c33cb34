#include "aloft/sim/scripted_pilot.hpp"

#include "aloft/geometry/segment.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

constexpr double kGridSpacing_m = 10.0;
constexpr double kEstimateMemory_s = 5.0;
constexpr std::size_t kRecentFrames = 5;
constexpr std::size_t kSeenFrames =
    3;  // of kRecentFrames: a spurious detection (p = 1 − γ) rarely repeats
constexpr double kReplanPeriod_s = 2.0;
constexpr double kSearchTime_s = 15.0;
constexpr double kSearchTurnRate_radps = 1.0;
constexpr double kClassifyLimit_s = 20.0;
constexpr double kTargetLimit_s = 90.0;
constexpr double kFinishSlack_s = 10.0;
constexpr double kClassifyStandoff_m = 10.0;

// Straight-segment routes that keep a clearance from the no_fly obstacles.
class Router {
 public:
  Router(const Mission& mission, double clearance_m)
      : bounds_(mission.bounds), clearance_m_(clearance_m), no_fly_(no_fly_polygons(mission)) {
    for (double x = bounds_.min.x() + 0.5 * kGridSpacing_m; x < bounds_.max.x();
         x += kGridSpacing_m) {
      for (double y = bounds_.min.y() + 0.5 * kGridSpacing_m; y < bounds_.max.y();
           y += kGridSpacing_m) {
        if (clearance({x, y}) >= clearance_m_) grid_.emplace_back(x, y);
      }
    }
  }

  double clearance(const Vec2& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Polygon& polygon : no_fly_) {
      best = std::min(best, polygon.contains(p) ? 0.0 : polygon.distance_to_boundary(p));
    }
    return best;
  }

  bool is_free_point(const Vec2& p) const {
    return bounds_.contains(p) && clearance(p) >= clearance_m_;
  }

  // Every point of ab at least margin_m from every no_fly polygon (and not inside one).
  bool is_free(const Vec2& a, const Vec2& b, double margin_m) const {
    if (!bounds_.contains(a) || !bounds_.contains(b)) return false;
    for (const Polygon& polygon : no_fly_) {
      const Box& box = polygon.bounds();
      if (std::max(a.x(), b.x()) < box.min.x() - margin_m ||
          std::min(a.x(), b.x()) > box.max.x() + margin_m ||
          std::max(a.y(), b.y()) < box.min.y() - margin_m ||
          std::min(a.y(), b.y()) > box.max.y() + margin_m)
        continue;
      if (polygon.contains(a) || polygon.contains(b)) return false;
      for (std::size_t e = 0; e < polygon.size(); ++e) {
        if (distance_segment_to_segment(a, b, polygon.vertex(e), polygon.edge_end(e)) < margin_m)
          return false;
      }
    }
    return true;
  }

  // Waypoints from `from` to `to`, or nothing. The first segment may start closer to an obstacle
  // than the clearance (the vehicle's start), so its margin is relaxed to half the start's.
  std::optional<std::vector<Vec2>> route(const Vec2& from, const Vec2& to) const {
    const double first_margin = std::min(clearance_m_, 0.5 * clearance(from));
    if (is_free(from, to, first_margin)) return std::vector<Vec2>{to};
    std::vector<std::size_t> from_side, to_side;
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      if (is_free(from, grid_[i], first_margin)) from_side.push_back(i);
      if (is_free(grid_[i], to, clearance_m_)) to_side.push_back(i);
    }
    std::optional<std::vector<Vec2>> best;
    double best_m = std::numeric_limits<double>::infinity();
    for (std::size_t i : from_side) {
      if (!std::binary_search(to_side.begin(), to_side.end(), i)) continue;
      const double length_m = (grid_[i] - from).norm() + (to - grid_[i]).norm();
      if (length_m < best_m) best_m = length_m, best = std::vector<Vec2>{grid_[i], to};
    }
    if (best) return best;
    for (std::size_t i : from_side) {
      for (std::size_t j : to_side) {
        const double length_m =
            (grid_[i] - from).norm() + (grid_[j] - grid_[i]).norm() + (to - grid_[j]).norm();
        if (length_m >= best_m || !is_free(grid_[i], grid_[j], clearance_m_)) continue;
        best_m = length_m;
        best = std::vector<Vec2>{grid_[i], grid_[j], to};
      }
    }
    return best;
  }

  // A free point to fly to near p: p itself, or the nearest grid point that sees p.
  std::optional<Vec2> free_point_near(const Vec2& p, const SightBlockers& sight) const {
    if (is_free_point(p)) return p;
    std::optional<Vec2> best;
    double best_m = std::numeric_limits<double>::infinity();
    for (const Vec2& g : grid_) {
      const double d = (g - p).norm();
      if (d < best_m && sight.clear(g, p)) best_m = d, best = g;
    }
    return best;
  }

  // A free point inside `area` near p, or nothing.
  std::optional<Vec2> free_point_in(const Box& area, const Vec2& p) const {
    const Vec2 inset(std::min(1.0, 0.25 * area.size().x()), std::min(1.0, 0.25 * area.size().y()));
    const Vec2 nearest = Box{area.min + inset, area.max - inset}.clamp(p);
    if (is_free_point(nearest)) return nearest;
    if (is_free_point(area.center())) return area.center();
    std::optional<Vec2> best;
    double best_m = std::numeric_limits<double>::infinity();
    for (const Vec2& g : grid_) {
      if (area.contains(g) && (g - p).norm() < best_m) best_m = (g - p).norm(), best = g;
    }
    return best;
  }

  static double length_m(const Vec2& from, const std::vector<Vec2>& path) {
    double total = 0.0;
    Vec2 at = from;
    for (const Vec2& p : path) total += (p - at).norm(), at = p;
    return total;
  }

 private:
  Box bounds_;
  double clearance_m_;
  std::vector<Polygon> no_fly_;
  std::vector<Vec2> grid_;
};

double heading_to(const Vec2& from, const Vec2& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

class Pilot {
 public:
  Pilot(const Scenario& scenario, const ScriptedPilotOptions& options)
      : dt_s_(options.dt_s),
        clearance_m_(options.clearance_m),
        mission_(scenario.mission),
        router_(mission_, options.clearance_m),
        sight_(sight_blocking_polygons(mission_)) {
    for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
      if (mission_.agents[i].kind == AgentKind::target) targets_.push_back(static_cast<int>(i));
    }
    const Vec2 start = mission_.vehicle.start;
    std::sort(targets_.begin(), targets_.end(), [&](int a, int b) {
      return (mission_.agents[a].prior.mean - start).norm() <
             (mission_.agents[b].prior.mean - start).norm();
    });
  }

  Command decide(const Simulator& sim, const StepResult& last) {
    observe(last);
    const double now_s = sim.time_s();
    if (phase_ != Phase::finish && phase_ != Phase::idle && finish_is_due(sim)) start_finish(sim);
    if (phase_ == Phase::start || (is_target_phase() && target_done(sim, now_s))) next_target(sim);
    switch (phase_) {
      case Phase::approach: return approach(sim);
      case Phase::search: return search(sim);
      case Phase::classify: return classify(sim);
      case Phase::finish: return keep_flying(sim, Action::finish);
      default: return hover(sim);
    }
  }

 private:
  enum class Phase { start, approach, search, classify, finish, idle };

  bool is_target_phase() const {
    return phase_ == Phase::approach || phase_ == Phase::search || phase_ == Phase::classify;
  }

  const AgentSpec& target_spec() const { return mission_.agents[targets_[next_ - 1]]; }
  int target_index() const { return targets_[next_ - 1]; }

  void observe(const StepResult& last) {
    for (const SensorFrame& frame : last.frames) {
      if (!is_target_phase()) continue;
      const auto& detection = frame.detections[static_cast<std::size_t>(target_index())];
      recent_.push_back(detection);
      if (recent_.size() > kRecentFrames) recent_.pop_front();
      if (auto seen = consistent_estimate()) estimate_ = seen, estimate_time_s_ = frame.time_s;
    }
  }

  // The target counts as seen when kSeenFrames of the recent detections agree: lie within the
  // noise radius R of their coordinate-wise median. Spurious detections (uniform in the
  // footprint) rarely repeat, and more rarely still in the same place; the estimate is the mean
  // of the agreeing ones.
  std::optional<Vec2> consistent_estimate() const {
    std::vector<Vec2> points;
    for (const auto& d : recent_) {
      if (d) points.push_back(*d);
    }
    if (points.size() < kSeenFrames) return std::nullopt;
    std::vector<double> xs, ys;
    for (const Vec2& p : points) xs.push_back(p.x()), ys.push_back(p.y());
    auto median = [](std::vector<double>& v) {
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    const Vec2 centre(median(xs), median(ys));
    const double agree_m = mission_.sensor.p_max / mission_.sensor.alpha_per_m;
    Vec2 sum(0.0, 0.0);
    std::size_t agreeing = 0;
    for (const Vec2& p : points) {
      if ((p - centre).norm() <= agree_m) sum += p, ++agreeing;
    }
    if (agreeing < kSeenFrames) return std::nullopt;
    return Vec2(sum / static_cast<double>(agreeing));
  }

  Vec2 estimate(double now_s) const {
    if (estimate_ && now_s - estimate_time_s_ <= kEstimateMemory_s) return *estimate_;
    return target_spec().prior.mean;
  }

  bool target_done(const Simulator& sim, double now_s) const {
    return sim.classified(static_cast<std::size_t>(target_index())) ||
           classify_time_s_ > kClassifyLimit_s || now_s - target_start_s_ > kTargetLimit_s ||
           (phase_ == Phase::search && now_s - phase_start_s_ > kSearchTime_s);
  }

  void next_target(const Simulator& sim) {
    recent_.clear();
    estimate_.reset();
    classify_time_s_ = 0.0;
    target_start_s_ = sim.time_s();
    route_.clear();
    if (next_ >= targets_.size()) {
      start_finish(sim);
      return;
    }
    ++next_;
    enter(Phase::approach, sim);
  }

  void enter(Phase phase, const Simulator& sim) {
    phase_ = phase;
    phase_start_s_ = sim.time_s();
    planned_at_s_ = -std::numeric_limits<double>::infinity();
  }

  // The trip to the best finish area (by reward) at 1.3 times the straight line, with some slack.
  bool finish_is_due(const Simulator& sim) const {
    const FinishArea* best = best_area_by_reward();
    if (best == nullptr) return false;
    const double trip_s =
        1.3 * (best->area.center() - sim.vehicle_position()).norm() / mission_.vehicle.speed_mps;
    return mission_.duration_s - sim.time_s() < trip_s + kFinishSlack_s;
  }

  const FinishArea* best_area_by_reward() const {
    const FinishArea* best = nullptr;
    for (const FinishArea& area : mission_.finish_areas) {
      if (best == nullptr || area.reward > best->reward) best = &area;
    }
    return best;
  }

  void start_finish(const Simulator& sim) {
    const Vec2 at = sim.vehicle_position();
    double best_value = -std::numeric_limits<double>::infinity();
    std::optional<std::vector<Vec2>> best;
    for (const FinishArea& area : mission_.finish_areas) {
      const auto goal = router_.free_point_in(area.area, at);
      if (!goal) continue;
      const auto path = router_.route(at, *goal);
      if (!path) continue;
      const double value = area.reward - mission_.time_cost_per_s * Router::length_m(at, *path) /
                                             mission_.vehicle.speed_mps;
      if (value > best_value) best_value = value, best = path;
    }
    phase_ = best ? Phase::finish : Phase::idle;
    route_ = best ? *best : std::vector<Vec2>{};
    fresh_route_ = true;
  }

  Command approach(const Simulator& sim) {
    const double now_s = sim.time_s();
    const Vec2 at = sim.vehicle_position();
    const Vec2 goal_estimate = estimate(now_s);
    const double near_m = 0.6 * target_spec().classification_radius_m;
    if (estimate_ && now_s - estimate_time_s_ < 0.5 && (goal_estimate - at).norm() < near_m) {
      enter(Phase::classify, sim);
      return classify(sim);
    }
    if (now_s - planned_at_s_ >= kReplanPeriod_s) {
      planned_at_s_ = now_s;
      const auto goal = router_.free_point_near(goal_estimate, sight_);
      const auto path = goal ? router_.route(at, *goal) : std::nullopt;
      if (!path) {
        next_target(sim);  // unreachable: give it up
        return phase_ == Phase::finish ? keep_flying(sim, Action::finish) : hover(sim);
      }
      route_ = *path;
      fresh_route_ = true;
    }
    if (!fresh_route_ && sim.remaining_waypoints().empty()) {
      enter(Phase::search, sim);
      return search(sim);
    }
    heading_ = (goal_estimate - at).norm() < mission_.vehicle.camera_range_m
                   ? heading_to(at, goal_estimate)
                   : ahead(sim);
    return keep_flying(sim, Action::fly);
  }

  Command search(const Simulator& sim) {
    if (estimate_ && sim.time_s() - estimate_time_s_ < 0.5) {
      enter(Phase::approach, sim);
      return approach(sim);
    }
    heading_ += kSearchTurnRate_radps * dt_s_;
    return hover(sim);
  }

  Command classify(const Simulator& sim) {
    const double now_s = sim.time_s();
    const Vec2 at = sim.vehicle_position();
    const Vec2 goal_estimate = estimate(now_s);
    const bool lost = !estimate_ || now_s - estimate_time_s_ > 2.0;
    if (lost || (goal_estimate - at).norm() > 0.8 * target_spec().classification_radius_m) {
      enter(Phase::approach, sim);
      return approach(sim);
    }
    classify_time_s_ += dt_s_;
    heading_ = heading_to(at, goal_estimate);
    Command command = make(Action::classify);
    command.target = target_index();
    // Close in while classifying: the intensity grows as the distance shrinks.
    const double distance_m = (goal_estimate - at).norm();
    if (distance_m > kClassifyStandoff_m) {
      const Vec2 closer = at + (goal_estimate - at) * (1.0 - kClassifyStandoff_m / distance_m);
      if (router_.is_free(at, closer, std::min(clearance_m_, 0.5 * router_.clearance(at))))
        command.waypoints = {closer};
    }
    return command;
  }

  double ahead(const Simulator& sim) const {
    const Vec2 v = sim.vehicle_velocity();
    return v.squaredNorm() > 0.0 ? std::atan2(v.y(), v.x()) : heading_;
  }

  Command keep_flying(const Simulator& sim, Action action) {
    Command command = make(action);
    if (fresh_route_) {
      command.waypoints = route_;
      fresh_route_ = false;
    } else {
      const auto remaining = sim.remaining_waypoints();
      command.waypoints.assign(remaining.begin(), remaining.end());
    }
    if (action == Action::finish) heading_ = ahead(sim);
    return command;
  }

  Command hover(const Simulator&) { return make(Action::hover); }

  Command make(Action action) {
    Command command;
    command.sequence = ++sequence_;
    command.action = action;
    command.camera_heading_rad = std::remainder(heading_, 2.0 * std::numbers::pi);
    return command;
  }

  double dt_s_;
  double clearance_m_;
  const Mission& mission_;
  Router router_;
  SightBlockers sight_;
  std::vector<int> targets_;
  std::size_t next_ = 0;  // targets_[next_ - 1] is the current one
  Phase phase_ = Phase::start;
  double phase_start_s_ = 0.0;
  double target_start_s_ = 0.0;
  double classify_time_s_ = 0.0;
  double planned_at_s_ = -std::numeric_limits<double>::infinity();
  std::deque<std::optional<Vec2>> recent_;
  std::optional<Vec2> estimate_;
  double estimate_time_s_ = 0.0;
  std::vector<Vec2> route_;
  bool fresh_route_ = false;
  double heading_ = 0.0;
  std::uint64_t sequence_ = 0;
};

}  // namespace

EpisodeSummary run_scripted_episode(const Scenario& scenario, const ScriptedPilotOptions& options) {
  if (!(options.dt_s > 0.0) || !std::isfinite(options.dt_s))
    throw std::invalid_argument("run_scripted_episode: dt_s = " + std::to_string(options.dt_s) +
                                " must be positive and finite");
  Simulator sim(scenario);
  Pilot pilot(sim.scenario(), options);
  StepResult last;
  while (!sim.ended()) last = sim.step(options.dt_s, pilot.decide(sim, last));
  EpisodeSummary summary;
  summary.score = sim.score();
  summary.sim_time_s = sim.time_s();
  summary.refused_commands = sim.refused_commands();
  summary.classified = sim.classified_count();
  summary.finished = sim.episode_end() == EpisodeEnd::finished;
  return summary;
}

void write_summary_json(const EpisodeSummary& summary, std::ostream& out) {
  const auto old_precision = out.precision(10);
  const Score& s = summary.score;
  out << "{\"value\": " << s.value() << ", \"time_cost\": " << s.time_cost
      << ", \"danger_cost\": " << s.danger_cost
      << ", \"classification_reward\": " << s.classification_reward
      << ", \"finish_reward\": " << s.finish_reward << ", \"sim_time_s\": " << summary.sim_time_s
      << ", \"refused_commands\": " << summary.refused_commands
      << ", \"classified\": " << summary.classified
      << ", \"finished\": " << (summary.finished ? "true" : "false") << "}\n";
  out.precision(old_precision);
}

}  // namespace aloft
