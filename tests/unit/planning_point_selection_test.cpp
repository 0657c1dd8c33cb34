#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "aloft/planning/point_selection.hpp"

namespace aloft {
namespace {

Polygon square(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

AgentSpec danger(double c_max = 5.0, double cost_radius_m = 40.0) {
  return {.id = "d",
          .kind = AgentKind::danger,
          .c_max_per_s = c_max,
          .cost_radius_m = cost_radius_m,
          .prior = {}};
}

AgentSpec target(double reward = 50.0, double radius_m = 50.0) {
  return {.id = "t",
          .kind = AgentKind::target,
          .reward = reward,
          .classification_radius_m = radius_m,
          .prior = {}};
}

Mission mission_of(std::vector<AgentSpec> agents, double size_m = 200.0) {
  Mission mission;
  mission.bounds = Box{{0.0, 0.0}, {size_m, size_m}};
  mission.agents = std::move(agents);
  return mission;
}

// Free particles at `points` with the given (not necessarily normalised) weights.
ParticleSet particles_at(const std::vector<Vec2>& points, std::vector<double> weights = {}) {
  ParticleSet set;
  set.motion = MotionKind::free;
  set.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    set.x[i] = points[i].x();
    set.y[i] = points[i].y();
    set.vx[i] = set.vy[i] = 0.0;
  }
  if (weights.empty()) weights.assign(points.size(), 1.0 / static_cast<double>(points.size()));
  set.weight = std::move(weights);
  return set;
}

MissionProgress nothing_done(const Mission& mission) {
  return {std::vector<bool>(mission.agents.size(), false), false};
}

double utility(const Mission& mission, const std::vector<ParticleSet>& particles,
               const MissionProgress& progress, const Vec2& p) {
  const SightBlockers sight(std::vector<Polygon>{});
  return expected_point_utility(mission, sight, particles, progress, p);
}

double utility_with_sight(const Mission& mission, const std::vector<ParticleSet>& particles,
                          const Vec2& p) {
  std::vector<Polygon> blockers;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (obstacle.blocks_sight) blockers.push_back(obstacle.polygon);
  }
  return expected_point_utility(mission, SightBlockers(blockers), particles, nothing_done(mission),
                                p);
}

const Vec2 kP{50.0, 50.0};
const Vec2 k20m{12.0, 16.0};  // a 3-4-5 offset: exactly 20 m
const Vec2 k30m{18.0, 24.0};  // exactly 30 m

// ---- expected_point_utility ----------------------------------------------------------------

TEST(PlanningPointUtility, DangerAtKnownDistance) {
  const Mission mission = mission_of({danger(5.0, 40.0)});
  // −C_max · (1 − d / C_R) = −5 · (1 − 20 / 40).
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP + k20m})}, nothing_done(mission), kP), -2.5);
  // At and beyond C_R nothing; at d = 0 the whole −C_max.
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP + 2.0 * k20m})}, nothing_done(mission), kP),
                   0.0);
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP})}, nothing_done(mission), kP), -5.0);
}

TEST(PlanningPointUtility, FollowedTargetAttracts) {
  // C_max < 0: docs/model.md's form (§5.1) gives +|C_max| · (1 − d / C_R), the paper's (1) 0.
  const Mission mission = mission_of({danger(-5.0, 40.0)});
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP + k20m})}, nothing_done(mission), kP), 2.5);
}

TEST(PlanningPointUtility, DangerBehindABuildingCostsNothing) {
  Mission mission = mission_of({danger(5.0, 40.0)});
  // A wall between p = (50, 50) and a particle 20 m to the east.
  mission.obstacles.push_back({square(58.0, 40.0, 62.0, 60.0), true, true});
  const Vec2 east = kP + Vec2(20.0, 0.0);
  EXPECT_DOUBLE_EQ(utility_with_sight(mission, {particles_at({east})}, kP), 0.0);
  // A restricted zone (no_fly only) does not block sight: −5 · (1 − 20 / 40).
  mission.obstacles.back().blocks_sight = false;
  EXPECT_DOUBLE_EQ(utility_with_sight(mission, {particles_at({east})}, kP), -2.5);
}

