#include "problem_picture.hpp"

#include "log_reading.hpp"
#include "world_picture.hpp"

#include "aloft/belief_t.hpp"
#include "aloft/config/config.hpp"
#include "aloft/plan_t.hpp"
#include "bridge/monitor_messages.hpp"

#include "aloft/planning/planner.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/planning/point_selection.hpp"
#include "aloft/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace aloft::plot {
namespace {

constexpr int kFieldCells = 70;                // per side of the utility heat map
constexpr std::size_t kUtilityParticles = 50;  // per agent, for the field
constexpr std::size_t kDrawnParticles = 150;   // per agent, as dots
const Rgb kGraph{0.25, 0.25, 0.25};
const Rgb kChosen{0.95, 0.55, 0.0};
const Rgb kGood{0.10, 0.55, 0.30};
const Rgb kBad{0.80, 0.15, 0.15};

void draw_field(Canvas& canvas, const ProblemScene& scene, const PlanningContext& context) {
  const Mission& mission = scene.scenario.mission;
  Rng rng(17);
  std::vector<ParticleSet> particles;
  for (const AgentBelief& agent : scene.belief->agents)
    particles.push_back(subsample(agent.particles, kUtilityParticles, rng));
  const MissionProgress& progress = scene.progress;
  const Box& b = mission.bounds;
  const double dx = (b.max.x() - b.min.x()) / kFieldCells,
               dy = (b.max.y() - b.min.y()) / kFieldCells;
  std::vector<double> values;
  double scale = 1e-9;
  for (int j = 0; j < kFieldCells; ++j) {
    for (int i = 0; i < kFieldCells; ++i) {
      const Vec2 p(b.min.x() + (i + 0.5) * dx, b.min.y() + (j + 0.5) * dy);
      values.push_back(expected_point_utility(context, particles, progress, p));
      scale = std::max(scale, std::abs(values.back()));
    }
  }
  cairo_t* cr = canvas.cr();
  for (int j = 0; j < kFieldCells; ++j) {
    for (int i = 0; i < kFieldCells; ++i) {
      const double v = values[static_cast<std::size_t>(j * kFieldCells + i)];
      if (v == 0.0) continue;
      const Vec2 a = canvas.to_picture(Vec2(b.min.x() + i * dx, b.min.y() + (j + 1) * dy));
      const Vec2 c = canvas.to_picture(Vec2(b.min.x() + (i + 1) * dx, b.min.y() + j * dy));
      cairo_rectangle(cr, a.x(), a.y(), c.x() - a.x() + 0.5, c.y() - a.y() + 0.5);
      canvas.set_colour(v > 0 ? kGood : kBad, 0.55 * std::sqrt(std::abs(v) / scale));
      cairo_fill(cr);
    }
  }
}

void draw_particles(Canvas& canvas, const ProblemScene& scene) {
  cairo_t* cr = canvas.cr();
  const Mission& mission = scene.scenario.mission;
  for (std::size_t k = 0; k < scene.belief->agents.size(); ++k) {
    const ParticleSet& set = scene.belief->agents[k].particles;
    const Rgb colour = mission.agents[k].kind == AgentKind::danger ? kDanger : kTarget;
    const std::size_t stride = std::max<std::size_t>(1, set.size() / kDrawnParticles);
    canvas.set_colour(colour, 0.6);
    for (std::size_t j = 0; j < set.size(); j += stride) {
      const Vec2 p = canvas.to_picture(Vec2(set.x[j], set.y[j]));
      cairo_new_path(cr);
      cairo_arc(cr, p.x(), p.y(), 1.6, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    }
  }
}

void draw_problem(Canvas& canvas, const ProblemScene& scene) {
  cairo_t* cr = canvas.cr();
  const Problem& problem = scene.plan.problem;
  canvas.set_colour(kGraph, 0.55);
  cairo_set_line_width(cr, 1.0);
  for (const ProblemEdge& edge : problem.edges) canvas.stroke_polyline(edge.path.waypoints);
  if (scene.plan.has_action && scene.plan.action.kind == ActionKind::fly) {
    canvas.set_colour(kChosen);
    cairo_set_line_width(cr, 3.5);
    canvas.stroke_polyline(problem.edges[scene.plan.action.edge].path.waypoints);
  }
  for (std::size_t n = 0; n < problem.nodes.size(); ++n) {
    const Vec2 q = canvas.to_picture(problem.nodes[n]);
    cairo_new_path(cr);
    cairo_arc(cr, q.x(), q.y(), n == 0 ? 6.0 : 4.5, 0, 2 * std::numbers::pi);
    canvas.set_colour(n == 0 ? kStart : Rgb{1, 1, 1});
    cairo_fill_preserve(cr);
    canvas.set_colour(kGraph);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    canvas.text(Vec2(q.x() + 6, q.y() + 12), std::to_string(n), 9.0, kGraph);
  }
  if (scene.plan.has_action && scene.plan.action.kind != ActionKind::fly) {
    const Vec2 q = canvas.to_picture(problem.nodes[0]);
    cairo_new_path(cr);
    cairo_arc(cr, q.x(), q.y(), 11.0, 0, 2 * std::numbers::pi);
    canvas.set_colour(kChosen);
    cairo_set_line_width(cr, 3.0);
    cairo_stroke(cr);
  }
}

std::string action_words(const ProblemScene& scene) {
  if (!scene.plan.has_action) return "no action";
  const PlanAction& a = scene.plan.action;
  switch (a.kind) {
    case ActionKind::fly:
      return "fly to node " + std::to_string(scene.plan.problem.edges[a.edge].to);
    case ActionKind::classify: return "classify " + scene.scenario.mission.agents[a.target].id;
    case ActionKind::finish: return "finish";
  }
  return "";
}

}  // namespace

ProblemScene problem_scene(const Scenario& scenario, std::uint64_t seed, double at_s) {
  const double duration_s = scenario.mission.duration_s;
  if (!(at_s >= 0.0 && at_s < duration_s)) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "--at %g: a replan's time is from 0 to before the mission's "
                  "end (%g s)",
                  at_s, duration_s);
    throw std::invalid_argument(why);
  }
  ProblemScene scene;
  scene.scenario = scenario;
  const Mission& mission = scenario.mission;
  Rng rng = Rng(seed).split(1);
  Estimator estimator(mission, rng);
  Simulator sim(scenario);
  Command hover;  // the default command: hover where the vehicle is
  double last_frame_s = 0.0;
  while (sim.time_s() + 1e-9 < at_s && !sim.ended()) {
    for (const SensorFrame& frame : sim.step(std::min(0.05, at_s - sim.time_s()), hover).frames) {
      estimator.tick(frame.time_s - last_frame_s, frame.camera, frame.detections, rng);
      last_frame_s = frame.time_s;
    }
  }
  scene.belief = estimator.snapshot();
  scene.time_s = sim.time_s();
  const PlannerParameters parameters;
  scene.context = std::make_shared<const PlanningContext>(mission, parameters);
  scene.progress.classified.assign(mission.agents.size(), false);
  Rng planner = Rng(seed).split(2);
  scene.plan = replan(*scene.context, parameters, *scene.belief, sim.vehicle_position(),
                      scene.time_s, scene.progress, Deadline::never(), planner);
  return scene;
}

