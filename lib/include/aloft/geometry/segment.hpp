// Exact 2D predicates and distances on closed segments, shared by Polygon, SightBlockers and the
// tests that cross-check CollisionWorld's FCL queries. Pure functions; any thread.
#pragma once

#include "aloft/geometry/vec2.hpp"

namespace aloft {

// p lies on the closed segment ab (orientation exactly zero and inside ab's bounding box).
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p);

// The closed segments ab and cd share at least one point (crossing, touching or overlapping).
bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// The closed segments ab and cd cross at one point interior to both (every orientation non-zero).
bool segments_cross_properly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
// Squared distances, for comparisons against a squared clearance without a square root.
double squared_distance_point_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);
double squared_distance_segment_to_segment(const Vec2& a, const Vec2& b, const Vec2& c,
                                           const Vec2& d);
// Euclidean distance from p to the closed segment ab (ab may have zero length).
double distance_point_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

// Euclidean distance between the closed segments ab and cd: 0 when they touch, otherwise the
// smallest of the four endpoint-to-segment distances (the minimum of two non-crossing segments is
// always attained at an endpoint of one of them).
double distance_segment_to_segment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace aloft