TEST(PlanningPointUtility, UnclassifiedTargetAtKnownDistance) {
  const Mission mission = mission_of({target(50.0, 50.0)});
  // R_cl − (R_cl / Cl_R) · d = 50 − 30.
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP + k30m})}, nothing_done(mission), kP), 20.0);
  // d = Cl_R exactly is outside (d < Cl_R in (2)).
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP + 2.5 * k20m})}, nothing_done(mission), kP),
                   0.0);
}

TEST(PlanningPointUtility, ClassifiedTargetIsWorthNothing) {
  const Mission mission = mission_of({target(50.0, 50.0)});
  const MissionProgress progress{{true}, false};
  EXPECT_DOUBLE_EQ(utility(mission, {particles_at({kP + k30m})}, progress, kP), 0.0);
}

TEST(PlanningPointUtility, TargetNeedsLineOfSight) {
  Mission mission = mission_of({target(50.0, 50.0)});
  mission.obstacles.push_back({square(58.0, 40.0, 62.0, 60.0), true, true});
  EXPECT_DOUBLE_EQ(utility_with_sight(mission, {particles_at({kP + Vec2(20.0, 0.0)})}, kP), 0.0);
  // Unblocked, to the west: 50 · (1 − 20 / 50).
  EXPECT_DOUBLE_EQ(utility_with_sight(mission, {particles_at({kP - Vec2(20.0, 0.0)})}, kP), 30.0);
}

TEST(PlanningPointUtility, FinishAreaRewardUntilFinished) {
  Mission mission = mission_of({});
  mission.finish_areas.push_back({Box{{40.0, 40.0}, {60.0, 60.0}}, 30.0});
  mission.finish_areas.push_back({Box{{50.0, 50.0}, {70.0, 70.0}}, 12.0});
  const std::vector<ParticleSet> none;
  const MissionProgress progress{{}, false};
  EXPECT_DOUBLE_EQ(utility(mission, none, progress, {45.0, 45.0}), 30.0);
  EXPECT_DOUBLE_EQ(utility(mission, none, progress, {55.0, 55.0}), 42.0);  // in both
  EXPECT_DOUBLE_EQ(utility(mission, none, progress, {40.0, 50.0}), 30.0);  // boundary is inside
  EXPECT_DOUBLE_EQ(utility(mission, none, progress, {30.0, 30.0}), 0.0);
  EXPECT_DOUBLE_EQ(utility(mission, none, MissionProgress{{}, true}, {45.0, 45.0}), 0.0);
}

TEST(PlanningPointUtility, WeightedMeanOverParticlesSummedOverAgents) {
  const Mission mission = mission_of({danger(5.0, 40.0), target(50.0, 50.0)});
  // Danger: weights 1 and 3 (unnormalised) at d = 20 (−2.5) and d = 0 (−5): (−2.5 − 15) / 4.
  // Target: one particle at d = 30 (20) and one out of range (0), equal weights: 10.
  const std::vector<ParticleSet> particles{particles_at({kP + k20m, kP}, {1.0, 3.0}),
                                           particles_at({kP + k30m, kP + Vec2(100.0, 0.0)})};
  EXPECT_DOUBLE_EQ(utility(mission, particles, nothing_done(mission), kP), -4.375 + 10.0);
}

