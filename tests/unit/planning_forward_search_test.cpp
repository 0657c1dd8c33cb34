// Forward search on hand-built problems and beliefs whose best action is known: a detour round a
// danger, classifying a target in reach, finishing when nothing is left to gain; exact values and
// operation counts on tiny problems; the deadline checked inside the search; determinism.
#include "aloft/planning/forward_search.hpp"

#include "aloft/belief/agent_motion.hpp"
#include "aloft/belief/estimator.hpp"
#include "aloft/planning/point_selection.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft {
namespace {

// A mission, the search's view of it, and helpers to build problems and beliefs by hand.
struct World {
  explicit World(Mission m) : mission(std::move(m)) {
    no_fly = no_fly_polygons(mission);
    sight = SightBlockers(sight_blocking_polygons(mission));
    observation = std::make_unique<ObservationModel>(mission.sensor);
    for (const AgentSpec& agent : mission.agents) {
      motions.push_back(make_agent_motion(agent, mission, &no_fly));
    }
  }

  SearchModel model() const {
    SearchModel result;
    result.mission = &mission;
    result.sight_blockers = &sight;
    result.observation_model = observation.get();
    for (const AgentMotion& motion : motions) result.motions.push_back(&motion);
    return result;
  }

  Mission mission;
  std::vector<Polygon> no_fly;
  SightBlockers sight;
  std::unique_ptr<ObservationModel> observation;
  std::vector<AgentMotion> motions;
};

Mission empty_mission() {
  Mission mission;
  mission.name = "hand-built";
  return mission;
}

// A static agent (v_max = 0, σ_a = 0), so hand computations know where its particles are.
AgentSpec static_agent(const std::string& id, AgentKind kind, const Vec2& at) {
  AgentSpec agent;
  agent.id = id;
  agent.kind = kind;
  agent.max_speed_mps = 0.0;
  agent.accel_sigma = 0.0;
  agent.prior.mean = at;
  return agent;
}

// Free particles at the given positions, at rest, equally weighted.
ParticleSet free_particles(const std::vector<Vec2>& positions) {
  ParticleSet set;
  set.motion = MotionKind::free;
  set.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    set.x[i] = positions[i].x();
    set.y[i] = positions[i].y();
    set.vx[i] = set.vy[i] = 0.0;
  }
  set.set_uniform_weights();
  return set;
}

// Five particles in a plus shape of arm `spread_m` about `centre`.
ParticleSet cloud(const Vec2& centre, double spread_m) {
  return free_particles({centre, centre + Vec2(spread_m, 0), centre - Vec2(spread_m, 0),
                         centre + Vec2(0, spread_m), centre - Vec2(0, spread_m)});
}

// Nodes joined by straight-line paths along the given directed pairs.
Problem straight_problem(const std::vector<Vec2>& nodes,
                         const std::vector<std::pair<int, int>>& pairs) {
  Problem problem;
  problem.nodes = nodes;
  problem.edges_from.assign(nodes.size(), {});
  for (const auto& [from, to] : pairs) {
    ProblemEdge edge;
    edge.from = from;
    edge.to = to;
    edge.path.waypoints = {nodes[from], nodes[to]};
    edge.path.length_m = (nodes[to] - nodes[from]).norm();
    problem.edges_from[from].push_back(static_cast<int>(problem.edges.size()));
    problem.edges.push_back(edge);
  }
  return problem;
}

SearchRoot root_of(const Mission& mission, std::vector<ParticleSet> belief, double time_s = 0.0) {
  SearchRoot root;
  root.belief = std::move(belief);
  root.time_s = time_s;
  root.progress.classified.assign(mission.agents.size(), false);
  return root;
}

SearchOptions options_at(int depth, int n_obs) {
  SearchOptions options;
  options.depth = depth;
  options.n_obs = n_obs;
  options.deepening = Deepening::never;
  return options;
}

