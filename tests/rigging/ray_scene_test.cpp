#include "ray_scene.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "shapes.h"

namespace posable::rigging {
namespace {

// The unit cube [0, 1]^3, each face split along the diagonal from its corner nearest the origin,
// counter-clockwise from outside.
struct Mesh {
  Eigen::MatrixX3d positions;
  Eigen::MatrixX3i triangles;
};

Mesh unit_cube() {
  Mesh m;
  m.positions.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.positions.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  m.triangles.resize(12, 3);
  m.triangles << 0, 2, 3, 0, 3, 1,  // z = 0
      4, 5, 7, 4, 7, 6,             // z = 1
      0, 1, 5, 0, 5, 4,             // y = 0
      2, 6, 7, 2, 7, 3,             // y = 1
      0, 4, 6, 0, 6, 2,             // x = 0
      1, 3, 7, 1, 7, 5;             // x = 1
  return m;
}

// The cube with a two-sided sheet across it at z = 0.5: the same square twice, once facing up
// and once down, as thin parts (glass, cloth, a leaf) are often modelled.
Mesh cube_with_sheet() {
  Mesh m = unit_cube();
  const auto first = static_cast<int>(m.positions.rows());
  m.positions.conservativeResize(first + 4, 3);
  m.positions.row(first + 0) << 0.0, 0.0, 0.5;
  m.positions.row(first + 1) << 1.0, 0.0, 0.5;
  m.positions.row(first + 2) << 1.0, 1.0, 0.5;
  m.positions.row(first + 3) << 0.0, 1.0, 0.5;
  const auto t = static_cast<int>(m.triangles.rows());
  m.triangles.conservativeResize(t + 4, 3);
  m.triangles.row(t + 0) << first, first + 1, first + 2;  // up
  m.triangles.row(t + 1) << first, first + 2, first + 3;
  m.triangles.row(t + 2) << first, first + 2, first + 1;  // down
  m.triangles.row(t + 3) << first, first + 3, first + 2;
  return m;
}

// A test shape's flat arrays as the matrices a RayScene takes.
Mesh from_shape(const test::Shape& shape) {
  Mesh m;
  m.positions.resize(shape.vertex_count(), 3);
  for (int v = 0; v < shape.vertex_count(); ++v) m.positions.row(v) = shape.vertex(v).transpose();
  m.triangles = shape.triangle_matrix();
  return m;
}

TEST(RayScene, TheBuildsThreadCountChangesNoAnswer) {
  // Enough triangles (about 60k) for Embree to build in parallel.
  const Mesh sphere = from_shape(test::uv_sphere(Eigen::Vector3d::Zero(), 1.0, 150, 200));
  const RayScene one(sphere.positions, sphere.triangles, 1);
  const RayScene every(sphere.positions, sphere.triangles, 0);
  ASSERT_TRUE(one.ok()) << one.error();
  ASSERT_TRUE(every.ok()) << every.error();
  const double inf = std::numeric_limits<double>::infinity();
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    // Origins inside, on a spiral; directions spread over the sphere.
    const double a = 0.618033988749895 * i, z = 1.0 - (2.0 * i + 1.0) / 2000.0;
    const Eigen::Vector3d origin = 0.5 * z * Eigen::Vector3d(std::cos(3 * a), std::sin(3 * a), 0.3);
    const Eigen::Vector3d direction = Eigen::Vector3d(std::sqrt(1 - z * z) * std::cos(7 * a),
                                                      std::sqrt(1 - z * z) * std::sin(7 * a), z)
                                          .normalized();
    const double t = one.first_hit(origin, direction, 1e-6, inf);
    EXPECT_EQ(t, every.first_hit(origin, direction, 1e-6, inf)) << i;
    hits += std::isfinite(t) ? 1 : 0;
  }
  EXPECT_EQ(hits, 2000);  // every ray from inside a closed surface leaves through it
}

TEST(RayScene, DistancesAreExactNotRoundedToFloat) {
  const Mesh cube = unit_cube();
  const RayScene rays(cube.positions, cube.triangles);
  ASSERT_TRUE(rays.ok()) << rays.error();
  // From inside to the face x = 1 along a direction no float holds exactly.
  const Eigen::Vector3d origin(0.1, 0.3, 0.35);
  const Eigen::Vector3d direction = Eigen::Vector3d(3.0, 1.0, 0.7).normalized();
  const double exact = (1.0 - origin.x()) / direction.x();
  EXPECT_NEAR(rays.first_hit(origin, direction, 1e-6, 10.0), exact, 1e-14);
}

TEST(RayScene, ASegmentsEndsAreDecidedByTheExactDistance) {
  const Mesh cube = unit_cube();
  const RayScene rays(cube.positions, cube.triangles);
  const Eigen::Vector3d origin(0.2, 0.4, 0.45);
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.2, 0.1).normalized();
  const double face = (1.0 - origin.x()) / direction.x();
  // A part per billion either side of the face: far below what a float distance resolves.
  EXPECT_FALSE(rays.occluded(origin, direction, 1e-5, face * (1.0 - 1e-9)));
  EXPECT_TRUE(rays.occluded(origin, direction, 1e-5, face * (1.0 + 1e-9)));
  EXPECT_FALSE(rays.occluded(origin + face * (1.0 + 1e-9) * direction, direction, 1e-9, 5.0));
}

TEST(RayScene, AWalkThroughAFacesEdgeCrossesItOnce) {
  const Mesh cube = unit_cube();
  const RayScene rays(cube.positions, cube.triangles);
  // Out through (1, 0.5, 0.5), on the diagonal that splits the face x = 1 into two triangles.
  std::vector<std::pair<double, int>> crossed;
  ASSERT_TRUE(rays.crossings({0.5, 0.25, 0.25}, {1.5, 0.75, 0.75}, crossed));
  ASSERT_EQ(crossed.size(), 1U);
  EXPECT_NEAR(crossed[0].first, 0.5, 1e-12);
  EXPECT_EQ(crossed[0].second, -1);  // coming out
  EXPECT_EQ(rays.shells_around({0.5, 0.5, 0.5}), 1);
}

TEST(RayScene, AWalkThroughATwoSidedSheetGoesInBeforeItComesOut) {
  const Mesh m = cube_with_sheet();
  const RayScene rays(m.positions, m.triangles);
  std::vector<std::pair<double, int>> crossed;
  ASSERT_TRUE(rays.crossings({0.3, 0.6, 0.25}, {0.3, 0.6, 1.25}, crossed));
  ASSERT_EQ(crossed.size(), 3U);
  EXPECT_NEAR(crossed[0].first, 0.25, 1e-12);  // the sheet, both of its sides
  EXPECT_EQ(crossed[0].second, 1);
  EXPECT_NEAR(crossed[1].first, 0.25, 1e-12);
  EXPECT_EQ(crossed[1].second, -1);
  EXPECT_NEAR(crossed[2].first, 0.75, 1e-12);  // the cube's top
  EXPECT_EQ(crossed[2].second, -1);
  // So a way across the sheet stays inside the cube, whichever side Embree meets first.
  EXPECT_TRUE(rays.inside_way({0.3, 0.6, 0.25}, 1, {0.3, 0.6, 0.75}, 1e-5));
}

}  // namespace
}  // namespace posable::rigging
