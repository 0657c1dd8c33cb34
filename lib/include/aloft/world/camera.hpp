// Camera: the UAV camera's pose and footprint (docs/model.md §1, §3), and visibility through it.
// A small immutable value: the simulator builds one per sensor tick, the filter weighs particles
// against it, the planner uses the omnidirectional variant (a circle of radius V_max, paper §6.1).
// Any thread.
//
// Conventions (decided here, used everywhere): headings are counter-clockwise from +x; the
// footprint is closed (a point at exactly the range or at exactly ±fov/2 is in view); the camera's
// own position is in view; a field of view of 2π or more is omnidirectional.
// Visible = in view AND line of sight clear (SightBlockers' rule on grazing and touching).
#pragma once

#include <cmath>
#include <numbers>

#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/vec2.hpp"

namespace aloft {

class Camera {
 public:
  Camera() = default;
  Camera(const Vec2& position, double heading_rad, double fov_rad, double range_m)
      : position_(position),
        heading_rad_(heading_rad),
        fov_rad_(fov_rad),
        range_m_(range_m),
        axis_(std::cos(heading_rad), std::sin(heading_rad)),
        cos_half_fov_(std::cos(0.5 * fov_rad)),
        omnidirectional_(fov_rad >= 2.0 * std::numbers::pi) {}

  // The planner's camera during search: every direction, out to range_m.
  static Camera omnidirectional(const Vec2& position, double range_m) {
    return Camera(position, 0.0, 2.0 * std::numbers::pi, range_m);
  }

  const Vec2& position() const { return position_; }
  double heading_rad() const { return heading_rad_; }
  double fov_rad() const { return fov_rad_; }
  double range_m() const { return range_m_; }
  bool is_omnidirectional() const { return omnidirectional_; }

  // Within range and within ±fov/2 of the heading. Compares cosines rather than angles, so no
  // wrap-around and no atan2 in the filter's inner loop.
  bool in_view(const Vec2& p) const {
    const Vec2 offset = p - position_;
    const double distance_sq = offset.squaredNorm();
    if (distance_sq > range_m_ * range_m_) return false;
    if (omnidirectional_ || distance_sq == 0.0) return true;
    return offset.dot(axis_) >= cos_half_fov_ * std::sqrt(distance_sq);
  }

  bool visible(const Vec2& p, const SightBlockers& blockers) const {
    return in_view(p) && blockers.clear(position_, p);
  }

  bool operator==(const Camera& other) const {
    return position_ == other.position_ && heading_rad_ == other.heading_rad_ &&
           fov_rad_ == other.fov_rad_ && range_m_ == other.range_m_;
  }

 private:
  Vec2 position_{0.0, 0.0};
  double heading_rad_ = 0.0;
  double fov_rad_ = 0.5 * std::numbers::pi;
  double range_m_ = 60.0;
  Vec2 axis_{1.0, 0.0};  // unit vector along the heading
  double cos_half_fov_ = std::cos(0.25 * std::numbers::pi);
  bool omnidirectional_ = false;
};

}  // namespace aloft
