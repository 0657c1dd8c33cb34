#include "aloft/world/random_world.hpp"

#include "aloft/core/random.hpp"
#include "aloft/geometry/segment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace aloft {
namespace {

// Spacing choices of the family. The paper gives none; these keep worlds readable (obstacles
// apart, flight corridors open, nothing starting on top of something else).
constexpr double kObstacleGap_m = 5.0;        // between obstacles' bounding boxes
constexpr double kFinishObstacleGap_m = 3.0;  // between a finish area and obstacles' boxes
constexpr double kFinishFinishGap_m = 10.0;
constexpr double kStartFinishDistance_m = 10.0;  // no finishing without flying
constexpr double kRoadNodeClearance_m = 3.0;
constexpr double kRoadNodeSpacing_m = 20.0;
// A link this far from every no_fly obstacle is "clear".
constexpr double kRoadLinkClearance_m = 2.0;
// An extra link passes no other node closer than this.
constexpr double kRoadLinkNodeGap_m = 5.0;
constexpr double kRoadLinkMinAngle_rad = 25.0 * std::numbers::pi / 180.0;  // for extra links
constexpr int kRoadNodeSetDraws = 5;
constexpr double kAgentClearance_m = 1.0;  // truth positions keep this from no_fly obstacles
constexpr double kGeneratorCell_m = 1.0;   // reachability grid of the generator
constexpr int kMaxWorldAttempts = 200;
constexpr int kMaxDrawsPerElement = 200;

// ---------------------------------------------------------------------------------------------
// Geometry helpers.

// The largest separation of two boxes along one axis (negative when they overlap): two boxes are
// at least `gap` apart (in that axis, hence in Euclidean distance) when this is ≥ gap.
double box_separation(const Box& a, const Box& b) {
  return std::max(
      {a.min.x() - b.max.x(), b.min.x() - a.max.x(), a.min.y() - b.max.y(), b.min.y() - a.max.y()});
}

Box expanded(const Box& box, double margin_m) {
  return {box.min - Vec2(margin_m, margin_m), box.max + Vec2(margin_m, margin_m)};
}

Box segment_bounds(const Vec2& a, const Vec2& b) { return {a.cwiseMin(b), a.cwiseMax(b)}; }

bool boxes_overlap(const Box& a, const Box& b) { return box_separation(a, b) <= 0.0; }

// Distance from segment ab to polygon (0 when ab touches or enters it), computed only when it may
// be below `limit_m`; otherwise returns limit_m (enough for every caller's comparison).
double segment_polygon_distance(const Vec2& a, const Vec2& b, const Polygon& polygon,
                                double limit_m) {
  if (!boxes_overlap(expanded(segment_bounds(a, b), limit_m), polygon.bounds())) return limit_m;
  if (polygon.contains(a)) return 0.0;
  double best = limit_m;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best =
        std::min(best, distance_segment_to_segment(a, b, polygon.vertex(i), polygon.edge_end(i)));
    if (best <= 0.0) return 0.0;
  }
  return best;
}

bool segment_touches_polygon(const Vec2& a, const Vec2& b, const Polygon& polygon) {
  return segment_polygon_distance(a, b, polygon, 1.0) <= 0.0;
}

