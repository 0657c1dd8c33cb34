// Problem: the small discrete planning problem of MODEL.md §6 generated from a belief — the
// problem's nodes (node 0 is the agent's position, the others the selected points) and the
// collision-free paths between them that survive the triple pruning. A plain value produced once
// per replan by `generate_problem` and then read by the forward search; any thread may read it.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/path_planner.hpp"

#include <vector>

namespace aloft {

struct ProblemEdge {
  int from = 0;
  int to = 0;
  Path path;  // from node `from` to node `to`
};

struct Problem {
  std::vector<Vec2> nodes;         // nodes[0]: the agent's position
  std::vector<ProblemEdge> edges;  // directed; both directions appear when both survive
  // Indices into `edges` of the edges leaving each node.
  std::vector<std::vector<int>> edges_from;
  // Paths planned before pruning, and removed by the triple rule (for reports and pictures).
  int planned_paths = 0;
  int pruned_paths = 0;
};

class PathPlanner;

// Plans a path between every ordered pair of distinct nodes (paths are symmetric, so each pair is
// planned once), drops pairs without a path, then applies §5.2's triple rule: for distinct
// (a, b, c), when l_ab + l_bc < prune_alpha · l_ac the direct path a→c is removed. Lengths are
// those planned before any removal, so the result does not depend on the order of the triples.
Problem generate_problem(const std::vector<Vec2>& nodes, const PathPlanner& planner,
                         double prune_alpha);

}  // namespace aloft