const RootActionValue* find_root(const SearchResult& result, ActionKind kind, int index = -1) {
  for (const RootActionValue& entry : result.root_values) {
    if (entry.action.kind != kind) continue;
    if (kind == ActionKind::fly && entry.action.edge != index) continue;
    if (kind == ActionKind::classify && entry.action.target != index) continue;
    return &entry;
  }
  return nullptr;
}

// A clock that advances one second every time it is read, so a deadline counts clock reads.
class CountingClock : public Clock {
 public:
  double now_s() const override { return static_cast<double>(reads_++); }
  long reads() const { return reads_; }

 private:
  mutable long reads_ = 0;
};

// The agent west of a danger that sits on the straight line to the only finish area; node 1 is a
// detour north of the danger's cost radius, node 2 inside the finish area.
struct DetourCase {
  DetourCase() : world(make_mission()) {}
  static Mission make_mission() {
    Mission mission = empty_mission();
    mission.finish_areas.push_back({Box{{170, 90}, {190, 110}}, 30.0});
    mission.agents.push_back(static_agent("d1", AgentKind::danger, {100, 100}));
    return mission;
  }
  World world;
  // Edges: 0 = 0→2 (straight through the danger), 1 = 0→1, 2 = 1→2, 3 = 1→0.
  Problem problem =
      straight_problem({{20, 100}, {100, 160}, {180, 100}}, {{0, 2}, {0, 1}, {1, 2}, {1, 0}});
  SearchRoot root = root_of(world.mission, {cloud({100, 100}, 3.0)});
};

TEST(PlanningForwardSearch, DetoursRoundADangerOnTheWayToTheOnlyFinishArea) {
  DetourCase c;
  Rng rng(1);
  const SearchResult result =
      forward_search(c.world.model(), c.problem, c.root, options_at(1, 8), Deadline::never(), rng);
  ASSERT_TRUE(result.has_action);
  EXPECT_EQ(result.action.kind, ActionKind::fly);
  EXPECT_EQ(result.action.edge, 1);
  // The straight flight pays ≈ 25 in danger cost (9 steps inside C_R at 5·(1 − d/40) each, summing
  // to 5·5), the detour ≈ 1.5 more time cost than it: the margin between them is far from a tie.
  const RootActionValue* straight = find_root(result, ActionKind::fly, 0);
  const RootActionValue* detour = find_root(result, ActionKind::fly, 1);
  ASSERT_NE(straight, nullptr);
  ASSERT_NE(detour, nullptr);
  EXPECT_GT(detour->value - straight->value, 15.0);
  EXPECT_EQ(result.figures.expected_value, detour->value);
}

TEST(PlanningForwardSearch, DepthTwoPrincipalVariationFliesTheDetourThenIntoTheArea) {
  DetourCase c;
  Rng rng(2);
  const SearchResult result =
      forward_search(c.world.model(), c.problem, c.root, options_at(2, 4), Deadline::never(), rng);
  ASSERT_EQ(result.sequence.size(), 2u);
  EXPECT_EQ(result.sequence[0].kind, ActionKind::fly);
  EXPECT_EQ(result.sequence[0].edge, 1);
  EXPECT_EQ(result.sequence[1].kind, ActionKind::fly);
  EXPECT_EQ(result.sequence[1].edge, 2);
  EXPECT_EQ(result.figures.depth_reached, 2);
}

// An observation target 5 m away and worth 50; the finish area is far.
struct ClassifyCase {
  ClassifyCase() : world(make_mission()) {}
  static Mission make_mission() {
    Mission mission = empty_mission();
    mission.finish_areas.push_back({Box{{170, 170}, {190, 190}}, 20.0});
    mission.agents.push_back(static_agent("t1", AgentKind::target, {55, 50}));
    return mission;
  }
  World world;
  Problem problem = straight_problem({{50, 50}, {150, 150}}, {{0, 1}, {1, 0}});
  SearchRoot root = root_of(world.mission, {cloud({55, 50}, 2.0)});

