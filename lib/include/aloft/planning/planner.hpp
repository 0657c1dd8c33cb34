// The planner's one full replan (docs/model.md §5–7, paper §5–6): from a belief snapshot to a Plan
// — subsample N_pps particles per agent, select N_pg points, generate the problem (the agent's
// position and the points, paths between them, pruned), subsample N_pfs particles per agent, and
// search it under the deadline. A pure function: it reads the PlanningContext and the snapshot,
// draws only from the Rng it is given and owns nothing after it returns. Any thread (the daemon's
// planner thread, the bench's loop), each call with its own Rng.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/planning/forward_search.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/planning/planning_context.hpp"

namespace aloft {

// The search's view of a context, its heuristic bound to expected_point_utility. Borrows the
// context, which must outlive the result.
SearchModel search_model(const PlanningContext& context);

// One replan with the agent at `agent_position` at mission time `time_s`. Point selection and
// problem generation run to completion (they are a small, bounded part of a replan); the search
// is anytime under `deadline` (see forward_search.hpp; `deepening` as there). Point selection and
// the search draw from two streams split from `rng`, so the search's draws do not depend on how
// many the selection made. figures.utility_evaluations counts point selection's and the search
// heuristic's together (§7.1's first counted operation); figures.time_used_s is the whole
// replan's by the deadline's clock. deliberation_delay_s goes to SearchOptions: the driver's
// estimate of how long this replan will keep the agent hovering (the episode runner passes the
// last plan's charged time when PlannerParameters::anticipate_deliberation asks for it); 0, the
// default, plans for the moment the replan began, as the paper does.
// A finished episode, or one with no time left, gives a Plan without an action (and a problem of
// the agent's node alone). Throws std::invalid_argument, naming what, for a snapshot or progress
// not parallel to the mission's agents, an agent with no particles, a non-finite position or time,
// n_pps or n_pfs < 1, or anything point selection, problem generation or the search refuse.
Plan replan(const PlanningContext& context, const PlannerParameters& parameters,
            const BeliefSnapshot& belief, const Vec2& agent_position, double time_s,
            const MissionProgress& progress, const Deadline& deadline, Rng& rng,
            Deepening deepening = Deepening::automatic, double deliberation_delay_s = 0.0);

}  // namespace aloft
