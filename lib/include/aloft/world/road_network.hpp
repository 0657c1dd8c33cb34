// RoadNetwork: an undirected graph of named nodes joined by straight links (docs/model.md §1).
// Immutable after construction; shared read-only by the simulator, the filters and the planner.
#pragma once

#include "aloft/geometry/vec2.hpp"

#include <string>
#include <vector>

namespace aloft {

struct RoadLink {
  int from = 0;  // node indices
  int to = 0;
  double length_m = 0.0;
};

class RoadNetwork {
 public:
  RoadNetwork() = default;
  // Links are pairs of node indices; lengths and adjacency are derived here. Throws
  // std::invalid_argument when names and positions differ in number or a link names no node
  // (the scenario loader reports such files with their lines before they get here).
  RoadNetwork(std::vector<std::string> node_names, std::vector<Vec2> node_positions,
              std::vector<std::pair<int, int>> links);

  bool empty() const { return links_.empty(); }
  std::size_t node_count() const { return positions_.size(); }
  std::size_t link_count() const { return links_.size(); }
  const std::string& node_name(int node) const { return names_[node]; }
  const Vec2& node_position(int node) const { return positions_[node]; }
  const RoadLink& link(int index) const { return links_[index]; }
  const std::vector<RoadLink>& links() const { return links_; }
  // Indices of the links that meet at `node`.
  const std::vector<int>& links_at(int node) const { return links_at_[node]; }

  // The point at distance_m from the link's `from` node.
  Vec2 point_on_link(int link, double distance_m) const;

  struct Projection {
    int link = -1;
    double distance_m = 0.0;  // along the link from its `from` node
    Vec2 point{0.0, 0.0};
    double offset_m = 0.0;  // distance from the projected point to the original one
  };
  // The nearest point of the network to p. Requires a non-empty network; always names one of its
  // links, even for a p too far for the distances to be told apart, or a non-finite p.
  Projection project(const Vec2& p) const;

 private:
  std::vector<std::string> names_;
  std::vector<Vec2> positions_;
  std::vector<RoadLink> links_;
  std::vector<std::vector<int>> links_at_;
};

}  // namespace aloft