TEST(PlanningPointUtility, RefusesBeliefsItCannotAverage) {
  const Mission mission = mission_of({danger()});
  const MissionProgress progress = nothing_done(mission);
  EXPECT_THROW(utility(mission, {}, progress, kP), std::invalid_argument);
  EXPECT_THROW(utility(mission, {ParticleSet{}}, progress, kP), std::invalid_argument);
  EXPECT_THROW(utility(mission, {particles_at({kP}, {0.0})}, progress, kP), std::invalid_argument);
  EXPECT_THROW(utility(mission, {particles_at({kP})}, MissionProgress{}, kP),
               std::invalid_argument);
  EXPECT_THROW(utility(mission, {particles_at({kP})}, progress, {std::nan(""), 0.0}),
               std::invalid_argument);
  try {
    utility(mission, {particles_at({kP}, {0.0})}, progress, kP);
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'d'"), std::string::npos) << error.what();
  }
}

// ---- diversity_penalty -------------------------------------------------------------------

TEST(PlanningDiversityPenalty, LinearInDistanceWithinTheRadius) {
  const PlannerParameters parameters;  // P_div = 20, r_div = 30
  const std::vector<FinishArea> no_areas;
  const std::vector<Vec2> one{kP + Vec2(15.0, 0.0)};
  EXPECT_DOUBLE_EQ(diversity_penalty(no_areas, parameters, one, kP), -10.0);  // −20 · (1 − ½)
  const std::vector<Vec2> two{kP + Vec2(15.0, 0.0), kP + k20m, kP + Vec2(0.0, 31.0)};
  // −20 · ((1 − 15/30) + (1 − 20/30) + 0).
  EXPECT_NEAR(diversity_penalty(no_areas, parameters, two, kP), -20.0 * (0.5 + 1.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(diversity_penalty(no_areas, parameters, {}, kP), 0.0);
}

TEST(PlanningDiversityPenalty, FirstPointInAFinishAreaIsNotPenalised) {
  const PlannerParameters parameters;
  const std::vector<FinishArea> areas{{Box{{40.0, 40.0}, {60.0, 60.0}}, 20.0},
                                      {Box{{140.0, 140.0}, {160.0, 160.0}}, 20.0}};
  const std::vector<Vec2> outside{kP + Vec2(15.0, 0.0)};
  EXPECT_DOUBLE_EQ(diversity_penalty(areas, parameters, outside, kP), 0.0);
  // Once a selected point is in any finish area, the penalty applies inside areas too.
  const std::vector<Vec2> with_one_inside{kP + Vec2(15.0, 0.0), {150.0, 150.0}};
  EXPECT_DOUBLE_EQ(diversity_penalty(areas, parameters, with_one_inside, kP), -10.0);
  // And a point outside every area is penalised whatever the others are.
  EXPECT_DOUBLE_EQ(diversity_penalty(areas, parameters, {{Vec2(90.0, 50.0)}}, {75.0, 50.0}), -10.0);
}

// ---- finish_area_neighbour ---------------------------------------------------------------

TEST(PlanningFinishNeighbour, NearestAreaClampedStrictlyInside) {
  const std::vector<FinishArea> areas{{Box{{40.0, 40.0}, {60.0, 60.0}}, 20.0},
                                      {Box{{140.0, 140.0}, {141.5, 160.0}}, 20.0}};
  // Left of the first area: onto its left side, then kFinishInset_m in.
  EXPECT_EQ(*finish_area_neighbour(areas, {10.0, 45.0}), Vec2(41.0, 45.0));
  // Beyond a corner: both coordinates moved in.
  EXPECT_EQ(*finish_area_neighbour(areas, {70.0, 0.0}), Vec2(59.0, 41.0));
  // The second area is 1.5 m wide: the inset stops at its middle line.
  EXPECT_EQ(*finish_area_neighbour(areas, {150.0, 150.0}), Vec2(140.75, 150.0));
  EXPECT_FALSE(finish_area_neighbour(areas, {50.0, 50.0}).has_value());  // already inside
  EXPECT_FALSE(finish_area_neighbour({}, {50.0, 50.0}).has_value());
}

// ---- select_points -----------------------------------------------------------------------

// A stand-in for the path planner that is exact for these worlds: free is inside the bounds and
// `margin_m` from every no_fly polygon; reachable is whatever the test says.
struct StandIn {
  const Mission* mission = nullptr;
  double margin_m = 2.0;
  std::function<bool(const Vec2&)> reachable = [](const Vec2&) { return true; };
  mutable int free_calls = 0;
  mutable int reachable_calls = 0;

  FlightSpace flight_space() const {
    return {[this](const Vec2& p) {
              ++free_calls;
              if (!mission->bounds.contains(p)) return false;
              for (const Obstacle& obstacle : mission->obstacles) {
                if (obstacle.no_fly && obstacle.polygon.distance(p) <= margin_m) return false;
              }
              return true;
            },
            [this](const Vec2&, const Vec2& to) {
              ++reachable_calls;
              return reachable(to);
            }};
  }
};

PointSelectionResult select(const Mission& mission, const StandIn& stand_in,
                            const PlannerParameters& parameters,
                            const std::vector<ParticleSet>& particles, std::uint64_t seed,
                            const Vec2& start = {5.0, 5.0}) {
  std::vector<Polygon> blockers;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (obstacle.blocks_sight) blockers.push_back(obstacle.polygon);
  }
  Rng rng(seed);
  return select_points(mission, SightBlockers(blockers), stand_in.flight_space(), parameters,
                       particles, nothing_done(mission), start, rng);
}

TEST(PlanningSelectPoints, ClimbsToASinglePeak) {
  // An OT belief concentrated at one point of a 100 m world, Cl_R = 100 m so U has a slope
  // everywhere: U falls strictly with the distance d to the peak. From d, the best of 8 directions
  // is within 22.5° of the peak, and a 5 m step that way shortens d when
  // d² + 25 − 10 d cos 22.5° < d², i.e. d > 2.5 / cos 22.5° ≈ 2.706 m; so every climb ends within
  // that of the peak (which is not on any lattice of the climbs' steps).
  const Mission mission = mission_of({target(50.0, 100.0)}, 100.0);
  const Vec2 peak{37.3, 61.7};
  const StandIn stand_in{&mission};
  PlannerParameters parameters;
  parameters.n_pg = 1;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PointSelectionResult result =
        select(mission, stand_in, parameters, {particles_at({peak, peak, peak})}, seed);
    ASSERT_EQ(result.points.size(), 1u);
    EXPECT_LE((result.points[0] - peak).norm(), 2.5 / std::cos(std::numbers::pi / 8.0) + 1e-9)
        << "seed " << seed;
  }
}

