// LocalFrame: aloft's world frame (x, y in metres, headings counter-clockwise from +x;
// docs/frames.md) to and from an autopilot's local NED frame (x north, y east, z down, yaw
// clockwise from north), as aloft-mavlink maps them (frame.* in config/aloft-mavlink.yaml):
// aloft's +x points at the bearing theta (clockwise from north), and one reference point is
// known in both frames, so
//   ned = r_ned + dx (cos theta, sin theta) + dy (sin theta, -cos theta),  (dx, dy) = p - r_aloft
// (north, east), and a heading h is the yaw theta - h. That matrix is its own inverse, and so is
// the heading formula, so the way back uses the same numbers.
// Plain values and pure functions; any thread.
#pragma once

#include "aloft/geometry/vec2.hpp"

#include <optional>

namespace aloft::mavlink_bridge {

// A horizontal NED vector: a position in metres or a velocity in m/s.
struct NorthEast {
  double north = 0.0;
  double east = 0.0;
};

// An angle wrapped into (-pi, pi].
double wrap_angle_rad(double angle_rad);

class LocalFrame {
 public:
  // aloft's point `reference_aloft` is NED `reference_ned`; `reference_down_m` is the NED z the
  // vehicle's altitude is measured from (the home's z, or 0 at the local origin).
  LocalFrame(const Vec2& reference_aloft, const NorthEast& reference_ned, double reference_down_m,
             double x_axis_bearing_rad);

  NorthEast to_ned(const Vec2& point) const;
  Vec2 to_aloft(const NorthEast& point) const;
  NorthEast velocity_to_ned(const Vec2& velocity) const;
  Vec2 velocity_to_aloft(const NorthEast& velocity) const;
  double yaw_of_heading(double heading_rad) const;  // (-pi, pi]
  double heading_of_yaw(double yaw_rad) const;      // (-pi, pi]
  // The NED z of a setpoint `altitude_m` above the reference.
  double down_at_altitude(double altitude_m) const { return reference_down_m_ - altitude_m; }

  double x_axis_bearing_rad() const { return bearing_rad_; }

 private:
  // The rotation's two numbers: north = c dx + s dy, east = s dx - c dy (and back alike).
  NorthEast rotate(double x, double y) const;

  Vec2 reference_aloft_;
  NorthEast reference_ned_;
  double reference_down_m_;
  double bearing_rad_;
  double cos_, sin_;
};

enum class FrameOrigin {
  home,   // HOME_POSITION's local (x, y) is the mission's vehicle start
  local,  // the autopilot's local origin (0, 0) is local_origin in aloft's frame
};

struct FrameSettings {
  FrameOrigin origin = FrameOrigin::home;
  Vec2 local_origin{0.0, 0.0};  // aloft coordinates of NED (0, 0), for origin local
  double x_axis_bearing_deg = 90.0;
};

// Where the autopilot's home is in its local NED frame (HOME_POSITION's x, y, z).
struct HomeNed {
  double north_m = 0.0;
  double east_m = 0.0;
  double down_m = 0.0;
};

// The mapping, once what it needs is known: with origin home, the mission's start and the home;
// with origin local, nothing more than the settings (the home is not needed).
std::optional<LocalFrame> frame_of(const FrameSettings& settings, const Vec2& mission_start,
                                   const std::optional<HomeNed>& home);

}  // namespace aloft::mavlink_bridge
