#include "aloft/world/random_world.hpp"

#include "aloft/core/random.hpp"
#include "aloft/geometry/segment.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft {
namespace {

constexpr int kSeeds = 1000;
constexpr double kTiny = 1e-9;

// The 1000 worlds every test looks at, drawn once per binary.
const std::vector<Scenario>& worlds() {
  static const std::vector<Scenario> all = [] {
    std::vector<Scenario> drawn;
    drawn.reserve(kSeeds);
    for (int seed = 0; seed < kSeeds; ++seed) drawn.push_back(make_random_world(seed));
    return drawn;
  }();
  return all;
}

bool is_convex(const Polygon& polygon) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon.vertex(i);
    const Vec2& b = polygon.edge_end(i);
    const Vec2& c = polygon.edge_end((i + 1) % polygon.size());
    if (orientation(a, b, c) < 0.0) return false;  // stored counter-clockwise: a right turn
  }
  return true;
}

// A finish area overlaps a polygon when one holds a point of the other or their edges meet.
bool box_meets_polygon(const Box& box, const Polygon& polygon) {
  const std::vector<Vec2> corners{
      box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}};
  for (const Vec2& v : polygon.vertices())
    if (box.contains(v)) return true;
  for (const Vec2& c : corners)
    if (polygon.contains(c)) return true;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < polygon.size(); ++j) {
      if (segments_touch(corners[i], corners[(i + 1) % 4], polygon.vertex(j), polygon.edge_end(j)))
        return true;
    }
  }
  return false;
}

bool segment_meets_polygon(const Vec2& a, const Vec2& b, const Polygon& polygon) {
  if (polygon.contains(a) || polygon.contains(b)) return true;
  for (std::size_t j = 0; j < polygon.size(); ++j)
    if (segments_touch(a, b, polygon.vertex(j), polygon.edge_end(j))) return true;
  return false;
}

// The test's own reachability, independent of the generator's: a 2 m grid with centres at odd
// metres, 8-connected, a move allowed when its straight segment touches no no_fly polygon (exact,
// no clearance). Sound by construction; it finds every route the generator's 1 m / 2 m-clearance
// grid accepts, since that route keeps 1.5 m clearance and 2 m cells have a half-diagonal of 1.41
// m.
class TestFlightGraph {
 public:
  explicit TestFlightGraph(const Mission& mission) : mission_(mission) {
    for (const Obstacle& o : mission.obstacles)
      if (o.no_fly) no_fly_.push_back(&o.polygon);
  }

  std::vector<bool> reachable(const Vec2& start,
                              const std::vector<FinishArea>& finish_areas) const {
    const Vec2 origin = mission_.bounds.min;
    const int n = static_cast<int>(mission_.bounds.size().maxCoeff() / 2.0);  // square worlds only
    const auto centre = [&](int c, int r) {
      return Vec2(origin.x() + 2.0 * c + 1.0, origin.y() + 2.0 * r + 1.0);
    };
    std::vector<bool> result(finish_areas.size(), false);
    std::vector<char> seen(n * n, 0);
    std::deque<std::pair<int, int>> queue;
    const int c0 = static_cast<int>((start.x() - origin.x()) / 2.0);
    const int r0 = static_cast<int>((start.y() - origin.y()) / 2.0);
    if (c0 < 0 || r0 < 0 || c0 >= n || r0 >= n || !free_move(start, centre(c0, r0))) return result;
    seen[r0 * n + c0] = 1;
    queue.emplace_back(c0, r0);
    std::size_t found = 0;
    while (!queue.empty() && found < finish_areas.size()) {
      const auto [c, r] = queue.front();
      queue.pop_front();
      const Vec2 p = centre(c, r);
      for (std::size_t f = 0; f < finish_areas.size(); ++f) {
        if (!result[f] && finish_areas[f].area.contains(p)) {
          result[f] = true;
          ++found;
        }
      }
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int nc = c + dc, nr = r + dr;
          if ((dc == 0 && dr == 0) || nc < 0 || nr < 0 || nc >= n || nr >= n || seen[nr * n + nc])
            continue;
          if (!free_move(p, centre(nc, nr))) continue;
          seen[nr * n + nc] = 1;
          queue.emplace_back(nc, nr);
        }
      }
    }
    return result;
  }

 private:
  bool free_move(const Vec2& a, const Vec2& b) const {
    const Box span{a.cwiseMin(b), a.cwiseMax(b)};
    for (const Polygon* polygon : no_fly_) {
      const Box& pb = polygon->bounds();
      if (span.max.x() < pb.min.x() || span.min.x() > pb.max.x() || span.max.y() < pb.min.y() ||
          span.min.y() > pb.max.y())
        continue;
      if (segment_meets_polygon(a, b, *polygon)) return false;
    }
    return true;
  }

  const Mission& mission_;
  std::vector<const Polygon*> no_fly_;
};