  // Σ_j w_j (1 − exp(−λ_d,j · 1 s)) for the root particles seen from node 0.
  double classification_probability() const {
    const AgentSpec& t = world.mission.agents[0];
    double p = 0.0;
    const ParticleSet& set = root.belief[0];
    for (std::size_t j = 0; j < set.size(); ++j) {
      const double d = (Vec2(set.x[j], set.y[j]) - problem.nodes[0]).norm();
      p += set.weight[j] *
           (1.0 - std::exp(-t.lambda_max_per_s * (1.0 - d / t.classification_radius_m)));
    }
    return p;
  }
  // F at node 0 after one second: the finish area's reward less the straight-line flight's cost.
  double finish_term_after(double t_s) const {
    const Vec2 p = problem.nodes[0];
    const double distance = (Vec2(170, 170) - p).norm();
    const Mission& m = world.mission;
    return std::max(-m.time_cost_per_s * (m.duration_s - t_s),
                    20.0 - m.time_cost_per_s * distance / m.vehicle.speed_mps);
  }
};

TEST(PlanningForwardSearch, ClassifiesATargetInReachWithItsExactExpectedReward) {
  ClassifyCase c;
  Rng rng(3);
  const SearchResult result =
      forward_search(c.world.model(), c.problem, c.root, options_at(1, 8), Deadline::never(), rng);
  ASSERT_TRUE(result.has_action);
  EXPECT_EQ(result.action.kind, ActionKind::classify);
  EXPECT_EQ(result.action.target, 0);
  // Static particles: every sequence gives R_cl · P − c_t · 1 s + F, whatever it observes.
  const double expected = 50.0 * c.classification_probability() - 0.2 + c.finish_term_after(1.0);
  // The same arithmetic in another order: equal up to a few ulps of values ≈ 50 (≪ 1e-9).
  EXPECT_NEAR(result.figures.expected_value, expected, 1e-9);
}

TEST(PlanningForwardSearch, HeuristicWeighsATargetsPointUtilityByItsUnclassifiedProbability) {
  ClassifyCase c;
  SearchModel model = c.world.model();
  // 10 while t1 counts as unclassified; the finish term must be off (F carries it).
  model.point_utility = [](std::span<const ParticleSet>, const MissionProgress& progress,
                           const Vec2&) {
    if (!progress.finished) return std::numeric_limits<double>::quiet_NaN();
    return progress.classified[0] ? 0.0 : 10.0;
  };
  Rng rng(4);
  const SearchResult result =
      forward_search(model, c.problem, c.root, options_at(1, 2), Deadline::never(), rng);
  const RootActionValue* classify = find_root(result, ActionKind::classify, 0);
  ASSERT_NE(classify, nullptr);
  const double p = c.classification_probability();
  const double one_try = 1.0 - std::exp(-0.5 * 1.0);  // κ = 1 − exp(−λ_max T_cl)
  EXPECT_NEAR(classify->value,
              50.0 * p - 0.2 + c.finish_term_after(1.0) + one_try * (1.0 - p) * 10.0, 1e-9);
  const RootActionValue* fly = find_root(result, ActionKind::fly, 0);
  ASSERT_NE(fly, nullptr);
  // The flight to node 1 (141 m) pays its time; there F is the area 28 m away, and B = κ · 1 · 10
  // (the stand-in ignores distance).
  const double flight_s = std::sqrt(2.0) * 100.0 / 8.0;
  const double finish_from_node_1 = 20.0 - 0.2 * std::sqrt(2.0) * 20.0 / 8.0;
  EXPECT_NEAR(fly->value, -0.2 * flight_s + finish_from_node_1 + one_try * 10.0, 1e-9);
  // Per sequence and leaf: one call for the dangers, one for the unclassified target.
  EXPECT_EQ(result.figures.utility_evaluations, 2u * (2u + 2u));
}

