// The scripted pilot: a hand-written policy with no belief, flown against the Simulator for the
// demo (`aloft-sim --scripted-demo FILE`) and as a baseline. Pure functions of a Scenario; the
// episode is deterministic (the scenario's seed drives the simulator). Any thread, one call each.
//
// The policy, at dt = 0.05 s, with a new command every tick:
//  - For each observation target in turn (nearest prior mean first): fly to a free point near its
//    estimate (its latest detection in the last 5 s, else its prior mean), camera toward the
//    estimate when within camera range, else ahead. When it is detected within 0.6 Cl_R, hover and
//    classify, camera on the detection; back to flying if it slips beyond 0.8 Cl_R or out of
//    sight for 2 s. On arrival without a detection, sweep the camera round for 15 s. A target is
//    given up after 20 s of classifying or 90 s in all.
//  - Then, or as soon as the time left barely covers the trip, fly to the finish area of best
//    reward less the trip's time cost, and finish there.
// Routes are free straight segments (at least kClearance_m from every no_fly obstacle): direct,
// or through one or two points of a 10 m grid; dangers are ignored.
#pragma once

#include <ostream>

#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario.hpp"

namespace aloft {

struct EpisodeSummary {
  Score score;
  double sim_time_s = 0.0;
  int refused_commands = 0;
  int classified = 0;
  bool finished = false;
};

struct ScriptedPilotOptions {
  double dt_s = 0.05;
  double clearance_m = 1.0;  // kept from no_fly obstacles by every planned segment
};

// Runs one whole episode (until finish or duration). Throws what Simulator's constructor throws.
EpisodeSummary run_scripted_episode(const Scenario& scenario,
                                    const ScriptedPilotOptions& options = {});

// One JSON line: {"value": …, "time_cost": …, "danger_cost": …, "classification_reward": …,
// "finish_reward": …, "sim_time_s": …, "refused_commands": …, "classified": …, "finished": …}
void write_summary_json(const EpisodeSummary& summary, std::ostream& out);

}  // namespace aloft