void expect_counts_sizes_and_ranges(const Scenario& s) {
  const Mission& m = s.mission;
  EXPECT_EQ(m.name, "random-" + std::to_string(s.seed));
  EXPECT_EQ(m.bounds.min, Vec2(0, 0));
  EXPECT_EQ(m.bounds.max, Vec2(200, 200));
  ASSERT_GE(m.obstacles.size(), 4u);
  ASSERT_LE(m.obstacles.size(), 8u);
  for (const Obstacle& o : m.obstacles) {
    EXPECT_EQ(Polygon::validate(o.polygon.vertices()), std::nullopt);
    EXPECT_TRUE(o.no_fly);  // buildings and restricted zones are both no-fly
    const Vec2 size = o.polygon.bounds().size();
    EXPECT_GE(std::min(size.x(), size.y()), 10.0 - kTiny);
    EXPECT_LE(std::max(size.x(), size.y()), 40.0 + kTiny);
    for (const Vec2& v : o.polygon.vertices()) EXPECT_TRUE(m.bounds.contains(v));
  }
  ASSERT_EQ(m.finish_areas.size(), 2u);
  for (const FinishArea& f : m.finish_areas) {
    EXPECT_NEAR(f.area.size().x(), 20.0, kTiny);
    EXPECT_NEAR(f.area.size().y(), 20.0, kTiny);
    EXPECT_TRUE(m.bounds.contains(f.area));
    EXPECT_GE(f.reward, 10.0);
    EXPECT_LE(f.reward, 40.0);
  }
  EXPECT_GE(m.roads.node_count(), 6u);
  EXPECT_LE(m.roads.node_count(), 12u);
  ASSERT_EQ(m.agents.size(), 3u);
  ASSERT_EQ(s.truth.size(), 3u);
  EXPECT_EQ(m.agents[0].kind, AgentKind::danger);
  EXPECT_EQ(m.agents[1].kind, AgentKind::danger);
  EXPECT_EQ(m.agents[2].kind, AgentKind::target);
  EXPECT_EQ(m.agents[0].max_speed_mps, 3.0);
  EXPECT_EQ(m.agents[2].max_speed_mps, 2.0);
  for (const AgentSpec& a : m.agents) {
    EXPECT_EQ(a.prior.sigma_m, 15.0);
    EXPECT_TRUE(m.bounds.contains(a.prior.mean));
  }
}

void expect_connected_roads_without_self_or_duplicate_links(const Scenario& s) {
  const RoadNetwork& roads = s.mission.roads;
  const int n = static_cast<int>(roads.node_count());
  ASSERT_GE(static_cast<int>(roads.link_count()), n - 1);
  std::set<std::pair<int, int>> pairs;
  for (const RoadLink& l : roads.links()) {
    EXPECT_NE(l.from, l.to);
    EXPECT_TRUE(pairs.insert(std::minmax(l.from, l.to)).second);
  }
  std::vector<char> seen(n, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  int visited = 1;
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    for (int link : roads.links_at(node)) {
      const int other = roads.link(link).from == node ? roads.link(link).to : roads.link(link).from;
      if (!seen[other]) {
        seen[other] = 1;
        ++visited;
        stack.push_back(other);
      }
    }
  }
  EXPECT_EQ(visited, n);
}

