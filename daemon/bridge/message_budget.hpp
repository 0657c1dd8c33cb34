// The most bytes each LCM message type aloft receives may take on the wire, and a check of an
// ALOFT_MISSION's counts read straight off its bytes: both run before anything is decoded, so a
// hostile message costs a comparison, not an allocation. A budget is the encoded size of the
// largest message the count limits let through (kMax* of mission_message.hpp and
// command_message.hpp, every name at kMaxNameLength); derived here, never written as a number.
// Decoding a message within its budget costs at most a small factor of its size in memory
// (daemon/README.md, "Refused input", gives the factor measured). Pure; any thread.
#pragma once

#include "bridge/command_message.hpp"
#include "bridge/mission_message.hpp"

#include <cstddef>
#include <string>

namespace aloft::bridge::wire {

// Sizes on the LCM wire (lcm_coretypes.h): a fingerprint, a count, a string of n characters.
inline constexpr std::size_t kFingerprint = 8;
inline constexpr std::size_t kInt32 = 4;
inline constexpr std::size_t kInt64 = 8;
inline constexpr std::size_t kDouble = 8;
inline constexpr std::size_t kByte = 1;  // int8_t, boolean
constexpr std::size_t string_bytes(std::size_t characters) { return kInt32 + characters + 1; }
inline constexpr std::size_t kMaxName = string_bytes(kMaxNameLength);

}  // namespace aloft::bridge::wire

namespace aloft::bridge {

// vehicle_state_t: fixed size.
inline constexpr std::size_t kVehicleStateBudget_bytes =
    wire::kFingerprint + wire::kInt64 + 6 * wire::kDouble + 2 * wire::kByte;
// detections_t: one detection per agent at most (sim_messages.cpp refuses more).
inline constexpr std::size_t kDetectionsBudget_bytes =
    wire::kFingerprint + wire::kInt64 + 6 * wire::kDouble + wire::kInt32 +
    static_cast<std::size_t>(kMaxAgents) * (wire::kMaxName + 2 * wire::kDouble);
// classification_t: one id.
inline constexpr std::size_t kClassificationBudget_bytes =
    wire::kFingerprint + wire::kInt64 + wire::kMaxName + wire::kDouble;
// command_t: the longest waypoint list.
inline constexpr std::size_t kCommandBudget_bytes =
    wire::kFingerprint + 2 * wire::kInt64 + wire::kByte + wire::kInt32 +
    static_cast<std::size_t>(kMaxWaypoints) * 2 * wire::kDouble + wire::kDouble + wire::kMaxName;
// mission_t: every array at its limit, kMaxVertices vertices over all obstacles.
inline constexpr std::size_t kMissionHeader_bytes =
    wire::kFingerprint + wire::kInt64 + wire::kInt32 + wire::kMaxName +
    (1 + 4 + 5 + 1 + 6) * wire::kDouble;  // duration, bounds, vehicle, time cost, sensor
inline constexpr std::size_t kMissionBudget_bytes =
    kMissionHeader_bytes + wire::kInt32 +
    static_cast<std::size_t>(kMaxObstacles) * (wire::kInt32 + 2 * wire::kByte) +
    static_cast<std::size_t>(kMaxVertices) * 2 * wire::kDouble + wire::kInt32 +
    static_cast<std::size_t>(kMaxFinishAreas) * 5 * wire::kDouble + wire::kInt32 +
    static_cast<std::size_t>(kMaxRoadNodes) * (wire::kMaxName + 2 * wire::kDouble) + wire::kInt32 +
    static_cast<std::size_t>(kMaxRoadLinks) * 2 * wire::kInt32 + wire::kInt32 +
    static_cast<std::size_t>(kMaxAgents) * (wire::kMaxName + 2 * wire::kByte + 10 * wire::kDouble);

// "<what> of <size> bytes exceeds its budget of <budget> bytes", or empty when within.
std::string over_budget(std::size_t size_bytes, std::size_t budget_bytes);

struct CountCheck {
  std::string problem;      // empty: every count within its limit, every byte accounted for
  bool over_limit = false;  // the problem is a count or length over its limit (else: malformed)
};

// Walks an encoded mission_t without decoding it and names the first count or name length
// outside its limit (the key path as from_message names it), or a message that ends early or runs
// on. What the counts do not cover (the fingerprint, numbers, enumerations) is decode's and
// from_message's to judge.
CountCheck check_mission_counts(const void* data, std::size_t size_bytes);

}  // namespace aloft::bridge
