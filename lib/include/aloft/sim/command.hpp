// Command: what the autonomy asks of the vehicle (the in-process twin of ALOFT_COMMAND). Plain
// data, owned by value by whoever sends it; the Simulator reads it in `step` and keeps a copy of
// the one it is flying.
//
// A command is identified by its sequence id: the Simulator acts on a command once, when its id
// differs from the last one it saw; passing the same id again changes nothing (the accepted
// command goes on). So an executor that re-points the camera or re-plans sends a new id, with the
// waypoints that remain from the vehicle's current position.
#pragma once

#include <cstdint>
#include <vector>

#include "aloft/geometry/vec2.hpp"

namespace aloft {

enum class Action : std::uint8_t {
  fly,       // fly the waypoints, then hover at the last one
  hover,     // stay where the vehicle is; waypoints are ignored
  classify,  // fly the waypoints (usually none) while classifying `target`
  finish,    // fly the waypoints; finish as soon as the vehicle is inside a finish area
};

struct Command {
  std::uint64_t sequence = 0;
  Action action = Action::hover;
  std::vector<Vec2> waypoints;      // flown in order from the vehicle's current position
  double camera_heading_rad = 0.0;  // counter-clockwise from +x
  int target = -1;  // classify: the index of an observation target in mission.agents
};

}  // namespace aloft