TEST(PlanningForwardSearch, OffersClassifyOnlyWhereTheBeliefSaysItCanProgress) {
  ClassifyCase c;
  Rng rng(15);
  // From node 1 (141 m away) no particle is within Cl_R = 50 m: no classify action there.
  Problem from_far = straight_problem({{150, 150}, {50, 50}}, {{0, 1}});
  SearchResult result =
      forward_search(c.world.model(), from_far, c.root, options_at(1, 2), Deadline::never(), rng);
  EXPECT_EQ(find_root(result, ActionKind::classify, 0), nullptr);
  ASSERT_EQ(result.root_values.size(), 1u);
  // Behind a wall: the target is 10 m away, but a building blocks every particle's sight.
  Mission walled = ClassifyCase::make_mission();
  walled.obstacles.push_back({Polygon({{52, 40}, {53, 40}, {53, 60}, {52, 60}}), true, true});
  World world(walled);
  result =
      forward_search(world.model(), c.problem, c.root, options_at(1, 2), Deadline::never(), rng);
  EXPECT_EQ(find_root(result, ActionKind::classify, 0), nullptr);
  // In the open, 5 m away, it is offered (ClassifiesATargetInReach... chooses it).
  result =
      forward_search(c.world.model(), c.problem, c.root, options_at(1, 2), Deadline::never(), rng);
  EXPECT_NE(find_root(result, ActionKind::classify, 0), nullptr);
}

TEST(PlanningForwardSearch, FinishesWhenInsideAFinishAreaWithNothingLeftToGain) {
  Mission mission = empty_mission();
  mission.finish_areas.push_back({Box{{170, 170}, {190, 190}}, 30.0});
  mission.finish_areas.push_back({Box{{10, 10}, {30, 30}}, 25.0});
  World world(mission);
  const Problem problem =
      straight_problem({{180, 180}, {100, 100}, {20, 20}}, {{0, 1}, {0, 2}, {1, 2}});
  Rng rng(5);
  const SearchResult result = forward_search(world.model(), problem, root_of(world.mission, {}),
                                             options_at(2, 3), Deadline::never(), rng);
  ASSERT_TRUE(result.has_action);
  EXPECT_EQ(result.action.kind, ActionKind::finish);
  ASSERT_EQ(result.sequence.size(), 1u);  // finish ends the episode
  EXPECT_EQ(result.figures.expected_value, 30.0);
}

TEST(PlanningForwardSearch, CountsMatchAHandCountOnATinyProblem) {
  // One 40 m edge at v = 8 m/s, τ_plan = 1 s: 5 steps a flight; classify: 1 step. N_obs = 2,
  // depth 1, one unclassified target: 2 utility calls per leaf (dangers, then the target).
  Mission mission = empty_mission();
  mission.agents.push_back(static_agent("t1", AgentKind::target, {60, 50}));
  World world(mission);
  SearchModel model = world.model();
  model.point_utility = [](std::span<const ParticleSet>, const MissionProgress&, const Vec2&) {
    return 0.0;
  };
  const Problem problem = straight_problem({{50, 50}, {90, 50}}, {{0, 1}});
  Rng rng(6);
  const SearchResult result =
      forward_search(model, problem, root_of(mission, {cloud({60, 50}, 1.0)}), options_at(1, 2),
                     Deadline::never(), rng);
  EXPECT_EQ(result.figures.simulation_steps, 2u * 5u + 2u * 1u);
  EXPECT_EQ(result.figures.utility_evaluations, 2u * 2u + 2u * 2u);
  // One agent, a cloud of 5 particles: each operation touches those 5.
  EXPECT_EQ(result.figures.simulation_particle_steps, 5u * result.figures.simulation_steps);
  EXPECT_EQ(result.figures.utility_particle_terms, 5u * result.figures.utility_evaluations);
  EXPECT_EQ(result.figures.nodes_expanded, 1u);
  EXPECT_EQ(result.figures.depth_reached, 1);
  EXPECT_EQ(result.root_values.size(), 2u);
}

