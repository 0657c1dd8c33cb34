#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/planning/problem.hpp"
#include "aloft/world/scenario_loader.hpp"

namespace aloft {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();
using Lengths = std::vector<std::vector<double>>;
using Removed = std::vector<std::vector<bool>>;

Lengths euclidean(const std::vector<Vec2>& nodes) {
  Lengths lengths(nodes.size(), std::vector<double>(nodes.size(), 0.0));
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (std::size_t b = 0; b < nodes.size(); ++b) lengths[a][b] = (nodes[a] - nodes[b]).norm();
  }
  return lengths;
}

// Which nodes each node reaches over the edges not removed (the diagonal counts as reached).
std::vector<std::vector<bool>> closure(const Lengths& lengths, const Removed& removed) {
  const std::size_t n = lengths.size();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (std::size_t a = 0; a < n; ++a) {
    reach[a][a] = true;
    for (std::size_t b = 0; b < n; ++b) {
      if (a != b && lengths[a][b] != kNone && !removed[a][b]) reach[a][b] = true;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) reach[a][b] = reach[a][b] || (reach[a][k] && reach[k][b]);
    }
  }
  return reach;
}

int count(const Removed& removed) {
  int total = 0;
  for (const auto& row : removed) {
    for (bool r : row) total += r ? 1 : 0;
  }
  return total;
}

// ---- prune_paths -------------------------------------------------------------------------

TEST(PlanningPrunePaths, CollinearTripleLosesItsLongPath) {
  // a-b-c on a line, 10 m apart: 10 + 10 < 1.1 · 20, so a→c and c→a go, nothing else does.
  const Lengths lengths = euclidean({{0.0, 0.0}, {10.0, 0.0}, {20.0, 0.0}});
  for (PruneRule rule : {PruneRule::shorter_detours, PruneRule::literal}) {
    const Removed removed = prune_paths(lengths, 1.1, rule);
    EXPECT_TRUE(removed[0][2]);
    EXPECT_TRUE(removed[2][0]);
    EXPECT_EQ(count(removed), 2);
  }
}

TEST(PlanningPrunePaths, RightTriangleKeepsAll) {
  // 30-40-50: the longest detour ratio is 70 / 50 = 1.4 > 1.1.
  const Lengths lengths = euclidean({{0.0, 0.0}, {30.0, 0.0}, {30.0, 40.0}});
  for (PruneRule rule : {PruneRule::shorter_detours, PruneRule::literal}) {
    EXPECT_EQ(count(prune_paths(lengths, 1.1, rule)), 0);
  }
}

TEST(PlanningPrunePaths, ThresholdIsStrict) {
  // Hand-built lengths (α = 1.5 and the sums are exact in binary): l_ac = 100, l_ab = 50.
  auto lengths_with = [](double bc) {
    return Lengths{{0.0, 50.0, 100.0}, {50.0, 0.0, bc}, {100.0, bc, 0.0}};
  };
  EXPECT_TRUE(prune_paths(lengths_with(99.0), 1.5)[0][2]);    // 149 < 150
  EXPECT_FALSE(prune_paths(lengths_with(100.0), 1.5)[0][2]);  // 150 is not < 150
  // α = 1.1 with a detour 9 % longer removes, 11 % longer keeps.
  auto ratio = [](double bc) {
    return Lengths{{0.0, 50.0, 100.0}, {50.0, 0.0, bc}, {100.0, bc, 0.0}};
  };
  EXPECT_TRUE(prune_paths(ratio(59.0), 1.1)[0][2]);
  EXPECT_FALSE(prune_paths(ratio(61.0), 1.1)[0][2]);
}