TEST(PlanningSelectPoints, PointsKeepOutOfADangersRadius) {
  // Only a danger at the centre (C_R = 40 m): U ≤ 0 and the penalty ≤ 0, so a restart that lands
  // outside C_R and r_div from the chosen points has the maximum 0 and the round's best is one
  // such point. The area excluded for the 7th point is at most π·40² + 6·π·30² ≈ 55 % of the
  // world, so a round misses with probability < 0.55^10 ≈ 0.3 % (a fixed seed decides it).
  const Mission mission = mission_of({danger(5.0, 40.0)});
  const Vec2 centre{100.0, 100.0};
  const StandIn stand_in{&mission};
  const PlannerParameters parameters;
  const PointSelectionResult result =
      select(mission, stand_in, parameters, {particles_at({centre})}, 11);
  ASSERT_EQ(result.points.size(), 7u);
  for (const Vec2& p : result.points) EXPECT_GE((p - centre).norm(), 40.0) << p.transpose();
}

TEST(PlanningSelectPoints, EveryPointFreeAndReachableAndNpgRespected) {
  Mission mission = mission_of({target(50.0, 60.0), danger()});
  mission.obstacles.push_back({square(60.0, 60.0, 100.0, 90.0), true, true});
  mission.obstacles.push_back({square(120.0, 20.0, 140.0, 70.0), true, false});
  mission.finish_areas.push_back({Box{{170.0, 170.0}, {190.0, 190.0}}, 30.0});
  // Reachable: anything but the band x > 150 and y < 100 (a stand-in for a walled-off region).
  StandIn stand_in{&mission};
  stand_in.reachable = [](const Vec2& p) { return !(p.x() > 150.0 && p.y() < 100.0); };
  const std::vector<ParticleSet> particles{
      particles_at({{165.0, 40.0}, {170.0, 45.0}, {160.0, 50.0}}),  // the target, walled off
      particles_at({{100.0, 140.0}, {105.0, 135.0}})};
  for (int n_pg : {0, 1, 4, 7}) {
    PlannerParameters parameters;
    parameters.n_pg = n_pg;
    stand_in.reachable_calls = 0;
    const PointSelectionResult result = select(mission, stand_in, parameters, particles, 5);
    EXPECT_EQ(static_cast<int>(result.points.size()), n_pg);
    // Each round asks at least once, and at most once per restart.
    EXPECT_GE(stand_in.reachable_calls, n_pg);
    EXPECT_LE(stand_in.reachable_calls, n_pg * parameters.hill_climb_restarts);
    for (const Vec2& p : result.points) {
      EXPECT_TRUE(stand_in.flight_space().is_free(p)) << p.transpose();
      EXPECT_TRUE(stand_in.reachable(p)) << p.transpose();
    }
    if (n_pg == 0) {
      EXPECT_EQ(result.utility_evaluations, 0u);
    }
  }
}

