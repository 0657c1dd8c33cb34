#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "aloft/core/random.hpp"
#include "aloft/execution/camera_pointing.hpp"
#include "aloft/world/camera.hpp"

namespace aloft {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
const Vec2 kVehicle{100.0, 100.0};

double degrees(double rad) { return rad / kDeg; }

// Vehicle at (100, 100) with the default camera (docs/model.md §1: 60 m, 90°); agents added by
// the tests.
struct World {
  Mission mission;
  BeliefSnapshot belief;
  std::vector<bool> classified;
  SightBlockers blockers;

  int add(AgentKind kind, std::vector<Vec2> points, std::vector<double> weights = {}) {
    AgentSpec spec;
    spec.kind = kind;
    spec.id.assign(1, kind == AgentKind::danger ? 'd' : 't');
    spec.id += std::to_string(mission.agents.size());
    mission.agents.push_back(spec);
    AgentBelief agent;
    agent.id = spec.id;
    agent.kind = kind;
    agent.particles.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      agent.particles.x[i] = points[i].x();
      agent.particles.y[i] = points[i].y();
      agent.particles.vx[i] = agent.particles.vy[i] = 0.0;
      agent.particles.weight[i] = weights.empty() ? 1.0 / points.size() : weights[i];
    }
    belief.agents.push_back(agent);
    classified.push_back(false);
    return static_cast<int>(mission.agents.size()) - 1;
  }

  CameraChoice choose() const {
    return choose_camera_heading(kVehicle, belief, mission, classified, blockers);
  }
  std::vector<double> relevance() const {
    return camera_heading_relevance(kVehicle, belief, mission, classified, blockers);
  }
};

Vec2 at(double bearing_deg, double distance_m) {
  return kVehicle + distance_m * Vec2(std::cos(bearing_deg * kDeg), std::sin(bearing_deg * kDeg));
}

std::vector<Vec2> cluster(double bearing_deg, double distance_m) {
  const Vec2 c = at(bearing_deg, distance_m);
  return {c + Vec2(-1.0, 0.0), c, c + Vec2(1.0, 0.0), c + Vec2(0.0, -1.0), c + Vec2(0.0, 1.0)};
}

// 10 % at C_R: amplitude · 10^(−d / R).
double expected(double amplitude, double distance_m, double radius_m) {
  return amplitude * std::pow(10.0, -distance_m / radius_m);
}

TEST(CameraPointing, DangerClusterAtNinetyDegreesIsLookedAtStraight) {
  World w;
  w.add(AgentKind::danger, cluster(90.0, 30.0));
  const CameraChoice c = w.choose();
  // The cluster is inside the footprints of candidates 50°…130°; centring picks 90°, not 50°.
  EXPECT_EQ(c.index, 9);
  EXPECT_NEAR(degrees(c.heading_rad), 90.0, 1e-12);
  // Particles are within 1 m of 30 m: relevance within 5·ln10/40·1 m ≈ 0.29 relative of the
  // centre's; the symmetric spread cancels to first order, 1e-3 is ample.
  EXPECT_NEAR(c.relevance, expected(5.0, 30.0, 40.0), 1e-3);
}

TEST(CameraPointing, LargerRelevanceWinsBetweenDangerAndTarget) {
  World w;
  w.add(AgentKind::danger, {at(0.0, 30.0)});    // 5 · 10^(−0.75) = 0.889
  w.add(AgentKind::target, {at(180.0, 20.0)});  // 50 · 10^(−0.4) = 19.9
  EXPECT_EQ(w.choose().index, 18);
  std::vector<double> r = w.relevance();
  // Single particles: the sums are a single exp each, within rounding of the formula.
  EXPECT_NEAR(r[0], expected(5.0, 30.0, 40.0), 1e-12);
  EXPECT_NEAR(r[18], expected(50.0, 20.0, 50.0), 1e-12);
  EXPECT_EQ(r[9], 0.0);  // 90° sees neither (both 90° off its axis, outside ±45°)

  w.mission.agents[0].c_max_per_s = 100.0;  // 17.8
  w.mission.agents[1].reward = 10.0;        // 3.98
  EXPECT_EQ(w.choose().index, 0);
}

TEST(CameraPointing, FollowedTargetCountsWithItsMagnitude) {
  World w;
  w.add(AgentKind::danger, {at(270.0, 30.0)});
  w.mission.agents[0].c_max_per_s = -5.0;
  const CameraChoice c = w.choose();
  EXPECT_EQ(c.index, 27);
  EXPECT_NEAR(c.relevance, expected(5.0, 30.0, 40.0), 1e-12);
}

TEST(CameraPointing, ClusterBehindABuildingIsIgnored) {
  World w;
  w.add(AgentKind::danger, cluster(90.0, 40.0));   // north, 5·10^(−1) = 0.5
  w.add(AgentKind::danger, cluster(270.0, 50.0));  // south, weaker: 5·10^(−1.25) = 0.28
  EXPECT_EQ(w.choose().index, 9);
  // A wall across the north between 110 and 120 m.
  w.blockers =
      SightBlockers({Polygon({{80.0, 110.0}, {120.0, 110.0}, {120.0, 120.0}, {80.0, 120.0}})});
  const CameraChoice c = w.choose();
  EXPECT_EQ(c.index, 27);
  EXPECT_EQ(w.relevance()[9], 0.0);
}