namespace {

// The mission, and the plan and belief to draw, from a log's events one at a time.
class LogProblemReader {
 public:
  explicit LogProblemReader(double at_s) : at_s_(at_s) {}

  void read(const lcm::LogEvent& event) {
    if (event.channel == channels_.mission) {
      if (!mission_) mission_ = mission_of(event, skipped_);
    } else if (!mission_) {
      return;  // nothing before the mission can be checked
    } else if (event.channel == channels_.belief) {
      on_belief(event);
    } else if (event.channel == channels_.plan) {
      on_plan(event);
    }
  }

  ProblemScene finish(const std::string& log_file) {
    if (!mission_) throw std::invalid_argument(log_file + ": no valid ALOFT_MISSION in the log");
    if (!plan_) throw std::invalid_argument(log_file + ": no valid ALOFT_PLAN after its mission");
    const std::shared_ptr<const bridge::DecodedBelief>& belief =
        plan_belief_ ? plan_belief_ : first_belief_;
    if (!belief)
      throw std::invalid_argument(log_file + ": no valid ALOFT_BELIEF after its mission");
    ProblemScene scene;
    scene.scenario.mission = *mission_;
    scene.context = std::make_shared<const PlanningContext>(*mission_, PlannerParameters{});
    scene.belief = std::make_shared<const BeliefSnapshot>(belief->belief);
    scene.progress = belief->progress;
    scene.plan = plan_->plan;
    scene.time_s = plan_->time_s;
    scene.from_log = true;
    skipped_.report(scene.notes);
    return scene;
  }

