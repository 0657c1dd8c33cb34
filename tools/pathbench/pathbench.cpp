// aloft-pathbench: aloft's PathPlanner against OMPL's PRM on the same random worlds and the same
// query pairs, printed as one Markdown table (docs/benchmarks-path-planner.md). A tool, not
// libaloft: it reads the wall clock and OMPL runs a thread of its own during each solve.
//
// OMPL's side, per world: a RealVectorStateSpace(2) over the bounds; a state is valid when it is
// inside them and CollisionWorld::clearance ≥ margin; a motion is valid by CollisionWorld's FCL
// capsule test (`--motion segment`, exact, the default) or by OMPL's DiscreteMotionValidator at
// `--resolution` metres (`--motion discrete`). geometric::PRM grows its roadmap for a fixed time
// (`--construct`), then each pair is one solve() with a path-length objective that any path
// satisfies, so solve returns at the first path on the roadmap (the multi-query use PRM is made
// for); OMPL's PathSimplifier (reduceVertices + shortcutPath) is timed on top of it.
// The optimum: aloft's PathPlanner with a corner step of π/64; its paths are valid, so it is at
// least the true optimum, and at most r'(2k·tan(θ/2k) − θ) ≤ 2.5 mm longer per wrapped 90° corner.
#include "aloft/core/random.hpp"
#include "aloft/geometry/collision_world.hpp"
#include "aloft/planning/path_planner.hpp"
#include "aloft/world/random_world.hpp"

#include "command_line.hpp"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace aloft {
namespace {

struct Options {
  int worlds = 20;
  int pairs = 50;
  std::uint64_t first_seed = 3000;
  double margin_m = 2.0;
  double construct_s = 0.1;
  double solve_limit_s = 1.0;
  std::string motion = "segment";
  double resolution_m = 0.1;
  int repeats = 20;  // our query is timed over this many runs (it is a few µs)
};

using Clock = std::chrono::steady_clock;

double microseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// CPU time of the whole process (OMPL's solve thread included), µs: on a shared machine the
// wall clock also counts the time a thread waits for a core.
double process_cpu_us() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e6 + static_cast<double>(now.tv_nsec) * 1e-3;
}

Vec2 to_vec(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1]};
}

// The exact motion test: FCL's capsule sweep of CollisionWorld, the same query the planner's
// roadmap edges use.
class SegmentMotionValidator : public ob::MotionValidator {
 public:
  SegmentMotionValidator(const ob::SpaceInformationPtr& si, const CollisionWorld& collision,
                         double margin_m)
      : ob::MotionValidator(si), collision_(collision), margin_m_(margin_m) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return si_->isValid(s2) && collision_.is_segment_free(to_vec(s1), to_vec(s2), margin_m_);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const CollisionWorld& collision_;
  double margin_m_;
};

// OMPL's multi-query use without solve()'s machinery: the two ends become milestones (joined to
// their nearest neighbours by the motion check) and A* runs on the roadmap, on this thread, with
// no roadmap growth. PRM's own protected steps, so this is OMPL's query at its cheapest.
class RoadmapQuery : public og::PRM {
 public:
  using og::PRM::PRM;
  ob::PathPtr query(const ob::State* a, const ob::State* b) {
    const Vertex start = addMilestone(si_->cloneState(a));
    const Vertex goal = addMilestone(si_->cloneState(b));
    if (!sameComponent(start, goal)) return nullptr;
    return constructSolution(start, goal);
  }
};

struct Sample {
  double ours_us = 0.0;  // wall clock
  double ompl_us = 0.0;
  double simplify_us = 0.0;
  double ours_cpu_us = 0.0;  // process CPU time
  double ompl_cpu_us = 0.0;
  double simplify_cpu_us = 0.0;
  double query_us = 0.0;  // RoadmapQuery
  double query_cpu_us = 0.0;
  double query_m = 0.0;
  bool query_found = false;
  double optimum_m = 0.0;
  double ours_m = 0.0;
  double ompl_m = 0.0;
  double simplified_m = 0.0;
  bool ompl_found = false;
  bool straight = false;  // the straight segment is free: our planner returns it at once
};

