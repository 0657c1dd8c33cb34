// Problem: the small discrete planning problem of docs/model.md §6 generated from a belief — the
// problem's nodes (node 0 is the agent's position, the others the selected points) and the
// collision-free paths between them that survive the triple pruning. A plain value produced once
// per replan by `generate_problem` and then read by the forward search; any thread may read it.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/path_planner.hpp"

#include <functional>
#include <optional>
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
  // Directed paths planned before pruning (two per pair that has a path), and those removed by
  // the triple rule (for reports and pictures): edges.size() == planned_paths − pruned_paths.
  int planned_paths = 0;
  int pruned_paths = 0;
};

class PathPlanner;

// PruneRule (how the triple rule of §5.2 is read) is in planning/parameters.hpp.

// The triple rule on a matrix of planned lengths: lengths_m[a][b] is the length of the path a→b,
// +infinity when there is none (the diagonal is ignored). Returns removed[a][c], true for each
// path a→c the rule removes. All lengths are the ones before any removal, so the result does not
// depend on the order of the triples. O(n³) for n nodes. Throws std::invalid_argument for a
// matrix that is not square, a negative or NaN length, or a negative or non-finite α.
std::vector<std::vector<bool>> prune_paths(const std::vector<std::vector<double>>& lengths_m,
                                           double prune_alpha,
                                           PruneRule rule = PruneRule::shorter_detours);

// Plans a path from a to b, or nothing when there is none.
using PathFunction = std::function<std::optional<Path>(const Vec2& a, const Vec2& b)>;

// Plans a path between every ordered pair of distinct nodes (paths are symmetric, so each pair is
// planned once, a→b, and reversed for b→a), drops pairs without a path, then removes the paths
// `prune_paths` names. Edges are listed by (from, to) in increasing order. Throws
// std::invalid_argument for no nodes, a non-finite node or α, or a path whose length is negative
// or not finite.
Problem generate_problem(const std::vector<Vec2>& nodes, const PathFunction& plan,
                         double prune_alpha, PruneRule rule = PruneRule::shorter_detours);

// The planner's form, with the PathPlanner's paths. Inline, so that code using only the form above
// does not need the path planner linked in.
inline Problem generate_problem(const std::vector<Vec2>& nodes, const PathPlanner& planner,
                                double prune_alpha, PruneRule rule = PruneRule::shorter_detours) {
  return generate_problem(
      nodes, [&planner](const Vec2& a, const Vec2& b) { return planner.plan(a, b); }, prune_alpha,
      rule);
}

}  // namespace aloft