TEST(CameraPointing, ClassifiedTargetIsIgnored) {
  World w;
  w.add(AgentKind::danger, {at(0.0, 30.0)});
  w.add(AgentKind::target, {at(180.0, 20.0)});
  w.classified[1] = true;
  EXPECT_EQ(w.choose().index, 0);
  EXPECT_EQ(w.relevance()[18], 0.0);
}

TEST(CameraPointing, ParticlesBeyondRangeAreIgnoredAndTheRangeIsClosed) {
  World w;
  w.add(AgentKind::danger, {at(90.0, 60.5)});
  w.mission.agents[0].c_max_per_s = 1000.0;
  w.add(AgentKind::danger, {at(270.0, 30.0)});
  EXPECT_EQ(w.choose().index, 27);
  // Exactly at V_max is in view (closed footprint): (100, 160) is 60 m away exactly.
  w.belief.agents[0].particles.x[0] = 100.0;
  w.belief.agents[0].particles.y[0] = 160.0;
  EXPECT_EQ(w.choose().index, 9);
}

TEST(CameraPointing, FootprintEdgesMatchTheCamera) {
  // Particles at bearings on multiples of 5° (so exactly on candidates' ±45° edges up to
  // rounding) and at random: every candidate's sum must be what Camera::visible decides.
  World w;
  std::vector<Vec2> points;
  for (int b = 0; b < 72; ++b) points.push_back(at(5.0 * b, 10.0 + 0.5 * b));
  Rng rng(11);
  for (int i = 0; i < 300; ++i)
    points.push_back(kVehicle + Vec2(rng.uniform(-70, 70), rng.uniform(-70, 70)));
  points.push_back(kVehicle);  // the camera's own position is in view of every candidate
  w.add(AgentKind::danger, points);
  w.blockers =
      SightBlockers({Polygon({{120.0, 90.0}, {130.0, 90.0}, {130.0, 110.0}, {120.0, 110.0}})});
  const std::vector<double> r = w.relevance();
  const ParticleSet& p = w.belief.agents[0].particles;
  const double a = std::numbers::ln10 / 40.0;
  for (int k = 0; k < 36; ++k) {
    const Camera camera(kVehicle, candidate_heading_rad(k, 36), w.mission.vehicle.camera_fov_rad,
                        w.mission.vehicle.camera_range_m);
    double sum = 0.0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec2 q(p.x[j], p.y[j]);
      if (camera.visible(q, w.blockers))
        sum += p.weight[j] * 5.0 * std::exp(-a * (q - kVehicle).norm());
    }
    // The same terms summed in the same order: equal up to nothing; 1e-12 guards the compiler.
    EXPECT_NEAR(r[static_cast<std::size_t>(k)], sum, 1e-12) << "candidate " << k;
  }
}

TEST(CameraPointing, ExactTiesGoToTheLowestIndex) {
  World w;
  w.add(AgentKind::danger, {at(90.0, 30.0)});
  w.add(AgentKind::danger, {at(270.0, 30.0)});
  EXPECT_EQ(w.choose().index, 9);
  World nothing;
  nothing.add(AgentKind::danger, {at(0.0, 100.0)});  // out of range: all zero
  EXPECT_EQ(nothing.choose().index, 0);
  EXPECT_EQ(nothing.choose().relevance, 0.0);
}

TEST(CameraPointing, TargetHeadingIgnoresOthersAndFallsBackToTheMean) {
  World w;
  w.add(AgentKind::danger, {at(0.0, 10.0)});
  w.mission.agents[0].c_max_per_s = 1000.0;
  const int t = w.add(AgentKind::target, cluster(120.0, 30.0));
  CameraChoice c = target_camera_heading(kVehicle, w.belief, w.mission, t, w.blockers, 0.0);
  EXPECT_EQ(c.index, 12);
  // Out of range: the bearing of the weighted mean, exactly 100° (a single particle).
  w.belief.agents[1].particles.resize(1);
  const Vec2 far = at(100.0, 90.0);
  w.belief.agents[1].particles.x[0] = far.x();
  w.belief.agents[1].particles.y[0] = far.y();
  w.belief.agents[1].particles.weight[0] = 1.0;
  c = target_camera_heading(kVehicle, w.belief, w.mission, t, w.blockers, 0.0);
  EXPECT_EQ(c.index, -1);
  EXPECT_NEAR(degrees(c.heading_rad), 100.0, 1e-9);
}

TEST(CameraPointing, BadInputIsRefusedByName) {
  World w;
  w.add(AgentKind::danger, {at(0.0, 10.0)});
  BeliefSnapshot empty;
  EXPECT_THROW(choose_camera_heading(kVehicle, empty, w.mission, {}, w.blockers),
               std::invalid_argument);
  EXPECT_THROW(choose_camera_heading(kVehicle, w.belief, w.mission, {true, false}, w.blockers),
               std::invalid_argument);
  EXPECT_THROW(choose_camera_heading(Vec2(NAN, 0.0), w.belief, w.mission, {}, w.blockers),
               std::invalid_argument);
  w.mission.agents[0].cost_radius_m = 0.0;
  try {
    w.choose();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'d0'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aloft