TEST(PlanningPrunePaths, MissingPathsAreNoDetour) {
  // Collinear again, but b and c have no path between them: neither a→c nor c→a has a detour.
  Lengths lengths = euclidean({{0.0, 0.0}, {10.0, 0.0}, {20.0, 0.0}});
  lengths[1][2] = kNone;
  lengths[2][1] = kNone;
  EXPECT_EQ(count(prune_paths(lengths, 1.1)), 0);
  // A missing path is never itself removed (lengths are per direction: here only a→c is missing,
  // and c→a still goes, through b).
  lengths = euclidean({{0.0, 0.0}, {10.0, 0.0}, {20.0, 0.0}});
  lengths[0][2] = kNone;
  const Removed removed = prune_paths(lengths, 1.1);
  EXPECT_FALSE(removed[0][2]);
  EXPECT_TRUE(removed[2][0]);
}

TEST(PlanningPrunePaths, CloseNodesKeepTheirPathsUnderTheDefaultRule) {
  // a and b 10 m apart, c 150 m from both. The literal rule removes a→c (via b: 10 + 150 < 165)
  // and b→c (via a) and both reverses, so c is cut off; the default keeps all four, since each
  // detour has a leg as long as the direct path.
  const std::vector<Vec2> nodes{{0.0, 0.0}, {10.0, 0.0}, {5.0, std::sqrt(150.0 * 150.0 - 25.0)}};
  const Lengths lengths = euclidean(nodes);
  const Removed literal = prune_paths(lengths, 1.1, PruneRule::literal);
  EXPECT_TRUE(literal[0][2] && literal[1][2] && literal[2][0] && literal[2][1]);
  EXPECT_FALSE(closure(lengths, literal)[0][2]);
  EXPECT_EQ(count(prune_paths(lengths, 1.1)), 0);
}

TEST(PlanningPrunePaths, DefaultRuleNeverChangesWhatIsReachable) {
  // A theorem (problem.hpp): each removed path has two strictly shorter legs, so by induction on
  // length each removal keeps a detour. Checked on random clustered node sets.
  Rng rng(17);
  int removed_total = 0, literal_cuts = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec2> nodes;
    const int n = 2 + static_cast<int>(rng.below(8));
    for (int i = 0; i < n; ++i) {
      // Half the nodes near an earlier one, as point selection's clusters are.
      if (i > 0 && rng.bernoulli(0.5)) {
        const Vec2& near = nodes[rng.below(nodes.size())];
        nodes.push_back(near + Vec2(rng.normal(0.0, 8.0), rng.normal(0.0, 8.0)));
      } else {
        nodes.emplace_back(rng.uniform(0.0, 200.0), rng.uniform(0.0, 200.0));
      }
    }
    Lengths lengths = euclidean(nodes);
    // Some pairs without a path, and some paths longer than the straight line.
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        if (rng.bernoulli(0.1))
          lengths[a][b] = lengths[b][a] = kNone;
        else if (rng.bernoulli(0.3))
          lengths[a][b] = lengths[b][a] = lengths[a][b] * 1.3;
      }
    }
    const Removed none(n, std::vector<bool>(n, false));
    const Removed removed = prune_paths(lengths, 1.1);
    removed_total += count(removed);
    ASSERT_EQ(closure(lengths, removed), closure(lengths, none)) << "trial " << trial;
    const Removed literal = prune_paths(lengths, 1.1, PruneRule::literal);
    if (closure(lengths, literal) != closure(lengths, none)) ++literal_cuts;
  }
  EXPECT_GT(removed_total, 100);  // the property was exercised
  // ... and the literal rule does cut nodes off in such sets (the reason for the default).
  EXPECT_GT(literal_cuts, 0);
  RecordProperty("literal_rule_disconnected_sets_of_200", literal_cuts);
  std::printf("literal rule changed reachability in %d of 200 sets\n", literal_cuts);
}

TEST(PlanningPrunePaths, RefusesBadInput) {
  EXPECT_THROW(prune_paths({{0.0, 1.0}}, 1.1), std::invalid_argument);
  EXPECT_THROW(prune_paths({{0.0, -1.0}, {1.0, 0.0}}, 1.1), std::invalid_argument);
  EXPECT_THROW(prune_paths({{0.0, std::nan("")}, {1.0, 0.0}}, 1.1), std::invalid_argument);
  EXPECT_THROW(prune_paths({{0.0, 1.0}, {1.0, 0.0}}, -1.0), std::invalid_argument);
  EXPECT_THROW(prune_paths({{0.0, 1.0}, {1.0, 0.0}}, kNone), std::invalid_argument);
  EXPECT_TRUE(prune_paths({}, 1.1).empty());
}

