// Polygon: validity, point membership (strict and closed), distances and ear clipping on squares,
// concave shapes and the degenerate inputs a scenario file can contain.
#include "aloft/geometry/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace aloft {
namespace {

const std::vector<Vec2> kSquare{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
const std::vector<Vec2> kL{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
const std::vector<Vec2> kU{{0, 0},   {30, 0},  {30, 30}, {20, 30},
                           {20, 10}, {10, 10}, {10, 30}, {0, 30}};

std::vector<Vec2> star(int points, double outer_m, double inner_m) {
  std::vector<Vec2> v;
  for (int i = 0; i < 2 * points; ++i) {
    const double angle = std::numbers::pi * i / points;
    const double radius = i % 2 == 0 ? outer_m : inner_m;
    v.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  return v;
}

// The message names the problem: `expected` is a substring of it.
void expect_invalid(const std::vector<Vec2>& vertices, const std::string& expected) {
  const auto problem = Polygon::validate(vertices);
  ASSERT_TRUE(problem.has_value()) << "accepted, expected: " << expected;
  EXPECT_NE(problem->find(expected), std::string::npos) << *problem;
}

TEST(PolygonValidate, AcceptsSimplePolygons) {
  EXPECT_FALSE(Polygon::validate(kSquare));
  EXPECT_FALSE(Polygon::validate(kL));
  EXPECT_FALSE(Polygon::validate(kU));
  EXPECT_FALSE(Polygon::validate(star(5, 10, 4)));
  EXPECT_FALSE(Polygon::validate({
      {0, 0},
      {10, 0},
      {0, 10},
  }));
  // Clockwise is fine too.
  EXPECT_FALSE(Polygon::validate({{0, 0}, {0, 10}, {10, 10}, {10, 0}}));
  // A collinear vertex (straight angle) on an edge is allowed.
  EXPECT_FALSE(Polygon::validate({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}));
}

TEST(PolygonValidate, RejectsDegenerateInput) {
  expect_invalid({{0, 0}, {1, 0}}, "at least 3 vertices, got 2");
  expect_invalid({}, "got 0");
  expect_invalid({{0, 0}, {1, 0}, {std::nan(""), 1}}, "vertex 2 is not finite");
  expect_invalid({{0, 0}, {std::numeric_limits<double>::infinity(), 0}, {0, 1}}, "vertex 1");
  expect_invalid({{0, 0}, {10, 0}, {10, 10}, {10, 0}, {0, 10}}, "vertices 1 and 3 coincide");
  expect_invalid({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}, "vertices 0 and 4 coincide");
  expect_invalid({{0, 0}, {5, 0}, {10, 0}}, "fold back");  // all collinear
  // The bow-tie's signed area is 0: it must still be reported as a self-intersection.
  expect_invalid({{0, 0}, {10, 10}, {10, 0}, {0, 10}}, "intersects itself");
  // A spike: edge 1 runs back along edge 0.
  expect_invalid({{0, 0}, {10, 0}, {5, 0}, {5, 5}}, "fold back");
  // Non-adjacent edges touching at a point (vertex 4 on edge 0).
  expect_invalid({{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, 0.0}, {0, 10}}, "intersects itself");
}

TEST(Polygon, StoresCounterClockwiseWithAreaAndBounds) {
  const Polygon clockwise({{0, 0}, {0, 10}, {10, 10}, {10, 0}});
  EXPECT_DOUBLE_EQ(clockwise.area(), 100.0);
  EXPECT_GT(orientation(clockwise.vertex(0), clockwise.vertex(1), clockwise.vertex(2)), 0.0);
  EXPECT_EQ(clockwise.bounds().min, Vec2(0, 0));
  EXPECT_EQ(clockwise.bounds().max, Vec2(10, 10));
  EXPECT_DOUBLE_EQ(Polygon(kU).area(), 900.0 - 200.0);
}

TEST(Polygon, ContainsStrictAndClosed) {
  const Polygon u(kU);
  EXPECT_TRUE(u.contains_strictly({5, 20}));  // left arm
  EXPECT_FALSE(u.contains({15, 20}));         // notch
  EXPECT_FALSE(u.contains({15, 31}));         // above the notch
  EXPECT_TRUE(u.contains({15, 10}));          // notch floor: boundary
  EXPECT_FALSE(u.contains_strictly({15, 10}));
  EXPECT_TRUE(u.contains({20, 30}));  // a vertex
  EXPECT_FALSE(u.contains_strictly({20, 30}));
  EXPECT_TRUE(u.contains({30, 15}));  // on the right edge
  EXPECT_FALSE(u.contains({30.000001, 15}));
  // Ray from the point along +x passes exactly through the vertices (20, 10) and (30, 10)... no:
  // the horizontal through y = 10 from x = 5 meets vertex (10, 10) and the notch floor.
  EXPECT_TRUE(u.contains_strictly({5, 10}));
  EXPECT_TRUE(u.contains_strictly({25, 30 - 1e-9}));
  const Polygon s(star(5, 10, 4));
  EXPECT_TRUE(s.contains_strictly({0, 0}));
  EXPECT_TRUE(s.contains_strictly({9, 0}));  // inside the tip on +x
  EXPECT_FALSE(s.contains({0, 9}));          // between two tips
}

TEST(Polygon, DistanceToBoundary) {
  const Polygon u(kU);
  EXPECT_DOUBLE_EQ(u.distance_to_boundary({15, 20}), 5.0);
  EXPECT_DOUBLE_EQ(u.distance_to_boundary({5, 20}), 5.0);
  EXPECT_DOUBLE_EQ(u.distance_to_boundary({33, 34}), 5.0);  // corner (30, 30)
  EXPECT_DOUBLE_EQ(u.distance({5, 20}), 0.0);
  EXPECT_DOUBLE_EQ(u.distance({15, 20}), 5.0);
}

// The triangles must tile the polygon: counter-clockwise, their areas summing to the polygon's,
// and each triangle's centroid strictly inside it.
void expect_tiles(const std::vector<Vec2>& vertices, std::size_t expected_triangles) {
  const Polygon polygon(vertices);
  const auto triangles = polygon.triangulate();
  EXPECT_EQ(triangles.size(), expected_triangles);
  double area = 0.0;
  for (const auto& [i, j, k] : triangles) {
    const double twice = orientation(polygon.vertex(i), polygon.vertex(j), polygon.vertex(k));
    EXPECT_GT(twice, 0.0);
    area += 0.5 * twice;
    const Vec2 centroid = (polygon.vertex(i) + polygon.vertex(j) + polygon.vertex(k)) / 3.0;
    EXPECT_TRUE(polygon.contains_strictly(centroid)) << centroid.transpose();
  }
  EXPECT_NEAR(area, polygon.area(), 1e-9 * polygon.area());
}

TEST(PolygonTriangulate, TilesConvexAndConcavePolygons) {
  expect_tiles(kSquare, 2);
  expect_tiles(kL, 4);
  expect_tiles(kU, 6);
  expect_tiles(star(5, 10, 4), 8);
  expect_tiles(star(7, 20, 3), 12);
}

TEST(PolygonTriangulate, HandlesCollinearVertices) {
  // A straight-angle vertex may be used (n - 2 triangles) or left on a triangle's edge.
  const std::vector<Vec2> square_with_midpoints{{0, 0},   {5, 0},  {10, 0}, {10, 5},
                                                {10, 10}, {5, 10}, {0, 10}, {0, 5}};
  const auto triangles = Polygon(square_with_midpoints).triangulate();
  EXPECT_LE(triangles.size(), 6u);
  expect_tiles(square_with_midpoints, triangles.size());
  // A triangle with two extra points on one edge: only one way to cut it.
  expect_tiles({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {1.5, 2}}, 3);
}

TEST(PolygonTriangulate, RejectsTooFewVertices) {
  EXPECT_THROW(Polygon({{0, 0}, {1, 1}}).triangulate(), std::invalid_argument);
}

}  // namespace
}  // namespace aloft