struct WorldFigures {
  double build_ms = 0.0;
  unsigned long milestones = 0;
};

std::vector<Vec2> free_pairs(const PathPlanner& planner, const Box& bounds, Rng& rng, int pairs) {
  std::vector<Vec2> points;
  while (static_cast<int>(points.size()) < 2 * pairs) {
    const Vec2 p{rng.uniform(bounds.min.x(), bounds.max.x()),
                 rng.uniform(bounds.min.y(), bounds.max.y())};
    if (planner.is_free(p)) points.push_back(p);
  }
  return points;
}

ob::ScopedState<> state_at(const ob::StateSpacePtr& space, const Vec2& p) {
  ob::ScopedState<> state(space);
  state[0] = p.x();
  state[1] = p.y();
  return state;
}

WorldFigures run_world(const Options& options, std::uint64_t seed, std::vector<Sample>& samples) {
  const Mission mission = make_random_world(seed).mission;
  std::vector<Polygon> no_fly;
  for (const Obstacle& obstacle : mission.obstacles)
    if (obstacle.no_fly) no_fly.push_back(obstacle.polygon);
  const CollisionWorld collision(no_fly);
  WorldFigures figures;

  const Clock::time_point build_start = Clock::now();
  const PathPlanner planner(mission, options.margin_m);
  figures.build_ms = microseconds_since(build_start) / 1000.0;
  const PathPlanner reference(mission, options.margin_m, {std::numbers::pi / 64.0});

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, mission.bounds.min.x());
  bounds.setLow(1, mission.bounds.min.y());
  bounds.setHigh(0, mission.bounds.max.x());
  bounds.setHigh(1, mission.bounds.max.y());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const double margin_m = options.margin_m;
  si->setStateValidityChecker([&, margin_m](const ob::State* state) {
    const Vec2 p = to_vec(state);
    return mission.bounds.contains(p) && collision.clearance(p) >= margin_m;
  });
  if (options.motion == "segment") {
    si->setMotionValidator(std::make_shared<SegmentMotionValidator>(si, collision, margin_m));
  } else {
    si->setStateValidityCheckingResolution(options.resolution_m / space->getMaximumExtent());
  }
  si->setup();

  Rng rng(seed * 7919 + 1);
  const std::vector<Vec2> ends = free_pairs(planner, mission.bounds, rng, options.pairs);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(objective->infiniteCost());  // the first path found will do
  auto problem_for = [&](const Vec2& a, const Vec2& b) {
    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    problem->setStartAndGoalStates(state_at(space, a), state_at(space, b));
    problem->setOptimizationObjective(objective);
    return problem;
  };

  RoadmapQuery prm(si);
  prm.setProblemDefinition(problem_for(ends[0], ends[1]));
  prm.setup();
  prm.constructRoadmap(ob::timedPlannerTerminationCondition(options.construct_s));
  figures.milestones = prm.milestoneCount();
  og::PathSimplifier simplifier(si);

  for (int k = 0; k < options.pairs; ++k) {
    const Vec2& a = ends[2 * k];
    const Vec2& b = ends[2 * k + 1];
    Sample sample;
    const Clock::time_point ours_start = Clock::now();
    const double ours_cpu_start = process_cpu_us();
    std::optional<Path> ours;
    for (int r = 0; r < options.repeats; ++r) ours = planner.plan(a, b);
    sample.ours_cpu_us = (process_cpu_us() - ours_cpu_start) / options.repeats;
    sample.ours_us = microseconds_since(ours_start) / options.repeats;
    const auto optimum = reference.plan(a, b);
    if (!ours || !optimum) continue;  // never in this family: every free point is connected
    sample.ours_m = ours->length_m;
    sample.optimum_m = optimum->length_m;
    sample.straight = ours->waypoints.size() == 2;

    prm.clearQuery();
    auto problem = problem_for(a, b);
    prm.setProblemDefinition(problem);
    const Clock::time_point ompl_start = Clock::now();
    const double ompl_cpu_start = process_cpu_us();
    const ob::PlannerStatus status =
        prm.solve(ob::timedPlannerTerminationCondition(options.solve_limit_s));
    sample.ompl_cpu_us = process_cpu_us() - ompl_cpu_start;
    sample.ompl_us = microseconds_since(ompl_start);
    sample.ompl_found = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (sample.ompl_found) {
      og::PathGeometric path = *problem->getSolutionPath()->as<og::PathGeometric>();
      sample.ompl_m = path.length();
      const Clock::time_point simplify_start = Clock::now();
      const double simplify_cpu_start = process_cpu_us();
      simplifier.reduceVertices(path);
      simplifier.shortcutPath(path);
      sample.simplify_cpu_us = process_cpu_us() - simplify_cpu_start;
      sample.simplify_us = microseconds_since(simplify_start);
      sample.simplified_m = path.length();
    }
    prm.clearQuery();
    const Clock::time_point query_start = Clock::now();
    const double query_cpu_start = process_cpu_us();
    const ob::PathPtr roadmap_path = prm.query(state_at(space, a).get(), state_at(space, b).get());
    sample.query_cpu_us = process_cpu_us() - query_cpu_start;
    sample.query_us = microseconds_since(query_start);
    sample.query_found = roadmap_path != nullptr;
    if (roadmap_path) sample.query_m = roadmap_path->as<og::PathGeometric>()->length();
    samples.push_back(sample);
  }
  return figures;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