TEST(PlanningSelectPoints, UnreachableEverywhereGivesNoPoints) {
  const Mission mission = mission_of({target()});
  StandIn stand_in{&mission};
  stand_in.reachable = [](const Vec2&) { return false; };
  const PlannerParameters parameters;
  const PointSelectionResult result =
      select(mission, stand_in, parameters, {particles_at({{50.0, 50.0}})}, 3);
  EXPECT_TRUE(result.points.empty());
  EXPECT_GT(result.utility_evaluations, 0u);
}

TEST(PlanningSelectPoints, FirstPointGoesIntoTheFinishAreaAndOnePerAreaKeepsTheRestOut) {
  // Nothing but a finish area's reward: from any restart, the finish-area neighbour is free and
  // worth R_fa > 0, so every climb ends inside the area, and so does the first point. The paper's
  // selection: a second point inside the 20 m area is worth at least R_fa − P_div (1 − 28.3 / 30)
  // ≈ 23.9 > 0, the most any point outside is worth, so it is inside too. With one point per area,
  // inside is worth 0 − a penalty (every point of the area is within r_div = 30 m of the first),
  // so the later points stay outside it.
  Mission mission = mission_of({danger(5.0, 40.0)});
  const Box area{{150.0, 20.0}, {170.0, 40.0}};
  mission.finish_areas.push_back({area, 25.0});
  const StandIn stand_in{&mission};
  PlannerParameters parameters;
  parameters.n_pg = 3;
  const std::vector<ParticleSet> particles{particles_at({{20.0, 180.0}})};
  const PointSelectionResult paper = select(mission, stand_in, parameters, particles, 9);
  ASSERT_EQ(paper.points.size(), 3u);
  EXPECT_TRUE(area.contains(paper.points[0])) << paper.points[0].transpose();
  EXPECT_TRUE(area.contains(paper.points[1])) << paper.points[1].transpose();
  parameters.one_point_per_finish_area = true;
  const PointSelectionResult one = select(mission, stand_in, parameters, particles, 9);
  ASSERT_EQ(one.points.size(), 3u);
  EXPECT_TRUE(area.contains(one.points[0])) << one.points[0].transpose();
  EXPECT_FALSE(area.contains(one.points[1])) << one.points[1].transpose();
  EXPECT_FALSE(area.contains(one.points[2])) << one.points[2].transpose();
}

