#include "aloft/planning/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

constexpr double kNoPath = std::numeric_limits<double>::infinity();

void check_lengths(const std::vector<std::vector<double>>& lengths_m, double prune_alpha) {
  if (!(prune_alpha >= 0.0) || !std::isfinite(prune_alpha)) {
    throw std::invalid_argument("prune_paths: prune_alpha = " + std::to_string(prune_alpha) +
                                " must be finite and not negative");
  }
  const std::size_t n = lengths_m.size();
  for (std::size_t a = 0; a < n; ++a) {
    if (lengths_m[a].size() != n) {
      throw std::invalid_argument("prune_paths: row " + std::to_string(a) + " has " +
                                  std::to_string(lengths_m[a].size()) + " lengths, not " +
                                  std::to_string(n));
    }
    for (std::size_t b = 0; b < n; ++b) {
      if (a != b && !(lengths_m[a][b] >= 0.0)) {
        throw std::invalid_argument("prune_paths: length " + std::to_string(a) + "→" +
                                    std::to_string(b) + " = " + std::to_string(lengths_m[a][b]) +
                                    " is negative or NaN");
      }
    }
  }
}

// Whether some third node b makes the path a→c redundant under `rule`.
bool has_detour(const std::vector<std::vector<double>>& lengths_m, std::size_t a, std::size_t c,
                double prune_alpha, PruneRule rule) {
  const double direct = lengths_m[a][c];
  for (std::size_t b = 0; b < lengths_m.size(); ++b) {
    if (b == a || b == c) continue;
    const double first = lengths_m[a][b], second = lengths_m[b][c];
    if (first == kNoPath || second == kNoPath) continue;
    if (rule == PruneRule::shorter_detours && !(first < direct && second < direct)) continue;
    if (first + second < prune_alpha * direct) return true;
  }
  return false;
}

Path reversed(const Path& path) {
  Path back{{path.waypoints.rbegin(), path.waypoints.rend()}, path.length_m};
  return back;
}

void check_nodes(const std::vector<Vec2>& nodes) {
  if (nodes.empty()) {
    throw std::invalid_argument("generate_problem: no nodes (node 0 must be the agent)");
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!std::isfinite(nodes[i].x()) || !std::isfinite(nodes[i].y())) {
      throw std::invalid_argument("generate_problem: node " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace

std::vector<std::vector<bool>> prune_paths(const std::vector<std::vector<double>>& lengths_m,
                                           double prune_alpha, PruneRule rule) {
  check_lengths(lengths_m, prune_alpha);
  const std::size_t n = lengths_m.size();
  std::vector<std::vector<bool>> removed(n, std::vector<bool>(n, false));
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t c = 0; c < n; ++c) {
      if (a != c && lengths_m[a][c] != kNoPath) {
        removed[a][c] = has_detour(lengths_m, a, c, prune_alpha, rule);
      }
    }
  }
  return removed;
}

Problem generate_problem(const std::vector<Vec2>& nodes, const PathFunction& plan,
                         double prune_alpha, PruneRule rule) {
  check_nodes(nodes);
  const std::size_t n = nodes.size();
  // paths[a][b] for a < b; b→a is its reverse.
  std::vector<std::vector<std::optional<Path>>> paths(n, std::vector<std::optional<Path>>(n));
  std::vector<std::vector<double>> lengths_m(n, std::vector<double>(n, kNoPath));
  Problem problem;
  problem.nodes = nodes;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      paths[a][b] = plan(nodes[a], nodes[b]);
      if (!paths[a][b]) continue;
      const double length_m = paths[a][b]->length_m;
      if (!(length_m >= 0.0) || !std::isfinite(length_m)) {
        throw std::invalid_argument("generate_problem: the path from node " + std::to_string(a) +
                                    " to node " + std::to_string(b) + " has length " +
                                    std::to_string(length_m));
      }
      lengths_m[a][b] = lengths_m[b][a] = length_m;
      problem.planned_paths += 2;
    }
  }
  const std::vector<std::vector<bool>> removed = prune_paths(lengths_m, prune_alpha, rule);
  problem.edges_from.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t c = 0; c < n; ++c) {
      if (a == c || lengths_m[a][c] == kNoPath) continue;
      if (removed[a][c]) {
        ++problem.pruned_paths;
        continue;
      }
      const Path& forward = a < c ? *paths[a][c] : *paths[c][a];
      problem.edges_from[a].push_back(static_cast<int>(problem.edges.size()));
      problem.edges.push_back(
          {static_cast<int>(a), static_cast<int>(c), a < c ? forward : reversed(forward)});
    }
  }
  return problem;
}

}  // namespace aloft