void print_row(const char* name, const std::vector<double>& wall_us,
               const std::vector<double>& cpu_us, const std::vector<double>& ratios,
               std::size_t queries) {
  std::printf("| %s | %zu | %.1f | %.1f | %.1f | %.4f | %.4f |\n", name, queries, median(wall_us),
              quantile(wall_us, 0.9), median(cpu_us), mean(ratios),
              ratios.empty() ? 0.0 : *std::max_element(ratios.begin(), ratios.end()));
}

// One table for the samples selected by `keep`.
void print_table(const std::vector<Sample>& samples, const std::function<bool(const Sample&)>& keep,
                 const char* title) {
  std::vector<double> ours_us, ompl_us, simplified_us, ours_cpu, ompl_cpu, simplified_cpu;
  std::vector<double> ours_ratio, ompl_ratio, simplified_ratio, query_us, query_cpu, query_ratio;
  std::size_t kept = 0, ompl_failed = 0, query_failed = 0;
  for (const Sample& s : samples) {
    if (!keep(s)) continue;
    ++kept;
    ours_us.push_back(s.ours_us);
    ours_cpu.push_back(s.ours_cpu_us);
    ours_ratio.push_back(s.ours_m / s.optimum_m);
    ompl_us.push_back(s.ompl_us);
    ompl_cpu.push_back(s.ompl_cpu_us);
    query_us.push_back(s.query_us);
    query_cpu.push_back(s.query_cpu_us);
    if (s.query_found) {
      query_ratio.push_back(s.query_m / s.optimum_m);
    } else {
      ++query_failed;
    }
    if (!s.ompl_found) {
      ++ompl_failed;
      continue;
    }
    simplified_us.push_back(s.ompl_us + s.simplify_us);
    simplified_cpu.push_back(s.ompl_cpu_us + s.simplify_cpu_us);
    ompl_ratio.push_back(s.ompl_m / s.optimum_m);
    simplified_ratio.push_back(s.simplified_m / s.optimum_m);
  }
  std::printf(
      "\n%s (%zu pairs; OMPL's solve() found no path within the limit for %zu, its "
      "roadmap alone had none for %zu)\n\n",
      title, kept, ompl_failed, query_failed);
  std::printf(
      "| planner | queries | median query µs (wall) | p90 µs (wall) | median µs (CPU) | "
      "length / optimum, mean | max |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  print_row("aloft PathPlanner", ours_us, ours_cpu, ours_ratio, kept);
  print_row("OMPL PRM", ompl_us, ompl_cpu, ompl_ratio, kept);
  print_row("OMPL PRM + simplifier", simplified_us, simplified_cpu, simplified_ratio, kept);
  print_row("OMPL PRM roadmap query (no solve thread)", query_us, query_cpu, query_ratio, kept);
  std::printf(
      "\nMedian query time, OMPL PRM / aloft: %.0fx wall, %.0fx CPU; with the simplifier: "
      "%.0fx wall, %.0fx CPU\n",
      median(ompl_us) / median(ours_us), median(ompl_cpu) / median(ours_cpu),
      median(simplified_us) / median(ours_us), median(simplified_cpu) / median(ours_cpu));
  std::printf("Median query time, OMPL roadmap query / aloft: %.0fx wall, %.0fx CPU\n",
              median(query_us) / median(ours_us), median(query_cpu) / median(ours_cpu));
}

int run(const Options& options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::vector<Sample> samples;
  std::vector<double> build_ms, milestones;
  for (int w = 0; w < options.worlds; ++w) {
    const WorldFigures figures = run_world(options, options.first_seed + w, samples);
    build_ms.push_back(figures.build_ms);
    milestones.push_back(static_cast<double>(figures.milestones));
  }
  std::printf(
      "aloft-pathbench: %d worlds (seeds %llu..), %d pairs each, margin %.1f m; OMPL PRM "
      "roadmap grown %.2f s per world (median %.0f milestones), motion check '%s'%s, "
      "solve limit %.1f s\n",
      options.worlds, static_cast<unsigned long long>(options.first_seed), options.pairs,
      options.margin_m, options.construct_s, median(milestones), options.motion.c_str(),
      options.motion == "discrete" ? (" at " + std::to_string(options.resolution_m) + " m").c_str()
                                   : "",
      options.solve_limit_s);
  std::printf("aloft roadmap build: median %.2f ms per world (wall clock)\n", median(build_ms));
  print_table(
      samples, [](const Sample&) { return true; }, "All pairs");
  print_table(
      samples, [](const Sample& s) { return !s.straight; },
      "Pairs whose straight segment is blocked");
  return 0;
}

}  // namespace
}  // namespace aloft

