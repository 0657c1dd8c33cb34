#include "aloft/world/road_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace aloft {

RoadNetwork::RoadNetwork(std::vector<std::string> node_names, std::vector<Vec2> node_positions,
                         std::vector<std::pair<int, int>> links)
    : names_(std::move(node_names)),
      positions_(std::move(node_positions)),
      links_at_(positions_.size()) {
  if (names_.size() != positions_.size()) {
    throw std::invalid_argument("RoadNetwork: " + std::to_string(names_.size()) +
                                " node names for " + std::to_string(positions_.size()) +
                                " node positions");
  }
  const int node_count = static_cast<int>(positions_.size());
  links_.reserve(links.size());
  for (const auto& [from, to] : links) {
    if (from < 0 || from >= node_count || to < 0 || to >= node_count) {
      throw std::invalid_argument("RoadNetwork: link " + std::to_string(links_.size()) +
                                  " joins node " + std::to_string(from) + " to node " +
                                  std::to_string(to) + ", but there are " +
                                  std::to_string(node_count) + " nodes");
    }
    const int index = static_cast<int>(links_.size());
    links_.push_back({from, to, (positions_[to] - positions_[from]).norm()});
    links_at_[from].push_back(index);
    if (to != from) links_at_[to].push_back(index);
  }
}

Vec2 RoadNetwork::point_on_link(int link, double distance_m) const {
  const RoadLink& l = links_[link];
  if (l.length_m <= 0.0) return positions_[l.from];
  const double t = std::clamp(distance_m / l.length_m, 0.0, 1.0);
  return positions_[l.from] + t * (positions_[l.to] - positions_[l.from]);
}

RoadNetwork::Projection RoadNetwork::project(const Vec2& p) const {
  Projection best;
  best.offset_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    const RoadLink& l = links_[i];
    const Vec2& a = positions_[l.from];
    const Vec2 ab = positions_[l.to] - a;
    const double length_sq = ab.squaredNorm();
    // Written so that a NaN lands on the link's start (std::clamp passes a NaN through).
    const double along = length_sq > 0.0 ? (p - a).dot(ab) / length_sq : 0.0;
    const double t = along > 0.0 ? std::min(along, 1.0) : 0.0;
    const Vec2 point = a + t * ab;
    // A point 1e155 m away overflows norm() to infinity on every link: stableNorm() then tells
    // them apart. The first link is taken when no offset compares (a NaN point), so a link is
    // always found.
    double offset = (point - p).norm();
    if (!std::isfinite(offset)) offset = (point - p).stableNorm();
    if (best.link < 0 || offset < best.offset_m) best = {i, t * l.length_m, point, offset};
  }
  return best;
}

}  // namespace aloft