// ---- generate_problem with a stand-in path function ----------------------------------------

// Straight lines, except between the nodes a test marks as disconnected; counts the calls.
struct StraightLines {
  std::vector<std::pair<Vec2, Vec2>> blocked;
  mutable int calls = 0;
  PathFunction function() const {
    return [this](const Vec2& a, const Vec2& b) -> std::optional<Path> {
      ++calls;
      for (const auto& [u, v] : blocked) {
        if ((a == u && b == v) || (a == v && b == u)) return std::nullopt;
      }
      // A dog-leg through a midpoint, so reversal is visible in the waypoints.
      const Vec2 middle = 0.5 * (a + b) + Vec2(0.0, 1.0);
      return Path{{a, middle, b}, (middle - a).norm() + (b - middle).norm()};
    };
  }
};

TEST(PlanningGenerateProblem, PlansEachPairOnceAndReversesIt) {
  const std::vector<Vec2> nodes{{0.0, 0.0}, {0.0, 60.0}, {80.0, 0.0}};
  const StraightLines lines;
  const Problem problem = generate_problem(nodes, lines.function(), 1.1);
  EXPECT_EQ(lines.calls, 3);
  EXPECT_EQ(problem.nodes, nodes);
  EXPECT_EQ(problem.planned_paths, 6);
  EXPECT_EQ(problem.pruned_paths, 0);
  ASSERT_EQ(problem.edges.size(), 6u);
  ASSERT_EQ(problem.edges_from.size(), 3u);
  for (std::size_t node = 0; node < 3; ++node) {
    ASSERT_EQ(problem.edges_from[node].size(), 2u);
    for (int index : problem.edges_from[node]) {
      const ProblemEdge& edge = problem.edges[index];
      EXPECT_EQ(edge.from, static_cast<int>(node));
      EXPECT_EQ(edge.path.waypoints.front(), nodes[edge.from]);
      EXPECT_EQ(edge.path.waypoints.back(), nodes[edge.to]);
    }
  }
  // 1→0 is 0→1 reversed: same length, same middle waypoint.
  const ProblemEdge& forward = problem.edges[problem.edges_from[0][0]];
  const ProblemEdge& back = problem.edges[problem.edges_from[1][0]];
  ASSERT_EQ(forward.to, 1);
  ASSERT_EQ(back.to, 0);
  EXPECT_EQ(back.path.length_m, forward.path.length_m);
  EXPECT_EQ(back.path.waypoints[1], forward.path.waypoints[1]);
}

TEST(PlanningGenerateProblem, PrunesWhatTheRuleNamesAndSkipsMissingPaths) {
  // 0-1-2 nearly collinear (dog-legs add 1 m of height, far below 10 %): 0→2 and 2→0 pruned.
  // Node 3 has no path to node 0.
  const std::vector<Vec2> nodes{{0.0, 0.0}, {50.0, 0.0}, {100.0, 0.0}, {50.0, 150.0}};
  StraightLines lines;
  lines.blocked.push_back({nodes[0], nodes[3]});
  const Problem problem = generate_problem(nodes, lines.function(), 1.1);
  EXPECT_EQ(problem.planned_paths, 10);  // 5 pairs with a path, both directions
  std::vector<std::vector<double>> lengths(4, std::vector<double>(4, kNone));
  for (const ProblemEdge& edge : problem.edges) {
    lengths[edge.from][edge.to] = edge.path.length_m;
    EXPECT_NE(edge.from, edge.to);
    EXPECT_FALSE((edge.from == 0 && edge.to == 3) || (edge.from == 3 && edge.to == 0));
  }
  EXPECT_EQ(lengths[0][2], kNone);
  EXPECT_EQ(lengths[2][0], kNone);
  EXPECT_EQ(problem.pruned_paths, problem.planned_paths - static_cast<int>(problem.edges.size()));
  // Hand check of the rest: 1→3 (150.0 m) via 2: 50 + 158 > 165; 2→3 (158.1) via 1: 50 + 150 >
  // 173.9; so only the 0-2 pair goes.
  EXPECT_EQ(problem.pruned_paths, 2);
}