// A 10 m hop east from (20, 100), then, for F, a straight 140 m to the finish area at x = 170;
// a static danger cloud either on that line (x = 100) or 70 m off it. The real point utility.
struct FinishLineCase {
  explicit FinishLineCase(const Vec2& danger) : world(make_mission(danger)) {
    root = root_of(world.mission, {cloud(danger, 3.0)});
  }
  static Mission make_mission(const Vec2& danger) {
    Mission mission = empty_mission();
    mission.finish_areas.push_back({Box{{170, 90}, {190, 110}}, 30.0});
    mission.agents.push_back(static_agent("d1", AgentKind::danger, danger));
    return mission;
  }
  double hop_value(Rng& rng) const {
    SearchModel model = world.model();
    model.point_utility = [this](std::span<const ParticleSet> particles,
                                 const MissionProgress& progress, const Vec2& p) {
      return expected_point_utility(world.mission, world.sight, particles, progress, p);
    };
    const SearchResult result =
        forward_search(model, problem, root, options_at(1, 1), Deadline::never(), rng);
    const RootActionValue* hop = find_root(result, ActionKind::fly, 0);
    return hop != nullptr ? hop->value : std::numeric_limits<double>::quiet_NaN();
  }
  World world;
  Problem problem = straight_problem({{20, 100}, {30, 100}}, {{0, 1}});
  SearchRoot root;
};

TEST(PlanningForwardSearch, FinishTermChargesTheDangersOnTheStraightWayToTheArea) {
  const FinishLineCase on_the_way({100, 100});
  const FinishLineCase aside({100, 170});
  Rng a(21), b(21);
  const double charged = on_the_way.hop_value(a) - aside.hop_value(b);
  // What the flight from (30, 100) to (170, 100) at 8 m/s costs in the cloud's C_max (1 − d / C_R),
  // integrated finely here (0.01 m); the search samples the middle of every 8 m (τ_plan · v).
  const AgentSpec& danger = on_the_way.world.mission.agents[0];
  const ParticleSet& cloud_set = on_the_way.root.belief[0];
  double integral = 0.0;
  for (double x = 30.005; x < 170.0; x += 0.01) {
    double rate = 0.0;
    for (std::size_t j = 0; j < cloud_set.size(); ++j) {
      const double d = (Vec2(cloud_set.x[j], cloud_set.y[j]) - Vec2(x, 100)).norm();
      rate += cloud_set.weight[j] * std::max(0.0, 1.0 - d / danger.cost_radius_m);
    }
    integral -= danger.c_max_per_s * rate * 0.01 / 8.0;
  }
  ASSERT_LT(integral, -20.0);  // about −25: a cost no tie-break hides
  // The midpoint rule's error on these tents: at most Δslope · h² / 8 per kink, Δslope ≤ 2 · 5 /
  // (40 · 8) per m at a peak and half that at an edge, h = 8 m: ≤ 0.25 + 2 · 0.125 = 0.5.
  EXPECT_NEAR(charged, integral, 0.5);
}

// A free danger 30 m north of the straight path, driving south at 5 m/s, with no noise (σ_a = 0):
// after 6 s it sits on the path.
struct MovingDangerCase {
  MovingDangerCase() : world(make_mission()) {}
  static Mission make_mission() {
    Mission mission = DetourCase::make_mission();
    mission.agents[0].max_speed_mps = 10.0;
    return mission;
  }
  static SearchRoot at(const Mission& mission, double time_s, double y) {
    ParticleSet set = cloud({100, y}, 3.0);
    for (std::size_t j = 0; j < set.size(); ++j) set.vy[j] = -5.0;
    return root_of(mission, {set}, time_s);
  }
  World world;
  Problem problem = DetourCase().problem;
};