void expect_free_truths_and_road_agents_on_a_link(const Scenario& s) {
  const Mission& m = s.mission;
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    const Vec2& p = s.truth[i].position;
    EXPECT_TRUE(m.bounds.contains(p));
    for (const Obstacle& o : m.obstacles) EXPECT_FALSE(o.no_fly && o.polygon.contains(p));
    if (m.agents[i].motion == MotionKind::road) {
      EXPECT_LT(m.roads.project(p).offset_m, 1e-9);
    }
  }
}

TEST(RandomWorld, StartIsFreeAndFinishAreasAreFreeAndReachable) {
  for (const Scenario& s : worlds()) {
    const Mission& m = s.mission;
    SCOPED_TRACE(m.name);
    const Vec2& start = m.vehicle.start;
    EXPECT_TRUE(m.bounds.contains(start));
    for (const Obstacle& o : m.obstacles) {
      EXPECT_FALSE(o.polygon.contains(start));
      EXPECT_GE(o.polygon.distance_to_boundary(start), 2.0);
      for (const FinishArea& f : m.finish_areas) EXPECT_FALSE(box_meets_polygon(f.area, o.polygon));
    }
    const std::vector<bool> reachable = TestFlightGraph(m).reachable(start, m.finish_areas);
    for (std::size_t f = 0; f < reachable.size(); ++f)
      EXPECT_TRUE(reachable[f]) << "finish area " << f;
  }
}

// The per-world checks share one test so the 1000 worlds are drawn once per process (ctest runs
// each test in a process of its own, and the suite also runs under ASan).
TEST(RandomWorld, EveryWorldHasTheFamilysShapeAndPassesValidateScenario) {
  for (const Scenario& s : worlds()) {
    SCOPED_TRACE(s.mission.name);
    expect_counts_sizes_and_ranges(s);
    expect_connected_roads_without_self_or_duplicate_links(s);
    expect_free_truths_and_road_agents_on_a_link(s);
    for (const ScenarioError& e : validate_scenario(s)) ADD_FAILURE() << e.to_string();
  }
}

void expect_same(const Scenario& a, const Scenario& b) {
  const Mission& x = a.mission;
  const Mission& y = b.mission;
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(x.name, y.name);
  EXPECT_EQ(x.duration_s, y.duration_s);
  EXPECT_EQ(x.bounds.min, y.bounds.min);
  EXPECT_EQ(x.bounds.max, y.bounds.max);
  EXPECT_EQ(x.vehicle.start, y.vehicle.start);
  EXPECT_EQ(x.vehicle.speed_mps, y.vehicle.speed_mps);
  EXPECT_EQ(x.time_cost_per_s, y.time_cost_per_s);
  ASSERT_EQ(x.obstacles.size(), y.obstacles.size());
  for (std::size_t i = 0; i < x.obstacles.size(); ++i) {
    EXPECT_EQ(x.obstacles[i].polygon.vertices(), y.obstacles[i].polygon.vertices());
    EXPECT_EQ(x.obstacles[i].no_fly, y.obstacles[i].no_fly);
    EXPECT_EQ(x.obstacles[i].blocks_sight, y.obstacles[i].blocks_sight);
  }
  ASSERT_EQ(x.finish_areas.size(), y.finish_areas.size());
  for (std::size_t i = 0; i < x.finish_areas.size(); ++i) {
    EXPECT_EQ(x.finish_areas[i].area.min, y.finish_areas[i].area.min);
    EXPECT_EQ(x.finish_areas[i].area.max, y.finish_areas[i].area.max);
    EXPECT_EQ(x.finish_areas[i].reward, y.finish_areas[i].reward);
  }
  ASSERT_EQ(x.roads.node_count(), y.roads.node_count());
  for (int i = 0; i < static_cast<int>(x.roads.node_count()); ++i) {
    EXPECT_EQ(x.roads.node_name(i), y.roads.node_name(i));
    EXPECT_EQ(x.roads.node_position(i), y.roads.node_position(i));
  }
  ASSERT_EQ(x.roads.link_count(), y.roads.link_count());
  for (int i = 0; i < static_cast<int>(x.roads.link_count()); ++i) {
    EXPECT_EQ(x.roads.link(i).from, y.roads.link(i).from);
    EXPECT_EQ(x.roads.link(i).to, y.roads.link(i).to);
  }
  ASSERT_EQ(x.agents.size(), y.agents.size());
  for (std::size_t i = 0; i < x.agents.size(); ++i) {
    EXPECT_EQ(x.agents[i].id, y.agents[i].id);
    EXPECT_EQ(x.agents[i].kind, y.agents[i].kind);
    EXPECT_EQ(x.agents[i].motion, y.agents[i].motion);
    EXPECT_EQ(x.agents[i].max_speed_mps, y.agents[i].max_speed_mps);
    EXPECT_EQ(x.agents[i].prior.mean, y.agents[i].prior.mean);
    EXPECT_EQ(x.agents[i].prior.sigma_m, y.agents[i].prior.sigma_m);
  }
  ASSERT_EQ(a.truth.size(), b.truth.size());
  for (std::size_t i = 0; i < a.truth.size(); ++i) {
    EXPECT_EQ(a.truth[i].position, b.truth[i].position);
    EXPECT_EQ(a.truth[i].velocity, b.truth[i].velocity);
  }
}