 private:
  void on_belief(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<belief_t>(event);
    if (!message) return;
    auto belief = skipped_.checked(bridge::from_message(*message, *mission_), event);
    if (!belief) return;
    latest_belief_ = std::make_shared<const bridge::DecodedBelief>(std::move(*belief));
    if (!first_belief_) first_belief_ = latest_belief_;
  }

  void on_plan(const lcm::LogEvent& event) {
    const auto message = skipped_.decoded<plan_t>(event);
    if (!message) return;
    auto plan = skipped_.checked(bridge::from_message(*message, *mission_), event);
    // The last plan at or before at_s, or the first of all when there is none.
    if (!plan || (plan_ && plan->time_s > at_s_)) return;
    plan_ = std::move(plan);
    plan_belief_ = latest_belief_;
  }

  const double at_s_;
  const ChannelNames channels_;
  std::optional<Mission> mission_;
  std::optional<bridge::DecodedPlan> plan_;
  // Shared, not copied: a plan keeps the belief that was latest when it came.
  std::shared_ptr<const bridge::DecodedBelief> latest_belief_, first_belief_, plan_belief_;
  SkipCounts skipped_;
};

}  // namespace

ProblemScene problem_scene_from_log(const std::string& log_file, double at_s) {
  LogProblemReader reader(at_s);
  return scene_from_log(log_file, reader);
}

void problem_picture(Canvas& canvas, const ProblemScene& scene) {
  const Mission& mission = scene.scenario.mission;
  canvas.set_world(mission.bounds);
  draw_world(canvas, mission);
  draw_field(canvas, scene, *scene.context);
  draw_obstacles(canvas, mission);
  draw_particles(canvas, scene);
  draw_problem(canvas, scene);
  char title[160];
  std::snprintf(title, sizeof title, "%s%s at %.1f s: %zu points, %zu paths; chosen: %s",
                mission.name.c_str(), scene.from_log ? ", aloftd's replan" : "", scene.time_s,
                scene.plan.problem.nodes.size() - 1, scene.plan.problem.edges.size(),
                action_words(scene).c_str());
  canvas.title(title);
  canvas.scale_bar();
  std::vector<LegendEntry> legend = world_legend();
  legend.push_back({"point utility > 0", kGood, Swatch::fill});
  legend.push_back({"point utility < 0", kBad, Swatch::fill});
  legend.push_back({"danger particles", kDanger, Swatch::dot});
  legend.push_back({"target particles", kTarget, Swatch::dot});
  legend.push_back({"vehicle (node 0)", kStart, Swatch::dot});
  legend.push_back({"selected point (node n)", kGraph, Swatch::point});
  legend.push_back({"problem path", kGraph, Swatch::line});
  legend.push_back({"chosen action", kChosen, Swatch::line});
  canvas.legend(legend);
  canvas.finish();
}

}  // namespace aloft::plot