// Segments ab and cd cross at a point interior to both (sharing an end is not crossing).
bool segments_cross_properly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orientation(a, b, c);
  const double o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a);
  const double o4 = orientation(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

// ---------------------------------------------------------------------------------------------
// The reachability grid (see ReachabilityOptions in the header for why it is conservative).

class FlightGrid {
 public:
  FlightGrid(const Box& bounds, const std::vector<Obstacle>& obstacles, double cell_m,
             double clearance_m)
      : bounds_(bounds) {
    const Vec2 size = bounds.size();
    columns_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_m)));
    rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_m)));
    pitch_ = {size.x() / columns_, size.y() / rows_};  // ≤ cell_m on both axes
    open_.assign(static_cast<std::size_t>(columns_) * rows_, 1);
    for (const Obstacle& obstacle : obstacles) {
      if (obstacle.no_fly) close_cells_near(obstacle.polygon, clearance_m);
    }
    label_components();
  }

  Vec2 centre(int column, int row) const {
    return bounds_.min + Vec2((column + 0.5) * pitch_.x(), (row + 0.5) * pitch_.y());
  }
  // The component label of the open cell at (column, row), or -1 (closed or outside the grid).
  int label(int column, int row) const {
    if (column < 0 || row < 0 || column >= columns_ || row >= rows_) return -1;
    const std::vector<Run>& runs = runs_[row];
    // The last run starting at or before `column`, if it reaches it.
    auto after = std::upper_bound(runs.begin(), runs.end(), column,
                                  [](int c, const Run& run) { return c < run.first; });
    if (after == runs.begin()) return -1;
    const Run& run = *std::prev(after);
    return column <= run.last ? run.label : -1;
  }
  // The (column, row) of the cell holding p, or nothing when p is outside the bounds (or not
  // finite).
  std::optional<std::pair<int, int>> cell_of(const Vec2& p) const {
    if (!p.allFinite() || !bounds_.contains(p)) return std::nullopt;
    const auto index = [](double v, double origin, double pitch, int count) {
      return std::min(count - 1, static_cast<int>(std::floor((v - origin) / pitch)));
    };
    return std::pair{index(p.x(), bounds_.min.x(), pitch_.x(), columns_),
                     index(p.y(), bounds_.min.y(), pitch_.y(), rows_)};
  }

  // The labels of the open cells whose centre lies in the (closed) box.
  std::set<int> labels_in(const Box& box) const {
    std::set<int> found;
    const auto [c0, c1, r0, r1] = centre_range(box);
    for (int r = r0; r <= r1; ++r) {
      for (const Run& run : runs_[r]) {
        if (run.last >= c0 && run.first <= c1) found.insert(run.label);
      }
    }
    return found;
  }

 private:
  // A maximal stretch of open cells in one row; components are unions of runs, which keeps the
  // labelling proportional to the number of runs rather than of cells.
  struct Run {
    int first = 0;  // columns, inclusive
    int last = 0;
    int label = 0;
  };

  std::size_t index(int column, int row) const {
    return static_cast<std::size_t>(row) * columns_ + column;
  }

  // Columns and rows (inclusive, clipped to the grid) of the cells whose centre may lie in box.
  std::array<int, 4> centre_range(const Box& box) const {
    // Indices are computed in double and clamped before the cast, so a huge or non-finite box
    // (an invalid polygon) gives an empty or clipped range rather than an overflow.
    const auto first = [](double lo, double origin, double pitch, int count) {
      const double index = std::ceil((lo - origin) / pitch - 0.5);
      return index >= 0.0 ? static_cast<int>(std::min(index, static_cast<double>(count))) : 0;
    };
    const auto last = [](double hi, double origin, double pitch, int count) {
      const double index = std::floor((hi - origin) / pitch - 0.5);
      return index < count ? static_cast<int>(std::max(index, -1.0)) : count - 1;
    };
    const bool finite = box.min.allFinite() && box.max.allFinite();
    if (!finite) return {0, -1, 0, -1};
    return {first(box.min.x(), bounds_.min.x(), pitch_.x(), columns_),
            last(box.max.x(), bounds_.min.x(), pitch_.x(), columns_),
            first(box.min.y(), bounds_.min.y(), pitch_.y(), rows_),
            last(box.max.y(), bounds_.min.y(), pitch_.y(), rows_)};
  }

  // Closes the cells within clearance of an edge (visiting only each edge's own neighbourhood),
  // then those inside the polygon, row by row between pairs of edge crossings. Same verdict as
  // testing every nearby cell with distance_to_boundary and contains, at a fraction of the cost.
  void close_cells_near(const Polygon& polygon, double clearance_m) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2& a = polygon.vertex(i);
      const Vec2& b = polygon.edge_end(i);
      const auto [c0, c1, r0, r1] = centre_range(expanded(segment_bounds(a, b), clearance_m));
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          std::uint8_t& open = open_[index(c, r)];
          if (open && distance_point_to_segment(centre(c, r), a, b) < clearance_m) open = 0;
        }
      }
    }
    const auto [c0, c1, r0, r1] = centre_range(polygon.bounds());
    std::vector<double> crossings;
    for (int r = r0; r <= r1; ++r) {
      const double y = centre(0, r).y();
      crossings.clear();
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2& a = polygon.vertex(i);
        const Vec2& b = polygon.edge_end(i);
        if ((a.y() > y) != (b.y() > y))
          crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        const auto [first, last, unused_r0, unused_r1] =
            centre_range({{crossings[k], y}, {crossings[k + 1], y}});
        for (int c = std::max(first, c0); c <= std::min(last, c1); ++c) open_[index(c, r)] = 0;
      }
    }
  }

  // Runs of each row, joined to the runs of the row below that share a column (4-connectivity),
  // by union-find; each run then carries its component's representative as its label.
  void label_components() {
    runs_.assign(rows_, {});
    std::vector<int> parent;
    const auto root = [&parent](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (int r = 0; r < rows_; ++r) {
      for (int c = 0; c < columns_;) {
        if (!open_[index(c, r)]) {
          ++c;
          continue;
        }
        Run run{c, c, static_cast<int>(parent.size())};
        while (run.last + 1 < columns_ && open_[index(run.last + 1, r)]) ++run.last;
        parent.push_back(run.label);
        runs_[r].push_back(run);
        c = run.last + 1;
      }
      if (r == 0) continue;
      // Both rows' runs are sorted and disjoint: one sweep finds every overlapping pair.
      const std::vector<Run>& below = runs_[r - 1];
      std::size_t i = 0;
      for (const Run& run : runs_[r]) {
        while (i < below.size() && below[i].last < run.first) ++i;
        for (std::size_t j = i; j < below.size() && below[j].first <= run.last; ++j)
          parent[root(run.label)] = root(below[j].label);
      }
    }
    for (std::vector<Run>& row : runs_) {
      for (Run& run : row) run.label = root(run.label);
    }
  }

  Box bounds_;
  int columns_ = 1;
  int rows_ = 1;
  Vec2 pitch_{1.0, 1.0};
  std::vector<std::uint8_t> open_;
  std::vector<std::vector<Run>> runs_;  // per row, sorted by column
};