TEST(RandomWorld, SameSeedSameWorld) {
  for (int seed : {0, 1, 17, 999, 123456})
    expect_same(make_random_world(seed), make_random_world(seed));
  expect_same(make_random_world(1ULL << 63), make_random_world(1ULL << 63));
}

TEST(RandomWorld, DifferentSeedsDiffer) {
  Scenario previous = make_random_world(0);
  for (int seed = 1; seed < 100; ++seed) {
    const Scenario next = make_random_world(seed);
    EXPECT_NE(next.mission.vehicle.start, previous.mission.vehicle.start);
    EXPECT_NE(next.mission.obstacles[0].polygon.vertices(),
              previous.mission.obstacles[0].polygon.vertices());
    EXPECT_NE(next.truth[0].position, previous.truth[0].position);
    previous = next;
  }
}

TEST(RandomWorld, FamilyIsVaried) {
  int free_agents = 0, road_agents = 0, convex = 0, non_convex = 0, buildings = 0, zones = 0;
  std::set<std::size_t> obstacle_counts, node_counts;
  double reward_sum = 0.0;
  int rewards = 0;
  for (const Scenario& s : worlds()) {
    for (const AgentSpec& a : s.mission.agents)
      (a.motion == MotionKind::road ? road_agents : free_agents)++;
    for (const Obstacle& o : s.mission.obstacles) {
      (is_convex(o.polygon) ? convex : non_convex)++;
      (o.blocks_sight ? buildings : zones)++;
    }
    for (const FinishArea& f : s.mission.finish_areas) {
      reward_sum += f.reward;
      ++rewards;
    }
    obstacle_counts.insert(s.mission.obstacles.size());
    node_counts.insert(s.mission.roads.node_count());
  }
  EXPECT_GT(convex, 0);
  EXPECT_GT(non_convex, 0);
  EXPECT_GT(zones, 0);
  EXPECT_GT(buildings, zones);  // most obstacles are buildings
  EXPECT_EQ(obstacle_counts, (std::set<std::size_t>{4, 5, 6, 7, 8}));
  EXPECT_EQ(node_counts.size(), 7u);  // every count in 6..12 occurs
  // Road vs free is a fair coin per agent: binomial sd sqrt(0.25 / 3000) = 9.1e-3, 5 sd = 0.046.
  const double road_fraction = static_cast<double>(road_agents) / (road_agents + free_agents);
  EXPECT_NEAR(road_fraction, 0.5, 0.046);
  // Rewards U[10, 40]: sd of the mean of 2000 is 30 / sqrt(12 * 2000) = 0.19, 5 sd = 0.97.
  EXPECT_NEAR(reward_sum / rewards, 25.0, 0.97);
}

TEST(RandomWorld, PriorOffsetsHaveSigma15AwayFromTheEdges) {
  // Checks the priors' offset sd per axis where clamping is negligible (truth ≥ 60 m = 4 σ from
  // every edge); sd of a sample sd is σ / sqrt(2n), tolerance 5 of them.
  double sum_sq = 0.0;
  int n = 0;
  for (const Scenario& s : worlds()) {
    for (std::size_t i = 0; i < s.truth.size(); ++i) {
      const Vec2& p = s.truth[i].position;
      if (p.minCoeff() < 60.0 || p.maxCoeff() > 140.0) continue;
      const Vec2 offset = s.mission.agents[i].prior.mean - p;
      sum_sq += offset.squaredNorm();
      n += 2;
    }
  }
  ASSERT_GT(n, 400);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 15.0, 5.0 * 15.0 / std::sqrt(2.0 * n));
}