TEST(PlanningSelectPoints, CountsOneEvaluationPerPointEvaluated) {
  // In an empty world every point in the bounds is free, so each is_free call inside the bounds is
  // followed by exactly one evaluation (random draws and neighbours alike); the stand-in is only
  // asked about points in the bounds, since select_points checks the bounds first.
  const Mission mission = mission_of({target()});
  const StandIn stand_in{&mission};
  const PlannerParameters parameters;
  const PointSelectionResult result =
      select(mission, stand_in, parameters, {particles_at({{60.0, 70.0}})}, 4);
  EXPECT_EQ(result.utility_evaluations, static_cast<std::uint64_t>(stand_in.free_calls));
  EXPECT_GE(result.utility_evaluations, 7u * 10u * 2u);  // each restart: its origin and a neighbour
  // One agent of one particle: each evaluation averaged over that one particle.
  EXPECT_EQ(result.utility_particle_terms, result.utility_evaluations);
}

TEST(PlanningSelectPoints, ParticleTermsAreEvaluationsTimesAllAgentsParticles) {
  const Mission mission = mission_of({target(), danger(5.0, 40.0)});
  const StandIn stand_in{&mission};
  const PlannerParameters parameters;
  const PointSelectionResult result =
      select(mission, stand_in, parameters,
             {particles_at({{60.0, 70.0}, {61.0, 70.0}, {62.0, 70.0}}),
              particles_at({{20.0, 20.0}, {21.0, 20.0}})},
             4);
  EXPECT_GT(result.utility_evaluations, 0u);
  EXPECT_EQ(result.utility_particle_terms, 5u * result.utility_evaluations);
}

TEST(PlanningSelectPoints, DeterministicGivenTheRng) {
  const Mission mission = mission_of({target(), danger()});
  const StandIn stand_in{&mission};
  const PlannerParameters parameters;
  const std::vector<ParticleSet> particles{particles_at({{60.0, 70.0}, {65.0, 72.0}}),
                                           particles_at({{120.0, 100.0}})};
  const PointSelectionResult a = select(mission, stand_in, parameters, particles, 21);
  const PointSelectionResult b = select(mission, stand_in, parameters, particles, 21);
  const PointSelectionResult c = select(mission, stand_in, parameters, particles, 22);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.utility_evaluations, b.utility_evaluations);
  EXPECT_NE(a.points, c.points);
}