void check_reachability_options(const ReachabilityOptions& options) {
  if (!(std::isfinite(options.cell_m) && options.cell_m > 0.0))
    throw std::invalid_argument("reachable_finish_areas: cell_m must be finite and > 0");
  if (!(std::isfinite(options.clearance_m) && options.clearance_m > 0.5 * options.cell_m))
    throw std::invalid_argument("reachable_finish_areas: clearance_m must exceed cell_m / 2");
}

// The labels of the components the vehicle can fly into straight from `start`.
std::set<int> labels_reached_from(const FlightGrid& grid, const std::vector<Obstacle>& obstacles,
                                  const Vec2& start) {
  std::set<int> reached;
  const std::optional<std::pair<int, int>> cell = grid.cell_of(start);
  if (!cell) return reached;  // nothing leaves the bounds, so nothing enters them either
  const auto [column, row] = *cell;
  for (int r = row - 1; r <= row + 1; ++r) {
    for (int c = column - 1; c <= column + 1; ++c) {
      const int label = grid.label(c, r);
      if (label < 0 || reached.contains(label)) continue;
      const Vec2 centre = grid.centre(c, r);
      const bool straight_flight_free =
          std::none_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& obstacle) {
            return obstacle.no_fly && segment_touches_polygon(start, centre, obstacle.polygon);
          });
      if (straight_flight_free) reached.insert(label);
    }
  }
  return reached;
}

// ---------------------------------------------------------------------------------------------
// Obstacle outlines. Rectilinear ones are drawn in [0, w] × [0, h]; every outline is later turned
// and moved, so only its shape matters here.

std::vector<Vec2> rectangle_outline(double w, double h) { return {{0, 0}, {w, 0}, {w, h}, {0, h}}; }

// A rectangle with one corner cut away; both arms keep ≥ 35 % of the side.
std::vector<Vec2> l_outline(Rng& rng, double w, double h) {
  const double cut_w = rng.uniform(0.35, 0.65) * w;
  const double cut_h = rng.uniform(0.35, 0.65) * h;
  return {{0, 0}, {w, 0}, {w, h - cut_h}, {w - cut_w, h - cut_h}, {w - cut_w, h}, {0, h}};
}

// A bar across the top on a stem that need not be centred.
std::vector<Vec2> t_outline(Rng& rng, double w, double h) {
  const double bar = rng.uniform(0.3, 0.5) * h;
  const double stem = rng.uniform(0.3, 0.5) * w;
  const double left = rng.uniform(0.15 * w, w - stem - 0.15 * w);
  return {{left, 0}, {left + stem, 0}, {left + stem, h - bar}, {w, h - bar},
          {w, h},    {0, h},           {0, h - bar},           {left, h - bar}};
}

// Two arms on a base: the shape with a bay (a courtyard open on one side).
std::vector<Vec2> u_outline(Rng& rng, double w, double h) {
  const double arm = rng.uniform(0.25, 0.35) * w;
  const double base = rng.uniform(0.3, 0.5) * h;
  return {{0, 0}, {w, 0}, {w, h}, {w - arm, h}, {w - arm, base}, {arm, base}, {arm, h}, {0, h}};
}