TEST(PlanningGenerateProblem, SingleNodeHasNoEdgesAndBadNodesAreRefused) {
  const StraightLines lines;
  const Problem alone = generate_problem({{10.0, 10.0}}, lines.function(), 1.1);
  EXPECT_TRUE(alone.edges.empty());
  ASSERT_EQ(alone.edges_from.size(), 1u);
  EXPECT_EQ(lines.calls, 0);
  EXPECT_THROW(generate_problem({}, lines.function(), 1.1), std::invalid_argument);
  EXPECT_THROW(generate_problem({{0.0, 0.0}, {std::nan(""), 1.0}}, lines.function(), 1.1),
               std::invalid_argument);
  const PathFunction negative = [](const Vec2& a, const Vec2& b) -> std::optional<Path> {
    return Path{{a, b}, -1.0};
  };
  EXPECT_THROW(generate_problem({{0.0, 0.0}, {1.0, 1.0}}, negative, 1.1), std::invalid_argument);
}

// ---- generate_problem with the mission's PathPlanner --------------------------------------

TEST(PlanningGenerateProblemWithPlanner, PathsAroundABuildingPrunedByTheirLengths) {
  Mission mission;
  mission.bounds = Box{{0.0, 0.0}, {200.0, 200.0}};
  mission.obstacles.push_back(
      {Polygon({{80.0, 60.0}, {120.0, 60.0}, {120.0, 140.0}, {80.0, 140.0}}), true, true});
  const PathPlanner planner(mission, 2.0);
  // The agent west of the building, points east of it, north of it and beside the agent.
  const std::vector<Vec2> nodes{
      {40.0, 100.0}, {160.0, 100.0}, {100.0, 170.0}, {40.0, 120.0}, {160.0, 30.0}};
  const Problem problem = generate_problem(nodes, planner, 1.1);
  EXPECT_EQ(problem.planned_paths, 20);  // every pair has a path in this open world
  Lengths lengths(nodes.size(), std::vector<double>(nodes.size(), kNone));
  std::vector<std::vector<const Path*>> paths(nodes.size(),
                                              std::vector<const Path*>(nodes.size(), nullptr));
  for (std::size_t node = 0; node < nodes.size(); ++node) {
    for (int index : problem.edges_from[node]) {
      EXPECT_EQ(problem.edges[index].from, static_cast<int>(node));
    }
  }
  for (const ProblemEdge& edge : problem.edges) {
    const Path& path = edge.path;
    ASSERT_GE(path.waypoints.size(), 2u);
    EXPECT_EQ(path.waypoints.front(), nodes[edge.from]);
    EXPECT_EQ(path.waypoints.back(), nodes[edge.to]);
    EXPECT_GE(path.length_m, (nodes[edge.from] - nodes[edge.to]).norm() - 1e-9);
    lengths[edge.from][edge.to] = path.length_m;
    paths[edge.from][edge.to] = &path;
  }
  // Where both directions survive, one is the other reversed.
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      if (!paths[a][b] || !paths[b][a]) continue;
      EXPECT_EQ(paths[a][b]->length_m, paths[b][a]->length_m);
      EXPECT_TRUE(std::equal(paths[a][b]->waypoints.begin(), paths[a][b]->waypoints.end(),
                             paths[b][a]->waypoints.rbegin()));
    }
  }
  // The surviving edges are exactly those prune_paths keeps on the planner's own lengths: rebuild
  // every length (a pruned path's length is its pair's plan) and compare.
  Lengths planned(nodes.size(), std::vector<double>(nodes.size(), kNone));
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      const std::optional<Path> path = planner.plan(nodes[a], nodes[b]);
      ASSERT_TRUE(path.has_value());
      planned[a][b] = planned[b][a] = path->length_m;
    }
  }
  const Removed removed = prune_paths(planned, 1.1);
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (std::size_t c = 0; c < nodes.size(); ++c) {
      if (a == c) continue;
      EXPECT_EQ(lengths[a][c] == kNone, static_cast<bool>(removed[a][c])) << a << "→" << c;
    }
  }
  // By hand, with shortest paths round the building's corners (2 m out): 0→1 ≈ 156.4 m over the
  // north side, 0→3 = 20 m, 3→1 ≈ 143.9 m; 20 + 143.9 < 1.1 · 156.4, so 0→1 and 1→0 go, while
  // 0→3, with no detour at all shorter than 20 m, stays.
  EXPECT_EQ(lengths[0][1], kNone);
  EXPECT_EQ(lengths[1][0], kNone);
  EXPECT_EQ(lengths[0][3], 20.0);
  EXPECT_LT(problem.pruned_paths, problem.planned_paths);
}