TEST(PlanningSelectPoints, RefusesBadParameters) {
  const Mission mission = mission_of({target()});
  const StandIn stand_in{&mission};
  const std::vector<ParticleSet> particles{particles_at({{60.0, 70.0}})};
  PlannerParameters negative;
  negative.n_pg = -1;
  EXPECT_THROW(select(mission, stand_in, negative, particles, 1), std::invalid_argument);
  PlannerParameters no_restarts;
  no_restarts.hill_climb_restarts = 0;
  EXPECT_THROW(select(mission, stand_in, no_restarts, particles, 1), std::invalid_argument);
  EXPECT_THROW(select(mission, stand_in, PlannerParameters{}, particles, 1, {INFINITY, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(select(mission, stand_in, PlannerParameters{}, {}, 1), std::invalid_argument);
}

// ---- select_points with the mission's PathPlanner ----------------------------------------

// A building shaped like a C around a 70 m courtyard, open to the east by a 2 m slit: the
// courtyard is free (≥ 2 m from the walls) but no path with the 2 m margin gets in.
Mission courtyard_mission() {
  Mission mission = mission_of({target(50.0, 50.0), danger(5.0, 40.0)});
  mission.vehicle.start = {10.0, 10.0};
  mission.obstacles.push_back({Polygon({{60.0, 60.0},
                                        {140.0, 60.0},
                                        {140.0, 99.0},
                                        {135.0, 99.0},
                                        {135.0, 65.0},
                                        {65.0, 65.0},
                                        {65.0, 135.0},
                                        {135.0, 135.0},
                                        {135.0, 101.0},
                                        {140.0, 101.0},
                                        {140.0, 140.0},
                                        {60.0, 140.0}}),
                               true, true});
  mission.finish_areas.push_back({Box{{170.0, 170.0}, {190.0, 190.0}}, 30.0});
  return mission;
}

TEST(PlanningSelectPointsWithPlanner, PointsAreFreeAndReachableNeverInTheSealedCourtyard) {
  const Mission mission = courtyard_mission();
  const PlannerParameters parameters;
  const PlanningContext context(mission, parameters);
  const Vec2 start = mission.vehicle.start;
  // The target is believed to be in the courtyard: climbs that start there end at it, and must
  // be dropped for the next best restart.
  const std::vector<ParticleSet> particles{
      particles_at({{100.0, 100.0}, {95.0, 105.0}, {104.0, 98.0}}),
      particles_at({{30.0, 170.0}, {35.0, 165.0}})};
  const MissionProgress progress = nothing_done(mission);
  ASSERT_TRUE(context.path_planner().is_free({100.0, 100.0}));
  ASSERT_FALSE(context.path_planner().plan(start, {100.0, 100.0}).has_value());
  const Box courtyard{{65.0, 65.0}, {135.0, 135.0}};
  for (std::uint64_t seed : {1u, 2u}) {
    Rng rng(seed);
    const PointSelectionResult result =
        select_points(context, parameters, particles, progress, start, rng);
    ASSERT_EQ(result.points.size(), 7u) << "seed " << seed;
    for (const Vec2& p : result.points) {
      EXPECT_TRUE(context.path_planner().is_free(p)) << p.transpose();
      EXPECT_TRUE(context.path_planner().plan(start, p).has_value()) << p.transpose();
      EXPECT_FALSE(courtyard.contains(p)) << p.transpose();
    }
    Rng again(seed);
    const PointSelectionResult repeat =
        select_points(context, parameters, particles, progress, start, again);
    EXPECT_EQ(repeat.points, result.points);
    EXPECT_EQ(repeat.utility_evaluations, result.utility_evaluations);
  }
  // The same through the pieces, counting the planner's refusals: the drop-and-try-the-next path
  // was really taken, and the answer is the context form's.
  int refused = 0;
  const PathPlanner& planner = context.path_planner();
  const FlightSpace counting{[&](const Vec2& p) { return planner.is_free(p); },
                             [&](const Vec2& from, const Vec2& to) {
                               const bool reachable = planner.plan(from, to).has_value();
                               refused += reachable ? 0 : 1;
                               return reachable;
                             }};
  Rng rng(1), same(1);
  const PointSelectionResult pieces = select_points(mission, context.sight_blockers(), counting,
                                                    parameters, particles, progress, start, rng);
  EXPECT_GT(refused, 0);
  EXPECT_EQ(pieces.points,
            select_points(context, parameters, particles, progress, start, same).points);
}

TEST(PlanningSelectPointsWithPlanner, ContextFormsAgreeWithThePieces) {
  const Mission mission = courtyard_mission();
  const PlannerParameters parameters;
  const PlanningContext context(mission, parameters);
  const std::vector<ParticleSet> particles{particles_at({{150.0, 30.0}}),
                                           particles_at({{30.0, 170.0}})};
  const MissionProgress progress = nothing_done(mission);
  const SightBlockers sight(sight_blocking_polygons(mission));
  for (const Vec2& p : {Vec2(160.0, 40.0), Vec2(150.0, 100.0), Vec2(180.0, 180.0)}) {
    EXPECT_EQ(expected_point_utility(context, particles, progress, p),
              expected_point_utility(mission, sight, particles, progress, p));
  }
  const std::vector<Vec2> selected{{175.0, 175.0}};
  EXPECT_EQ(diversity_penalty(context, parameters, selected, {180.0, 180.0}),
            diversity_penalty(mission.finish_areas, parameters, selected, {180.0, 180.0}));
}

}  // namespace
}  // namespace aloft