// 5–8 points on a circle at jittered, evenly spread angles: every gap is below π, so the points
// are in convex position around the centre; stretched and turned later.
std::vector<Vec2> convex_outline(Rng& rng) {
  const int n = 5 + static_cast<int>(rng.below(4));
  std::vector<Vec2> vertices;
  vertices.reserve(n);
  for (int k = 0; k < n; ++k) {
    const double angle = (k + rng.uniform(0.15, 0.85)) * 2.0 * std::numbers::pi / n;
    vertices.emplace_back(std::cos(angle), std::sin(angle));
  }
  return vertices;
}

Box bounds_of(const std::vector<Vec2>& vertices) {
  Box box{vertices.front(), vertices.front()};
  for (const Vec2& v : vertices) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

// Quarter turns are done exactly, so axis-aligned outlines stay exactly axis-aligned.
void turn(std::vector<Vec2>& vertices, Rng& rng, bool any_angle) {
  if (any_angle) {
    const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double c = std::cos(angle), s = std::sin(angle);
    for (Vec2& v : vertices) v = Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
    return;
  }
  const int quarter_turns = static_cast<int>(rng.below(4));
  for (int k = 0; k < quarter_turns; ++k) {
    for (Vec2& v : vertices) v = Vec2(-v.y(), v.x());
  }
}

// Maps the outline's bounding box onto [0, w] × [0, h] (axis scaling keeps convex outlines convex).
void fit_to_box(std::vector<Vec2>& vertices, double w, double h) {
  const Box box = bounds_of(vertices);
  const Vec2 size = box.size();
  for (Vec2& v : vertices)
    v = Vec2((v.x() - box.min.x()) * w / size.x(), (v.y() - box.min.y()) * h / size.y());
}

// "n3", "d1": built by appending, since GCC 12 warns falsely (-Wrestrict) on "n" + to_string(3).
std::string numbered_name(char prefix, int number) {
  std::string name(1, prefix);
  name += std::to_string(number);
  return name;
}

// ---------------------------------------------------------------------------------------------
// The generator: one attempt at a whole world, element by element, each redrawn a bounded number
// of times. An attempt that cannot place an element fails, and the caller draws a new world from
// the same engine, so the seed still determines everything.

class WorldDraw {
 public:
  WorldDraw(Rng& rng, const RandomWorldOptions& options) : rng_(rng), options_(options) {
    mission_.bounds = {{0.0, 0.0}, {options.world_size_m, options.world_size_m}};
  }

  std::optional<Mission> run(std::vector<AgentTruth>& truth) {
    if (!draw_obstacles()) return std::nullopt;
    const FlightGrid grid(mission_.bounds, mission_.obstacles, kGeneratorCell_m,
                          options_.flight_clearance_m);
    std::set<int> shared_labels;
    if (!draw_finish_areas(grid, shared_labels)) return std::nullopt;
    if (!draw_start(grid, shared_labels)) return std::nullopt;
    if (!draw_roads()) return std::nullopt;
    if (!draw_agents(truth)) return std::nullopt;
    return std::move(mission_);
  }

 private:
  int draw_count(int lo, int hi) { return lo + static_cast<int>(rng_.below(hi - lo + 1)); }

  Vec2 uniform_point() {
    const Box& b = mission_.bounds;
    return {rng_.uniform(b.min.x(), b.max.x()), rng_.uniform(b.min.y(), b.max.y())};
  }

  bool no_fly_free(const Vec2& p, double clearance_m) const {
    return has_flight_clearance(mission_.obstacles, p, clearance_m);
  }

  // An outline with both bounding-box sides in [min, max] obstacle size, anywhere (place() moves
  // it): 25 % irregular convex, 30 % rectangles, 25 % L, 10 % T and 10 % U shapes.
  std::optional<std::vector<Vec2>> draw_outline() {
    const double lo = options_.min_obstacle_size_m, hi = options_.max_obstacle_size_m;
    const double w = rng_.uniform(lo, hi), h = rng_.uniform(lo, hi);
    const double shape = rng_.uniform();
    if (shape < 0.25) {
      std::vector<Vec2> vertices = convex_outline(rng_);
      turn(vertices, rng_, true);
      fit_to_box(vertices, w, h);
      return vertices;
    }
    std::vector<Vec2> vertices = shape < 0.55  ? rectangle_outline(w, h)
                                 : shape < 0.8 ? l_outline(rng_, w, h)
                                 : shape < 0.9 ? t_outline(rng_, w, h)
                                               : u_outline(rng_, w, h);
    turn(vertices, rng_, rng_.bernoulli(0.4));
    // A turned outline's box grows: shrink it back to the largest size, and give up on outlines
    // that end too thin.
    const Vec2 size = bounds_of(vertices).size();
    const double largest = std::max(size.x(), size.y());
    if (largest > hi) {
      for (Vec2& v : vertices) v *= hi / largest;
    }
    if (std::min(size.x(), size.y()) * std::min(1.0, hi / largest) < lo) return std::nullopt;
    return vertices;
  }

  // Moves the outline so its box has its minimum at `corner`; coordinates are clamped into the
  // world so rounding cannot push a vertex a hair outside it.
  Polygon place(std::vector<Vec2> vertices, const Vec2& corner) const {
    const Box box = bounds_of(vertices);
    for (Vec2& v : vertices) v = mission_.bounds.clamp(v - box.min + corner);
    return Polygon(std::move(vertices));
  }

  bool fits_among_obstacles(const Box& box) const {
    return std::all_of(mission_.obstacles.begin(), mission_.obstacles.end(),
                       [&](const Obstacle& o) {
                         return box_separation(box, o.polygon.bounds()) >= kObstacleGap_m;
                       });
  }

  bool draw_obstacles() {
    const int count = draw_count(options_.min_obstacles, options_.max_obstacles);
    for (int placed = 0; placed < count; ++placed) {
      if (!draw_obstacle()) return false;
    }
    return true;
  }

  bool draw_obstacle() {
    for (int draw = 0; draw < kMaxDrawsPerElement; ++draw) {
      std::optional<std::vector<Vec2>> outline = draw_outline();
      if (!outline) continue;
      const Vec2 size = bounds_of(*outline).size();
      const Vec2 room = mission_.bounds.size() - size;
      if (room.x() < 0.0 || room.y() < 0.0) continue;
      const Vec2 corner =
          mission_.bounds.min + Vec2(rng_.uniform(0.0, room.x()), rng_.uniform(0.0, room.y()));
      Polygon polygon = place(std::move(*outline), corner);
      if (!fits_among_obstacles(polygon.bounds())) continue;
      if (Polygon::validate(polygon.vertices())) continue;  // never expected; belt and braces
      const bool restricted_zone = rng_.bernoulli(options_.restricted_zone_probability);
      mission_.obstacles.push_back({std::move(polygon), true, !restricted_zone});
      return true;
    }
    return false;
  }

  // Each finish area keeps clear of the obstacles and of the others, and must share a flight
  // component with those before it, so one start can reach them all.
  bool draw_finish_areas(const FlightGrid& grid, std::set<int>& shared_labels) {
    const double side = options_.finish_size_m;
    const Vec2 room = mission_.bounds.size() - Vec2(side, side);
    for (int i = 0; i < options_.finish_areas; ++i) {
      bool placed = false;
      for (int draw = 0; draw < kMaxDrawsPerElement && !placed; ++draw) {
        const Vec2 corner =
            mission_.bounds.min + Vec2(rng_.uniform(0.0, room.x()), rng_.uniform(0.0, room.y()));
        const Box area{corner, mission_.bounds.clamp(corner + Vec2(side, side))};
        if (!finish_area_fits(area)) continue;
        std::set<int> labels = grid.labels_in(area);
        if (i > 0) std::erase_if(labels, [&](int label) { return !shared_labels.contains(label); });
        if (labels.empty()) continue;
        shared_labels = std::move(labels);
        const double reward = rng_.uniform(options_.min_finish_reward, options_.max_finish_reward);
        mission_.finish_areas.push_back({area, reward});
        placed = true;
      }
      if (!placed) return false;
    }
    return true;
  }

  bool finish_area_fits(const Box& area) const {
    const bool clear_of_obstacles =
        std::all_of(mission_.obstacles.begin(), mission_.obstacles.end(), [&](const Obstacle& o) {
          return box_separation(area, o.polygon.bounds()) >= kFinishObstacleGap_m;
        });
    const bool clear_of_finish_areas = std::all_of(
        mission_.finish_areas.begin(), mission_.finish_areas.end(),
        [&](const FinishArea& f) { return box_separation(area, f.area) >= kFinishFinishGap_m; });
    return clear_of_obstacles && clear_of_finish_areas;
  }

  // The start keeps enough clearance that its own cell's centre is open (half a cell diagonal
  // more than the flight clearance), so the grid's verdict applies to it directly.
  bool draw_start(const FlightGrid& grid, const std::set<int>& shared_labels) {
    const double clearance =
        options_.flight_clearance_m + 0.5 * std::sqrt(2.0) * kGeneratorCell_m + 0.05;
    for (int draw = 0; draw < kMaxDrawsPerElement; ++draw) {
      const Vec2 start = uniform_point();
      if (!no_fly_free(start, clearance)) continue;
      const bool near_finish = std::any_of(
          mission_.finish_areas.begin(), mission_.finish_areas.end(), [&](const FinishArea& f) {
            return (f.area.clamp(start) - start).norm() < kStartFinishDistance_m;
          });
      if (near_finish) continue;
      const std::optional<std::pair<int, int>> cell = grid.cell_of(start);
      const int label = cell ? grid.label(cell->first, cell->second) : -1;
      if (label < 0) continue;
      if (!mission_.finish_areas.empty() && !shared_labels.contains(label)) continue;
      mission_.vehicle.start = start;
      return true;
    }
    return false;
  }

  // Road nodes at random (clear of no_fly, spread out), joined by a minimum spanning tree whose
  // links avoid obstacles where the nodes allow it, plus 1–3 short extra links that avoid them.
  bool draw_roads() {
    const int count = draw_count(options_.min_road_nodes, options_.max_road_nodes);
    std::vector<Vec2> nodes;
    std::vector<std::pair<int, int>> links;
    // A few node sets are tried so that a tree through a building (class 2) stays rare; the last
    // one is kept whatever it needs.
    for (int tries = 0; tries < kRoadNodeSetDraws; ++tries) {
      nodes.clear();
      for (int i = 0; i < count; ++i) {
        std::optional<Vec2> node = draw_road_node(nodes);
        if (!node) return false;
        nodes.push_back(*node);
      }
      int worst_class = 0;
      links = spanning_links(nodes, worst_class);
      if (worst_class < 2) break;
    }
    add_extra_links(nodes, links);
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i) names.push_back(numbered_name('n', i + 1));
    mission_.roads = RoadNetwork(std::move(names), std::move(nodes), std::move(links));
    return true;
  }

  std::optional<Vec2> draw_road_node(const std::vector<Vec2>& nodes) {
    for (int draw = 0; draw < kMaxDrawsPerElement; ++draw) {
      const Vec2 p = uniform_point();
      if (!no_fly_free(p, kRoadNodeClearance_m)) continue;
      const bool crowded = std::any_of(nodes.begin(), nodes.end(), [&](const Vec2& q) {
        return (p - q).norm() < kRoadNodeSpacing_m;
      });
      if (!crowded) return p;
    }
    return std::nullopt;
  }

  // 0: keeps kRoadLinkClearance_m from every no_fly obstacle; 1: enters no building (a restricted
  // zone is just airspace); 2: goes through a building.
  int link_class(const Vec2& a, const Vec2& b) const {
    int worst = 0;
    for (const Obstacle& o : mission_.obstacles) {
      if (!o.no_fly && !o.blocks_sight) continue;
      const double distance = segment_polygon_distance(a, b, o.polygon, kRoadLinkClearance_m);
      if (distance >= kRoadLinkClearance_m) continue;
      worst = std::max(worst, (o.blocks_sight && distance <= 0.0) ? 2 : 1);
    }
    return worst;
  }

  struct Candidate {
    int link_class;
    double length_m;
    int from, to;
    bool operator<(const Candidate& other) const {
      return std::tie(link_class, length_m, from, to) <
             std::tie(other.link_class, other.length_m, other.from, other.to);
    }
  };

  static bool crosses_any(const std::vector<Vec2>& nodes,
                          const std::vector<std::pair<int, int>>& links, int from, int to) {
    return std::any_of(links.begin(), links.end(), [&](const std::pair<int, int>& l) {
      if (l.first == from || l.first == to || l.second == from || l.second == to) return false;
      return segments_cross_properly(nodes[from], nodes[to], nodes[l.first], nodes[l.second]);
    });
  }

  // Kruskal over all node pairs ordered by (class, length), in passes that admit worse links
  // only when better ones cannot connect the nodes: class 0 without crossing an accepted link,
  // then class 0 crossing one, then class ≤ 1 likewise, then class ≤ 2 (always connects).
  // `worst_class` is the worst class the tree needed.
  std::vector<std::pair<int, int>> spanning_links(const std::vector<Vec2>& nodes,
                                                  int& worst_class) {
    const int n = static_cast<int>(nodes.size());
    candidates_.clear();
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j)
        candidates_.push_back({link_class(nodes[i], nodes[j]), (nodes[i] - nodes[j]).norm(), i, j});
    }
    std::sort(candidates_.begin(), candidates_.end());
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<std::pair<int, int>> links;
    worst_class = 0;
    for (int class_limit = 0; class_limit <= 2; ++class_limit) {
      for (const bool allow_crossing : {false, true}) {
        for (const Candidate& c : candidates_) {
          if (static_cast<int>(links.size()) == n - 1 || c.link_class > class_limit) break;
          const int a = root(c.from), b = root(c.to);
          if (a == b) continue;
          if (!allow_crossing && crosses_any(nodes, links, c.from, c.to)) continue;
          parent[a] = b;
          links.emplace_back(c.from, c.to);
          worst_class = std::max(worst_class, c.link_class);
        }
      }
    }
    return links;
  }

  bool passes_near_other_node(const std::vector<Vec2>& nodes, int from, int to) const {
    for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
      if (k == from || k == to) continue;
      if (distance_point_to_segment(nodes[k], nodes[from], nodes[to]) < kRoadLinkNodeGap_m)
        return true;
    }
    return false;
  }

  // Two roads leaving one node almost together read as one road drawn twice.
  static bool meets_a_road_at_a_narrow_angle(const std::vector<Vec2>& nodes,
                                             const std::vector<std::pair<int, int>>& links,
                                             int from, int to) {
    const double cos_limit = std::cos(kRoadLinkMinAngle_rad);
    for (const auto& [a, b] : links) {
      for (const auto& [shared, ours, theirs] :
           {std::array{from, to, a == from ? b : a}, std::array{to, from, a == to ? b : a}}) {
        if (a != shared && b != shared) continue;
        const Vec2 u = (nodes[ours] - nodes[shared]).normalized();
        const Vec2 w = (nodes[theirs] - nodes[shared]).normalized();
        if (u.dot(w) > cos_limit) return true;
      }
    }
    return false;
  }

  // Extra links make loops (so road agents are not only on a tree); each is drawn among the few
  // shortest remaining clear links that cross no road, pass by no other node and leave their
  // nodes at a clear angle from the roads already there.
  void add_extra_links(const std::vector<Vec2>& nodes, std::vector<std::pair<int, int>>& links) {
    const int wanted = 1 + static_cast<int>(rng_.below(3));
    std::set<std::pair<int, int>> present(links.begin(), links.end());
    for (int added = 0; added < wanted; ++added) {
      std::vector<const Candidate*> eligible;
      for (const Candidate& c : candidates_) {
        if (c.link_class != 0 || present.contains({c.from, c.to})) continue;
        if (crosses_any(nodes, links, c.from, c.to) ||
            passes_near_other_node(nodes, c.from, c.to) ||
            meets_a_road_at_a_narrow_angle(nodes, links, c.from, c.to))
          continue;
        eligible.push_back(&c);
        if (eligible.size() == 4) break;  // candidates_ is sorted: these are the shortest
      }
      if (eligible.empty()) return;
      const Candidate& chosen = *eligible[rng_.below(eligible.size())];
      links.emplace_back(chosen.from, chosen.to);
      present.insert({chosen.from, chosen.to});
    }
  }

  bool draw_agents(std::vector<AgentTruth>& truth) {
    for (int i = 0; i < options_.dangers + options_.targets; ++i) {
      const bool danger = i < options_.dangers;
      AgentSpec agent;
      agent.kind = danger ? AgentKind::danger : AgentKind::target;
      agent.id = danger ? numbered_name('d', i + 1) : numbered_name('t', i - options_.dangers + 1);
      if (!danger) agent.max_speed_mps = 2.0;  // docs/model.md §2: OTs are slower
      agent.motion =
          rng_.bernoulli(options_.road_agent_probability) ? MotionKind::road : MotionKind::free;
      std::optional<Vec2> position =
          agent.motion == MotionKind::road ? draw_road_position() : draw_free_position();
      if (!position) return false;
      agent.prior.sigma_m = options_.prior_sigma_m;
      agent.prior.mean =
          mission_.bounds.clamp(*position + Vec2(rng_.normal(0.0, options_.prior_sigma_m),
                                                 rng_.normal(0.0, options_.prior_sigma_m)));
      mission_.agents.push_back(std::move(agent));
      truth.push_back({*position, Vec2::Zero()});
    }
    return true;
  }

  std::optional<Vec2> draw_free_position() {
    for (int draw = 0; draw < kMaxDrawsPerElement; ++draw) {
      const Vec2 p = uniform_point();
      if (no_fly_free(p, kAgentClearance_m)) return p;
    }
    return std::nullopt;
  }

  // A uniformly chosen link, then a uniform point along it, kept off no_fly obstacles.
  std::optional<Vec2> draw_road_position() {
    const RoadNetwork& roads = mission_.roads;
    for (int draw = 0; draw < kMaxDrawsPerElement; ++draw) {
      const int link = static_cast<int>(rng_.below(roads.link_count()));
      const Vec2 p = roads.point_on_link(link, rng_.uniform(0.0, roads.link(link).length_m));
      if (no_fly_free(p, kAgentClearance_m)) return p;
    }
    return std::nullopt;
  }

  Rng& rng_;
  const RandomWorldOptions& options_;
  Mission mission_;
  std::vector<Candidate> candidates_;
};