TEST(PlanningForwardSearch, DeliberationDelayPlansFromTheWorldAsItWillBeWhenThePlanActs) {
  MovingDangerCase c;
  SearchOptions delayed = options_at(1, 4);
  delayed.deliberation_delay_s = 6.0;
  Rng a(22), b(22), now(22);
  const SearchResult ahead =
      forward_search(c.world.model(), c.problem, MovingDangerCase::at(c.world.mission, 0.0, 130.0),
                     delayed, Deadline::never(), a);
  // The same search from the belief moved on by hand: the danger 6 s · 5 m/s further south.
  const SearchResult by_hand =
      forward_search(c.world.model(), c.problem, MovingDangerCase::at(c.world.mission, 6.0, 100.0),
                     options_at(1, 4), Deadline::never(), b);
  ASSERT_EQ(ahead.root_values.size(), by_hand.root_values.size());
  for (std::size_t i = 0; i < ahead.root_values.size(); ++i) {
    // Positions 130 − 5 · 6 = 100 exactly; the rest is the same arithmetic on the same draws.
    EXPECT_NEAR(ahead.root_values[i].value, by_hand.root_values[i].value, 1e-9) << "action " << i;
  }
  EXPECT_EQ(ahead.figures.simulation_steps, by_hand.figures.simulation_steps + 1);
  // Without the delay the search has the agent leave 6 s sooner and meet the danger as it crosses
  // the path (20 m off it at x = 100, against 50 m when the plan really acts): far costlier.
  const SearchResult blind =
      forward_search(c.world.model(), c.problem, MovingDangerCase::at(c.world.mission, 0.0, 130.0),
                     options_at(1, 4), Deadline::never(), now);
  const RootActionValue* straight_blind = find_root(blind, ActionKind::fly, 0);
  const RootActionValue* straight_ahead = find_root(ahead, ActionKind::fly, 0);
  ASSERT_NE(straight_blind, nullptr);
  ASSERT_NE(straight_ahead, nullptr);
  EXPECT_GT(straight_ahead->value - straight_blind->value, 5.0);
}

TEST(PlanningForwardSearch, NoActionWhenTheDeliberationOutlastsTheMission) {
  DetourCase c;
  SearchOptions delayed = options_at(1, 2);
  delayed.deliberation_delay_s = 2.0;
  Rng rng(23);
  const SearchRoot late = root_of(c.world.mission, c.root.belief, c.world.mission.duration_s - 1.0);
  EXPECT_FALSE(
      forward_search(c.world.model(), c.problem, late, delayed, Deadline::never(), rng).has_action);
}

TEST(PlanningForwardSearch, TheMissionsEndCutsAFlightShortAndEndsTheBranch) {
  Mission mission = empty_mission();
  World world(mission);
  const Problem problem = straight_problem({{50, 50}, {90, 50}}, {{0, 1}});
  Rng rng(7);
  // 2.5 s left of a 5 s flight: steps of 1, 1 and 0.5 s, then the episode is over (no heuristic).
  const SearchResult result =
      forward_search(world.model(), problem, root_of(mission, {}, mission.duration_s - 2.5),
                     options_at(1, 2), Deadline::never(), rng);
  ASSERT_TRUE(result.has_action);
  EXPECT_EQ(result.figures.simulation_steps, 2u * 3u);
  // Three steps' time costs summed: rounding of three additions of values ≈ 0.2 (≪ 1e-12).
  EXPECT_NEAR(result.figures.expected_value, -0.2 * 2.5, 1e-12);
}

TEST(PlanningForwardSearch, NoActionWhenTheEpisodeIsAlreadyOver) {
  Mission mission = empty_mission();
  World world(mission);
  const Problem problem = straight_problem({{50, 50}, {90, 50}}, {{0, 1}});
  Rng rng(8);
  SearchRoot finished = root_of(mission, {});
  finished.progress.finished = true;
  EXPECT_FALSE(
      forward_search(world.model(), problem, finished, options_at(1, 2), Deadline::never(), rng)
          .has_action);
  EXPECT_FALSE(forward_search(world.model(), problem, root_of(mission, {}, mission.duration_s),
                              options_at(1, 2), Deadline::never(), rng)
                   .has_action);
}