int main(int argc, char** argv) {
  aloft::Options options;
  CLI::App app{"aloft's PathPlanner against OMPL's PRM on the same random worlds"};
  aloft::cli::add_version_flag(app, "aloft-pathbench");
  app.add_option("--worlds", options.worlds, "random worlds")->check(CLI::PositiveNumber);
  app.add_option("--pairs", options.pairs, "free query pairs per world")
      ->check(CLI::PositiveNumber);
  app.add_option("--first-seed", options.first_seed, "seed of the first world");
  app.add_option("--margin", options.margin_m, "safety margin, m")
      ->check(aloft::cli::finite_non_negative());
  app.add_option("--construct", options.construct_s, "PRM roadmap growth per world, s")
      ->check(aloft::cli::finite_positive());
  app.add_option("--solve-limit", options.solve_limit_s, "PRM time limit per query, s")
      ->check(aloft::cli::finite_positive());
  app.add_option("--motion", options.motion, "OMPL motion check: segment (FCL capsule) or discrete")
      ->check(CLI::IsMember({"segment", "discrete"}));
  app.add_option("--resolution", options.resolution_m, "discrete motion check step, m")
      ->check(aloft::cli::finite_positive());
  app.add_option("--repeats", options.repeats, "runs per timed aloft query")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  return aloft::run(options);
}