void check_options(const RandomWorldOptions& o) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("make_random_world: options.") + what);
  };
  require(o.dangers >= 0 && o.targets >= 0, "dangers and targets must be >= 0");
  require(o.finish_areas >= 0, "finish_areas must be >= 0");
  require(o.min_obstacles >= 0 && o.min_obstacles <= o.max_obstacles,
          "min_obstacles must be in [0, max_obstacles]");
  require(o.min_road_nodes >= 2 && o.min_road_nodes <= o.max_road_nodes,
          "min_road_nodes must be in [2, max_road_nodes]");
  require(std::isfinite(o.world_size_m) && o.world_size_m > 0.0, "world_size_m must be > 0");
  require(o.min_obstacle_size_m > 0.0 && o.min_obstacle_size_m <= o.max_obstacle_size_m &&
              o.max_obstacle_size_m <= o.world_size_m,
          "obstacle sizes must satisfy 0 < min <= max <= world_size_m");
  require(o.finish_size_m > 0.0 && o.finish_size_m <= o.world_size_m,
          "finish_size_m must be in (0, world_size_m]");
  require(o.min_finish_reward > 0.0 && o.min_finish_reward <= o.max_finish_reward,
          "finish rewards must satisfy 0 < min <= max");
  require(o.restricted_zone_probability >= 0.0 && o.restricted_zone_probability <= 1.0,
          "restricted_zone_probability must be in [0, 1]");
  require(o.road_agent_probability >= 0.0 && o.road_agent_probability <= 1.0,
          "road_agent_probability must be in [0, 1]");
  require(std::isfinite(o.prior_sigma_m) && o.prior_sigma_m > 0.0, "prior_sigma_m must be > 0");
  require(o.flight_clearance_m > 0.5 * kGeneratorCell_m && std::isfinite(o.flight_clearance_m),
          "flight_clearance_m must exceed half the 1 m reachability cell");
}

}  // namespace

