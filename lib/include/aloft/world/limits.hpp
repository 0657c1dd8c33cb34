// The physical and count bounds of a mission (docs/limits.md): one table, applied by
// validate_mission and validate_scenario, and so by every way a mission arrives (a scenario file
// through the YAML loader, ALOFT_MISSION through the bridge, a scenario built in code). A value
// outside its bound is refused with a message naming the field and the bound, e.g.
// "agents[2].prior.sigma: 1e+300 is outside (0, 100000]".
//
// Why bounds beyond "finite and positive": a finite but absurd value (1e300 m, a 1e12 m world)
// passes every finiteness check and then overflows a distance, or makes a loop run for ever. The
// physical bounds are far beyond any mission of this domain (a small UAV over a few kilometres);
// the count bounds are what keeps building a mission's planning context, estimator and executor
// within half the watchdog's interval (measured by aloft-microbench's BM_LargestMission*,
// docs/limits.md). Plain constants; any thread.
#pragma once

#include "aloft/world/scenario.hpp"

#include <cstddef>

namespace aloft::limits {

// ---- the world ----
inline constexpr double kMaxCoordinate_m = 1e6;    // |x|, |y| of every point of a mission
inline constexpr double kMaxWorldSpan_m = 1e5;     // the world's width and height: 100 km
inline constexpr double kMaxDuration_s = 86400.0;  // a day

// ---- the vehicle and the sensor ----
inline constexpr double kMaxSpeed_mps = 100.0;  // the vehicle's and every agent's
inline constexpr double kMaxCameraRange_m = 1e4;
inline constexpr double kMaxSensorRate_hz = 1000.0;
inline constexpr double kMaxAlpha_per_m = 1e3;     // the sensor's α
inline constexpr double kMaxTimeCost_per_s = 1e6;  // c_t

// ---- agents ----
inline constexpr double kMaxAccelSigma_mps2 = 100.0;     // σ_a
inline constexpr double kMaxRate_per_s = 1e6;            // |C_max|, λ_max
inline constexpr double kMaxReward = 1e6;                // R_cl, R_fa
inline constexpr double kMaxRadius_m = kMaxWorldSpan_m;  // C_R, Cl_R
inline constexpr double kMaxSigma_m = kMaxWorldSpan_m;   // a prior's σ

// ---- counts ----
inline constexpr std::size_t kMaxObstacles = 64;
inline constexpr std::size_t kMaxPolygonVertices = 200;
inline constexpr std::size_t kMaxTotalVertices = 600;  // over all obstacles
inline constexpr std::size_t kMaxFinishAreas = 100;
inline constexpr std::size_t kMaxRoadNodes = 1000;
inline constexpr std::size_t kMaxRoadLinks = 2000;
inline constexpr std::size_t kMaxAgents = 64;
inline constexpr std::size_t kMaxNameLength = 256;  // the mission's name, agent ids, road nodes

// A mission at every count bound at once: kMaxObstacles obstacles sharing kMaxTotalVertices
// vertices (one of kMaxPolygonVertices), shaped as sharp stars (the most roadmap nodes for their
// vertices) and spread over a kMaxWorldSpan_m / 10 world so that most of the roadmap's node pairs
// must be checked; kMaxAgents agents, half on roads of kMaxRoadNodes nodes and kMaxRoadLinks
// links; kMaxFinishAreas finish areas; the longest name. It passes validate_mission: it is what
// aloft-microbench's BM_LargestMission* measure and what world_limits_test proves is accepted, so
// the bound that is measured is the bound that is enforced. Deterministic (no random draws).
Mission largest_valid_mission();

}  // namespace aloft::limits
