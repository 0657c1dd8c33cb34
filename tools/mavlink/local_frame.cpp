#include "local_frame.hpp"

#include <cmath>
#include <numbers>

namespace aloft::mavlink_bridge {

double wrap_angle_rad(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle_rad, kTwoPi);  // [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

LocalFrame::LocalFrame(const Vec2& reference_aloft, const NorthEast& reference_ned,
                       double reference_down_m, double x_axis_bearing_rad)
    : reference_aloft_(reference_aloft),
      reference_ned_(reference_ned),
      reference_down_m_(reference_down_m),
      bearing_rad_(x_axis_bearing_rad),
      cos_(std::cos(x_axis_bearing_rad)),
      sin_(std::sin(x_axis_bearing_rad)) {}

NorthEast LocalFrame::rotate(double x, double y) const {
  return {cos_ * x + sin_ * y, sin_ * x - cos_ * y};
}

NorthEast LocalFrame::to_ned(const Vec2& point) const {
  const NorthEast offset =
      rotate(point.x() - reference_aloft_.x(), point.y() - reference_aloft_.y());
  return {reference_ned_.north + offset.north, reference_ned_.east + offset.east};
}

Vec2 LocalFrame::to_aloft(const NorthEast& point) const {
  const NorthEast offset =
      rotate(point.north - reference_ned_.north, point.east - reference_ned_.east);
  return {reference_aloft_.x() + offset.north, reference_aloft_.y() + offset.east};
}

NorthEast LocalFrame::velocity_to_ned(const Vec2& velocity) const {
  return rotate(velocity.x(), velocity.y());
}

Vec2 LocalFrame::velocity_to_aloft(const NorthEast& velocity) const {
  const NorthEast turned = rotate(velocity.north, velocity.east);
  return {turned.north, turned.east};
}

double LocalFrame::yaw_of_heading(double heading_rad) const {
  return wrap_angle_rad(bearing_rad_ - heading_rad);
}

double LocalFrame::heading_of_yaw(double yaw_rad) const {
  return wrap_angle_rad(bearing_rad_ - yaw_rad);
}

std::optional<LocalFrame> frame_of(const FrameSettings& settings, const Vec2& mission_start,
                                   const std::optional<HomeNed>& home) {
  const double bearing_rad = settings.x_axis_bearing_deg * std::numbers::pi / 180.0;
  if (settings.origin == FrameOrigin::local) {
    return LocalFrame(settings.local_origin, NorthEast{0.0, 0.0}, 0.0, bearing_rad);
  }
  if (!home) return std::nullopt;
  return LocalFrame(mission_start, NorthEast{home->north_m, home->east_m}, home->down_m,
                    bearing_rad);
}

}  // namespace aloft::mavlink_bridge
