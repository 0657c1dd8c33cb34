// The messages of aloft-attack: what a hostile publisher on an aloft bus sends, built from what it
// has heard (the mission aloft-sim announces, the vehicle's latest state). Pure: no LCM, no clock
// (times come in), every random draw from the engine passed in. docs/reliability.md describes
// each attack and what it did to a mission before and after the defences.
#pragma once

#include "aloft/classification_t.hpp"
#include "aloft/command_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace aloft::attack {

enum class Attack {
  finished_state,        // one vehicle state saying FINISHED at t = 0: aloftd stops commanding
  command_flood,         // valid hover commands at a high rate: the vehicle obeys them
  spoof_classification,  // "classified" for every target: aloftd gives up on them
  mission_churn,         // the mission again under a new name each time: reinstalled each time
  big_mission,           // a mission of N MiB of empty obstacles: memory amplification
  many_obstacles,        // the mission with N obstacles: over the bounds, or a long context build
  largest_mission,       // the largest mission the bounds admit: the longest context build
  replay,                // the vehicle's own states, captured and published again later
  garbage,               // random bytes and mutated copies of heard messages on every channel
};

// The names of the command line, in enum order.
const std::vector<std::string>& attack_names();
std::optional<Attack> attack_from_name(const std::string& name);

// One message to publish, already encoded.
struct Outgoing {
  std::string channel;
  std::vector<std::uint8_t> bytes;
};

vehicle_state_t finished_at_start(const vehicle_state_t& latest, std::int64_t utime);
command_t hover_command(const vehicle_state_t& latest, std::int64_t sequence, std::int64_t utime);
// One per target agent of the mission, at the vehicle's time.
std::vector<classification_t> classify_every_target(const mission_t& mission,
                                                    const vehicle_state_t& latest,
                                                    std::int64_t utime);
mission_t renamed(const mission_t& mission, std::int64_t serial, std::int64_t utime);
// A mission whose encoding is about size_bytes, all of it obstacles without vertices (6 bytes on
// the wire each, many times that decoded).
mission_t padded_mission(const mission_t& mission, std::int64_t size_bytes, std::int64_t utime);
// The mission with 2 m triangles added until it has `count` obstacles in all, on a grid over its
// world, away (clearance_m) from the vehicle's start, the agents' priors and the finish areas, so
// that it stays a valid mission.
mission_t with_many_obstacles(const mission_t& mission, const vehicle_state_t& start, int count,
                              double clearance_m, std::int64_t utime);
// Random bytes (length uniform in [0, max_size]) or, half the time, a heard message with a few
// bytes changed.
std::vector<std::uint8_t> garbage(const std::vector<std::vector<std::uint8_t>>& heard,
                                  std::size_t max_size, std::mt19937_64& engine);

}  // namespace aloft::attack