TEST(PlanningForwardSearch, DeadlineIsCheckedInsideTheSearchAndTheDeepestFinishedIterationAnswers) {
  DetourCase c;
  SearchOptions options = options_at(3, 4);
  options.deepening = Deepening::always;
  // How many clock reads iteration 1 takes.
  CountingClock probe;
  SearchOptions first_only = options;
  first_only.depth = 1;
  Rng probe_rng(9);
  forward_search(c.world.model(), c.problem, c.root, first_only,
                 Deadline{&probe, std::numeric_limits<double>::infinity()}, probe_rng);
  const long first_iteration_reads = probe.reads();
  ASSERT_GT(first_iteration_reads, 50);  // one per expansion and per step: the check is inside

  // A deadline 50 reads into iteration 2 (which needs far more: N_obs = 4 to depth 2).
  CountingClock clock;
  Rng rng(9);
  const Deadline deadline{&clock, static_cast<double>(first_iteration_reads + 50)};
  const SearchResult result =
      forward_search(c.world.model(), c.problem, c.root, options, deadline, rng);
  EXPECT_TRUE(result.figures.deadline_hit);
  EXPECT_EQ(result.figures.depth_reached, 1);
  // Abandoned at once: the read that found it expired, then one for time_used_s.
  EXPECT_LE(clock.reads(), first_iteration_reads + 50 + 2);

  // The answer is depth 1's, the same as a search run to depth 1 alone from the same engine.
  Rng same(9);
  const SearchResult depth_one =
      forward_search(c.world.model(), c.problem, c.root, options_at(1, 4), Deadline::never(), same);
  ASSERT_TRUE(result.has_action);
  EXPECT_EQ(result.action.edge, depth_one.action.edge);
  EXPECT_EQ(result.figures.expected_value, depth_one.figures.expected_value);
  ASSERT_EQ(result.sequence.size(), 1u);
}

TEST(PlanningForwardSearch, DeadlineInsideTheFirstIterationGivesTheBestCompletedRootAction) {
  DetourCase c;
  SearchOptions options = options_at(1, 4);
  options.deepening = Deepening::always;
  CountingClock clock;
  Rng rng(10);
  // Edge 0 (straight: 4 sequences of 20 steps) completes within ~85 reads; edge 1 does not.
  const SearchResult result =
      forward_search(c.world.model(), c.problem, c.root, options, Deadline{&clock, 100.0}, rng);
  EXPECT_TRUE(result.figures.deadline_hit);
  EXPECT_EQ(result.figures.depth_reached, 0);
  ASSERT_TRUE(result.has_action);
  EXPECT_EQ(result.action.edge, 0);
  EXPECT_EQ(result.root_values.size(), 1u);
}

// A random world of the paper's family with a belief after a few seconds of ticks: free and road
// agents, obstacles, noisy observations.
struct RandomCase {
  explicit RandomCase(std::uint64_t seed)
      : scenario(make_random_world(seed)), world(scenario.mission) {
    Rng rng(seed);
    Estimator estimator(world.mission, rng);
    const Vec2 start = world.mission.vehicle.start;
    const std::vector<std::optional<Vec2>> none(world.mission.agents.size());
    for (int k = 0; k < 30; ++k)
      estimator.tick(0.1, Camera::omnidirectional(start, 60.0), none, rng);
    const auto snapshot = estimator.snapshot();
    std::vector<ParticleSet> belief;
    for (const AgentBelief& agent : snapshot->agents)
      belief.push_back(subsample(agent.particles, 5, rng));
    root = root_of(world.mission, belief, snapshot->time_s);
    std::vector<Vec2> nodes{start};
    for (const FinishArea& area : world.mission.finish_areas) nodes.push_back(area.area.center());
    nodes.push_back(world.mission.bounds.center());
    std::vector<std::pair<int, int>> pairs;
    for (int a = 0; a < static_cast<int>(nodes.size()); ++a)
      for (int b = 0; b < static_cast<int>(nodes.size()); ++b)
        if (a != b) pairs.push_back({a, b});
    problem = straight_problem(nodes, pairs);
  }
  Scenario scenario;
  World world;
  SearchRoot root;
  Problem problem;
};

