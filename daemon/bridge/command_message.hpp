// ALOFT_COMMAND both ways: aloftd's executor encodes its Command (the target named by its mission
// id), and aloft-sim decodes what arrives into the Command its Simulator steps with — refusing,
// naming the field, an unknown action, an absurd or non-finite waypoint list, a waypoint outside
// the world, a non-finite heading, or a classify of something that is no observation target.
// Whether the vehicle can fly it (no-fly zones) is the Simulator's to judge, and it counts its
// refusals. Pure functions of their arguments (the Mission is borrowed); any thread.
#pragma once

#include "aloft/command_t.hpp"
#include "aloft/sim/command.hpp"
#include "aloft/world/scenario.hpp"
#include "bridge/decoded.hpp"

#include <cstdint>

namespace aloft::bridge {

inline constexpr int kMaxWaypoints = 10000;

command_t to_message(const Command& command, const Mission& mission, std::int64_t utime);
Decoded<Command> from_message(const command_t& message, const Mission& mission);

}  // namespace aloft::bridge