TEST(RandomWorld, BadOptionsAreRejectedWithTheirName) {
  RandomWorldOptions options;
  options.min_obstacles = 9;
  try {
    make_random_world(1, options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_obstacles"), std::string::npos);
  }
  options = {};
  options.flight_clearance_m = 0.2;
  EXPECT_THROW(make_random_world(1, options), std::invalid_argument);
}

TEST(RandomWorld, OptionsAreHonoured) {
  RandomWorldOptions options;
  options.dangers = 1;
  options.targets = 3;
  options.finish_areas = 1;
  options.min_obstacles = options.max_obstacles = 8;
  options.road_agent_probability = 1.0;
  for (int seed = 0; seed < 20; ++seed) {
    const Scenario s = make_random_world(seed, options);
    EXPECT_EQ(s.mission.obstacles.size(), 8u);
    EXPECT_EQ(s.mission.finish_areas.size(), 1u);
    ASSERT_EQ(s.mission.agents.size(), 4u);
    EXPECT_EQ(s.mission.agents[3].id, "t3");
    for (const AgentSpec& a : s.mission.agents) EXPECT_EQ(a.motion, MotionKind::road);
    EXPECT_TRUE(validate_scenario(s).empty());
  }
}

// reachable_finish_areas on hand-made worlds.
Mission walled_mission(double gap_m) {
  Mission m;
  m.bounds = {{0, 0}, {100, 100}};
  m.vehicle.start = {20, 50};
  // A wall across x = 50, with a gap of gap_m centred on y = 50.
  const double half = gap_m / 2.0;
  m.obstacles.push_back({Polygon({{48, 0}, {52, 0}, {52, 50 - half}, {48, 50 - half}})});
  m.obstacles.push_back({Polygon({{48, 50 + half}, {52, 50 + half}, {52, 100}, {48, 100}})});
  m.finish_areas.push_back({{{70, 40}, {90, 60}}, 10.0});  // behind the wall
  m.finish_areas.push_back({{{5, 5}, {25, 25}}, 10.0});    // on the start's side
  return m;
}

TEST(ReachableFinishAreas, WallWithoutAGapSeparates) {
  EXPECT_EQ(reachable_finish_areas(walled_mission(0.0)), (std::vector<bool>{false, true}));
}

TEST(ReachableFinishAreas, GapWideEnoughForTheClearanceJoins) {
  // A 10 m gap leaves centres with ≥ 2 m clearance on either side of the wall's line.
  EXPECT_EQ(reachable_finish_areas(walled_mission(10.0)), (std::vector<bool>{true, true}));
}

TEST(ReachableFinishAreas, GapNarrowerThanTwiceTheClearanceSeparates) {
  // A 3 m gap: every point in it is within 1.5 m < 2 m of the wall.
  EXPECT_EQ(reachable_finish_areas(walled_mission(3.0)), (std::vector<bool>{false, true}));
}

TEST(ReachableFinishAreas, RestrictedZonesBlockFlightToo) {
  Mission m = walled_mission(0.0);
  for (Obstacle& o : m.obstacles) o.blocks_sight = false;
  EXPECT_EQ(reachable_finish_areas(m)[0], false);
  for (Obstacle& o : m.obstacles) o.no_fly = false;  // sight-only obstacles do not
  EXPECT_EQ(reachable_finish_areas(m)[0], true);
}

TEST(ReachableFinishAreas, StartInsideAnObstacleReachesNothing) {
  Mission m = walled_mission(10.0);
  m.vehicle.start = {50, 20};
  EXPECT_EQ(reachable_finish_areas(m), (std::vector<bool>{false, false}));
}

TEST(ReachableFinishAreas, BadInputGivesAnAnswerOrAClearErrorNeverACrash) {
  Mission m = walled_mission(10.0);
  m.vehicle.start = {-5, 50};  // outside the world
  EXPECT_EQ(reachable_finish_areas(m), (std::vector<bool>{false, false}));
  m.vehicle.start = {std::nan(""), 50};
  EXPECT_EQ(reachable_finish_areas(m), (std::vector<bool>{false, false}));
  m = walled_mission(10.0);
  m.obstacles.push_back({Polygon({{std::nan(""), 1}, {1e300, 2}, {3, -1e300}})});
  EXPECT_NO_THROW(reachable_finish_areas(m));
  m.bounds = {{0, 0}, {1e6, 1e6}};
  EXPECT_THROW(reachable_finish_areas(m), std::invalid_argument);
  m.bounds = {{0, 0}, {0, 100}};
  EXPECT_THROW(reachable_finish_areas(m), std::invalid_argument);
}

TEST(ReachableFinishAreas, RejectsACellTooCoarseForItsClearance) {
  EXPECT_THROW(reachable_finish_areas(walled_mission(10.0), {4.0, 2.0}), std::invalid_argument);
}

// Crowded hand-made worlds (overlapping rectangles, so some starts are walled in): whenever
// reachable_finish_areas says yes, the test's exact-segment search must find a route too (the
// library's route keeps 1.5 m clearance, which the 2 m search always follows); both verdicts occur.
TEST(ReachableFinishAreas, AgreesWithAnIndependentSearchWhenItSaysYes) {
  Rng rng(2024);
  int yes = 0, no = 0, missed = 0;
  for (int world = 0; world < 300; ++world) {
    Mission m;
    m.bounds = {{0, 0}, {100, 100}};
    for (int i = 0; i < 14; ++i) {
      const Vec2 size(rng.uniform(5, 40), rng.uniform(5, 40));
      const Vec2 corner(rng.uniform(0, 100 - size.x()), rng.uniform(0, 100 - size.y()));
      const Vec2 far = corner + size;
      m.obstacles.push_back({Polygon({corner, {far.x(), corner.y()}, far, {corner.x(), far.y()}})});
    }
    const auto clear_box = [&](const Box& box) {
      for (const Obstacle& o : m.obstacles) {
        const Box& b = o.polygon.bounds();
        if (box.min.x() - 3 < b.max.x() && b.min.x() < box.max.x() + 3 &&
            box.min.y() - 3 < b.max.y() && b.min.y() < box.max.y() + 3)
          return false;
      }
      return true;
    };
    for (int draw = 0; draw < 50 && m.finish_areas.empty(); ++draw) {
      const Vec2 corner(rng.uniform(0, 90), rng.uniform(0, 90));
      const Box box{corner, corner + Vec2(10, 10)};
      if (clear_box(box)) m.finish_areas.push_back({box, 10.0});
    }
    if (m.finish_areas.empty()) continue;
    bool placed = false;
    for (int draw = 0; draw < 50 && !placed; ++draw) {
      m.vehicle.start = Vec2(rng.uniform(0, 100), rng.uniform(0, 100));
      placed = has_flight_clearance(m.obstacles, m.vehicle.start, 2.8);
    }
    if (!placed) continue;
    const bool library = reachable_finish_areas(m)[0];
    const bool search = TestFlightGraph(m).reachable(m.vehicle.start, m.finish_areas)[0];
    if (library) {
      EXPECT_TRUE(search) << "world " << world;
    }
    (library ? yes : no)++;
    missed += !library && search;
  }
  EXPECT_GT(yes, 20);
  EXPECT_GT(no, 20);
  RecordProperty("conservative_misses", missed);
}

TEST(HasFlightClearance, MeasuresFromTheBoundary) {
  const std::vector<Obstacle> obstacles{{Polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}})}};
  EXPECT_FALSE(has_flight_clearance(obstacles, {5, 5}, 2.0));     // inside
  EXPECT_FALSE(has_flight_clearance(obstacles, {11.5, 5}, 2.0));  // 1.5 m away
  EXPECT_TRUE(has_flight_clearance(obstacles, {12.5, 5}, 2.0));   // 2.5 m away
}

}  // namespace
}  // namespace aloft
