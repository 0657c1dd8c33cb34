#include "aloft/geometry/collision_world.hpp"

#include <fcl/fcl.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

// Each polygon becomes the walls of a prism over it, z in [-kHalfHeight_m, kHalfHeight_m], and
// every query sits at z = 0. The caps are left out on purpose: for a point or capsule at z = 0
// outside the polygon, the nearest point of the solid prism is on a wall at z = 0, so the 2D
// distance is the distance to the walls; inside (where the walls alone would say "far") is decided
// exactly before FCL is asked. Without caps the BVH holds half the triangles: clearance runs
// about 1.5x faster (docs/benchmarks.md).
constexpr double kHalfHeight_m = 1.0;

using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

// Two triangles per edge: (bottom i, bottom i+1, top i+1) and (bottom i, top i+1, top i).
void add_walls(const Polygon& polygon, Mesh& mesh) {
  const std::size_t n = polygon.size();
  std::vector<fcl::Vector3d> points;
  points.reserve(2 * n);
  for (const Vec2& v : polygon.vertices()) points.emplace_back(v.x(), v.y(), -kHalfHeight_m);
  for (const Vec2& v : polygon.vertices()) points.emplace_back(v.x(), v.y(), kHalfHeight_m);
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    triangles.emplace_back(i, next, n + next);
    triangles.emplace_back(i, n + next, n + i);
  }
  mesh.addSubModel(points, triangles);
}

// A capsule's axis is its local z; this pose lays it along ab in the plane z = 0.
fcl::Transform3d capsule_pose(const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized();
  fcl::Matrix3d rotation;
  rotation.col(0) = fcl::Vector3d(0.0, 0.0, 1.0);
  rotation.col(1) = fcl::Vector3d(u.y(), -u.x(), 0.0);
  rotation.col(2) = fcl::Vector3d(u.x(), u.y(), 0.0);
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = rotation;
  const Vec2 mid = 0.5 * (a + b);
  pose.translation() = fcl::Vector3d(mid.x(), mid.y(), 0.0);
  return pose;
}

fcl::Transform3d point_pose(const Vec2& p) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = fcl::Vector3d(p.x(), p.y(), 0.0);
  return pose;
}

}  // namespace

// One BVH over every polygon's walls: a single traversal culls far obstacles for each query.
struct CollisionWorld::Impl {
  Mesh mesh;
  fcl::Transform3d identity = fcl::Transform3d::Identity();
};

CollisionWorld::CollisionWorld() = default;

CollisionWorld::CollisionWorld(std::vector<Polygon> no_fly) : polygons_(std::move(no_fly)) {
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    if (auto problem = Polygon::validate(polygons_[i].vertices()))
      throw std::invalid_argument("CollisionWorld: no-fly polygon " + std::to_string(i) + ": " +
                                  *problem);
  }
  if (polygons_.empty()) return;
  impl_ = std::make_unique<Impl>();
  impl_->mesh.beginModel();
  for (const Polygon& polygon : polygons_) add_walls(polygon, impl_->mesh);
  impl_->mesh.endModel();
  impl_->mesh.computeLocalAABB();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

bool CollisionWorld::is_free(const Vec2& p) const {
  for (const Polygon& polygon : polygons_) {
    if (polygon.contains(p)) return false;
  }
  return true;
}

double CollisionWorld::clearance(const Vec2& p) const {
  if (!impl_) return std::numeric_limits<double>::infinity();
  if (!is_free(p)) return 0.0;
  const fcl::Sphered point(0.0);
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&point, point_pose(p), &impl_->mesh, impl_->identity, request, result);
  return std::max(0.0, result.min_distance);
}

bool CollisionWorld::is_segment_free(const Vec2& a, const Vec2& b, double margin_m) const {
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    throw std::invalid_argument(
        "CollisionWorld::is_segment_free: margin_m must be finite and >= 0, got " +
        std::to_string(margin_m));
  if (!impl_) return true;
  // The mesh is only walls: a segment wholly inside a polygon touches no triangle, so an endpoint
  // inside is decided here (it also settles segments that end on a boundary).
  if (!is_free(a) || !is_free(b)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  const double length_m = (b - a).norm();
  if (length_m == 0.0) {
    if (margin_m == 0.0) return true;  // a free point touches nothing
    const fcl::Sphered ball(margin_m);
    return fcl::collide(&ball, point_pose(a), &impl_->mesh, impl_->identity, request, result) == 0;
  }
  const fcl::Capsuled capsule(margin_m, length_m);
  return fcl::collide(&capsule, capsule_pose(a, b), &impl_->mesh, impl_->identity, request,
                      result) == 0;
}

}  // namespace aloft