bool has_flight_clearance(const std::vector<Obstacle>& obstacles, const Vec2& p,
                          double clearance_m) {
  return std::none_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
    if (!o.no_fly) return false;
    if (!expanded(o.polygon.bounds(), clearance_m).contains(p)) return false;
    return o.polygon.contains(p) || o.polygon.distance_to_boundary(p) < clearance_m;
  });
}

std::vector<bool> reachable_finish_areas(const Mission& mission,
                                         const ReachabilityOptions& options) {
  check_reachability_options(options);
  const Vec2 size = mission.bounds.size();
  if (!(std::isfinite(size.x()) && std::isfinite(size.y()) && size.x() > 0.0 && size.y() > 0.0))
    throw std::invalid_argument("reachable_finish_areas: mission.bounds must be a non-empty box");
  // 1e8 cells (100 MB of flags) is far beyond any mission; more is a mistake in the options.
  if (std::ceil(size.x() / options.cell_m) * std::ceil(size.y() / options.cell_m) > 1e8)
    throw std::invalid_argument("reachable_finish_areas: more than 1e8 cells; raise cell_m");
  const FlightGrid grid(mission.bounds, mission.obstacles, options.cell_m, options.clearance_m);
  const std::set<int> reached = labels_reached_from(grid, mission.obstacles, mission.vehicle.start);
  std::vector<bool> result;
  for (const FinishArea& finish : mission.finish_areas) {
    const std::set<int> inside = grid.labels_in(finish.area);
    result.push_back(std::any_of(inside.begin(), inside.end(),
                                 [&](int label) { return reached.contains(label); }));
  }
  return result;
}

Scenario make_random_world(std::uint64_t seed, const RandomWorldOptions& options) {
  check_options(options);
  Rng rng(seed);
  for (int attempt = 0; attempt < kMaxWorldAttempts; ++attempt) {
    std::vector<AgentTruth> truth;
    WorldDraw draw(rng, options);
    std::optional<Mission> mission = draw.run(truth);
    if (!mission) continue;
    Scenario scenario;
    scenario.mission = std::move(*mission);
    scenario.mission.name = "random-" + std::to_string(seed);
    scenario.seed = seed;
    scenario.truth = std::move(truth);
    return scenario;
  }
  throw std::runtime_error("make_random_world: seed " + std::to_string(seed) +
                           ": no valid world in " + std::to_string(kMaxWorldAttempts) +
                           " attempts; loosen the options");
}

}  // namespace aloft