// A vehicle that strayed inside the margin (seen in flight: 1.72 m below default.yaml's L-shaped
// building, whose bottom wall is y = 30) gets edges from node 0 again, each leaving the margin
// first; before, every path from it was refused and every replan could only hover.
TEST(PlanningGenerateProblemWithPlanner, AnAgentInsideTheMarginHasFlyEdgesFromItsNode) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const Mission& mission = loaded.scenario->mission;
  const PlannerParameters parameters;
  const PlanningContext context(mission, parameters);
  const PathPlanner& planner = context.path_planner();
  const Vec2 agent{121.71, 28.28};
  ASSERT_FALSE(planner.is_free(agent));
  ASSERT_NEAR(mission.obstacles[1].polygon.distance(agent), 1.72, 1e-9);  // the L building

  // The problem over the agent and the two finish areas' middles.
  const std::vector<Vec2> nodes{agent, {180.0, 180.0}, {185.0, 15.0}};
  const Problem problem = generate_problem(nodes, planner, parameters.prune_alpha);
  ASSERT_FALSE(problem.edges_from[0].empty());
  for (const int e : problem.edges_from[0]) {
    const Path& path = problem.edges[e].path;
    ASSERT_GE(path.waypoints.size(), 3u);
    EXPECT_EQ(path.waypoints.front(), agent);
    for (std::size_t i = 1; i < path.waypoints.size(); ++i)
      EXPECT_TRUE(planner.is_free(path.waypoints[i])) << path.waypoints[i].transpose();
    // Straight down, away from the wall, to the nodes' distance beyond the margin.
    EXPECT_NEAR(path.waypoints[1].x(), agent.x(), 1e-9);
    EXPECT_NEAR(path.waypoints[1].y(), 30.0 - 2.0021, 1e-9);
  }

  // The whole replan: points are selected (reachable from the agent) and the action leaves it.
  Rng belief_rng(1);
  Estimator estimator(mission, belief_rng);
  const std::vector<std::optional<Vec2>> none(mission.agents.size());
  for (int k = 0; k < 10; ++k)
    estimator.tick(0.1, Camera::omnidirectional(agent, 60.0), none, belief_rng);
  const auto belief = estimator.snapshot();
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  Rng rng(5);
  const Plan plan =
      replan(context, parameters, *belief, agent, belief->time_s, progress, Deadline::never(), rng);
  ASSERT_GT(plan.problem.nodes.size(), 1u);
  EXPECT_EQ(plan.problem.nodes[0], agent);
  EXPECT_FALSE(plan.problem.edges_from[0].empty());
  ASSERT_TRUE(plan.has_action);
  ASSERT_EQ(plan.action.kind, ActionKind::fly);
  EXPECT_EQ(plan.problem.edges[plan.action.edge].from, 0);
}

}  // namespace
}  // namespace aloft