TEST(PlanningForwardSearch, SameEngineSameResultBitForBit) {
  RandomCase c(11);
  Rng a(12), b(12), other(13);
  const SearchOptions options = options_at(2, 3);
  const SearchResult first =
      forward_search(c.world.model(), c.problem, c.root, options, Deadline::never(), a);
  const SearchResult second =
      forward_search(c.world.model(), c.problem, c.root, options, Deadline::never(), b);
  const SearchResult third =
      forward_search(c.world.model(), c.problem, c.root, options, Deadline::never(), other);
  ASSERT_EQ(first.root_values.size(), second.root_values.size());
  bool any_differs_with_other_seed = false;
  for (std::size_t i = 0; i < first.root_values.size(); ++i) {
    EXPECT_EQ(first.root_values[i].value, second.root_values[i].value);
    if (first.root_values[i].value != third.root_values[i].value)
      any_differs_with_other_seed = true;
  }
  EXPECT_TRUE(any_differs_with_other_seed);  // the values do depend on the sampled observations
  EXPECT_EQ(first.figures.simulation_steps, second.figures.simulation_steps);
  ASSERT_EQ(first.sequence.size(), second.sequence.size());
  for (std::size_t i = 0; i < first.sequence.size(); ++i) {
    EXPECT_EQ(first.sequence[i].kind, second.sequence[i].kind);
    EXPECT_EQ(first.sequence[i].edge, second.sequence[i].edge);
    EXPECT_EQ(first.sequence[i].target, second.sequence[i].target);
  }
}

TEST(PlanningForwardSearch, RejectsBadInputNamingWhat) {
  DetourCase c;
  Rng rng(14);
  const auto expect_error = [&](const SearchModel& model, const Problem& problem,
                                const SearchRoot& root, const SearchOptions& options,
                                const std::string& words) {
    try {
      forward_search(model, problem, root, options, Deadline::never(), rng);
      ADD_FAILURE() << "no error for " << words;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  };
  const SearchModel model = c.world.model();
  expect_error(model, c.problem, root_of(c.world.mission, {}), options_at(1, 1), "particle sets");
  expect_error(model, c.problem, c.root, options_at(0, 1), "depth");
  expect_error(model, c.problem, c.root, options_at(1, 0), "n_obs");
  SearchOptions bad_tau = options_at(1, 1);
  bad_tau.tau_plan_s = std::numeric_limits<double>::quiet_NaN();
  expect_error(model, c.problem, c.root, bad_tau, "tau_plan_s");
  for (const double delay : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    SearchOptions bad_delay = options_at(1, 1);
    bad_delay.deliberation_delay_s = delay;
    expect_error(model, c.problem, c.root, bad_delay, "deliberation_delay_s");
  }
  Problem bad_edge = c.problem;
  bad_edge.edges_from[0].push_back(99);
  expect_error(model, bad_edge, c.root, options_at(1, 1), "edge 99");
  SearchRoot empty_set = c.root;
  empty_set.belief[0] = ParticleSet{};
  expect_error(model, c.problem, empty_set, options_at(1, 1), "no particles");
  SearchModel no_mission = model;
  no_mission.mission = nullptr;
  expect_error(no_mission, c.problem, c.root, options_at(1, 1), "mission");
}

}  // namespace
}  // namespace aloft
