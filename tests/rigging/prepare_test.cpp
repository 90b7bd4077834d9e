#include <rigging/prepare.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <rigging/skin.h>

#include "shapes.h"

namespace posable::rigging {
namespace {

double signed_volume(const PreparedMesh& m) {
  double v = 0.0;
  for (int t = 0; t < m.triangles.rows(); ++t) {
    const Eigen::Vector3d a = m.positions.row(m.triangles(t, 0));
    const Eigen::Vector3d b = m.positions.row(m.triangles(t, 1));
    const Eigen::Vector3d c = m.positions.row(m.triangles(t, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(Prepare, WeldsSplitBoxIntoEightVerticesAndKeepsTheMap) {
  const test::Shape box = test::split_box({-1, 0, 2}, {3, 1, 4});
  const PrepareResult r = prepare_mesh(box.positions, box.triangles);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.mesh.positions.rows(), 8);
  EXPECT_EQ(r.mesh.triangles.rows(), 12);
  EXPECT_EQ(r.mesh.part_count, 1);
  EXPECT_EQ(r.mesh.report.boundary_edges, 0);
  EXPECT_GT(signed_volume(r.mesh), 0.0);
  ASSERT_EQ(r.mesh.welded_of.size(), 24u);
  for (int i = 0; i < 24; ++i) {
    const Eigen::Vector3d back = r.mesh.to_input(r.mesh.positions.row(r.mesh.welded_of[i]));
    EXPECT_LT((back - box.vertex(i)).norm(), 1e-6) << i;
  }
}

TEST(Prepare, NormalizesToUnitDiagonalCentredAtOrigin) {
  const test::Shape box = test::split_box({10, 20, 30}, {13, 24, 30.5});
  const PrepareResult r = prepare_mesh(box.positions, box.triangles);
  ASSERT_TRUE(r.ok());
  const Eigen::Vector3d lo = r.mesh.positions.colwise().minCoeff();
  const Eigen::Vector3d hi = r.mesh.positions.colwise().maxCoeff();
  EXPECT_NEAR((hi - lo).norm(), 1.0, 1e-12);
  EXPECT_LT((lo + hi).norm(), 1e-12);
  EXPECT_NEAR(r.mesh.scale, std::sqrt(9.0 + 16.0 + 0.25), 1e-6);
}

TEST(Prepare, DropsDegenerateAndDuplicateTriangles) {
  test::Shape box = test::split_box({0, 0, 0}, {1, 1, 1});
  const std::uint32_t a = box.triangles[0], b = box.triangles[1], c = box.triangles[2];
  box.triangles.insert(box.triangles.end(), {a, b, c});  // duplicate
  box.triangles.insert(box.triangles.end(), {c, b, a});  // duplicate, flipped
  box.triangles.insert(box.triangles.end(), {a, a, b});  // repeated index
  box.positions.insert(box.positions.end(), {0.5f, 0.0f, 0.0f});
  const auto mid = static_cast<std::uint32_t>(box.vertex_count() - 1);
  box.triangles.insert(box.triangles.end(), {0u, 3u, mid});  // zero area: on the edge 0-3
  const PrepareResult r = prepare_mesh(box.positions, box.triangles);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.mesh.report.duplicate_triangles, 2);
  EXPECT_GE(r.mesh.report.degenerate_triangles, 1);
}

TEST(Prepare, MapsUnreferencedVerticesToTheirNearestWeldedVertex) {
  test::Shape box = test::split_box({0, 0, 0}, {1, 1, 1});
  box.positions.insert(box.positions.end(), {1.1f, 1.05f, 0.98f});
  const PrepareResult r = prepare_mesh(box.positions, box.triangles);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.mesh.report.unreferenced_vertices, 1);
  const Eigen::Vector3d w = r.mesh.to_input(r.mesh.positions.row(r.mesh.welded_of.back()));
  EXPECT_LT((w - Eigen::Vector3d(1, 1, 1)).norm(), 1e-6);
}

// Vertices of dropped triangles far from the kept ones (a mutated STL: most triangles
// degenerate, the few kept ones in a corner) still find their nearest kept vertex, also where
// the kept vertices fill only a few cells of the search grid.
TEST(Prepare, MapsVerticesFarFromTheKeptTrianglesToo) {
  test::Shape s;
  s.positions = {
      0,      0,     0, 0.001f, 0, 0, 0,       0.001f, 0,  // kept, tiny
      1,      0,     0, 1,      0, 0, 0.0005f, 3,      0,  // degenerate: a repeated corner
      -3e38f, 1e30f, 0};                                   // in no triangle, absurdly far
  s.triangles = {0, 1, 2, 3, 4, 5};
  const PrepareResult r = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.mesh.positions.rows(), 3);
  ASSERT_EQ(r.mesh.welded_of.size(), 7u);
  for (const int w : r.mesh.welded_of) {
    EXPECT_GE(w, 0);
    EXPECT_LT(w, r.mesh.positions.rows());
  }
  EXPECT_EQ(r.mesh.welded_of[3], 1);  // (1, 0, 0) is nearest to (0.001, 0, 0)
  EXPECT_EQ(r.mesh.welded_of[5], 2);  // (0.0005, 3, 0) is nearest to (0, 0.001, 0)
}

TEST(Prepare, CountsSeparateParts) {
  test::Shape s = test::split_box({0, 0, 0}, {1, 1, 1});
  s.append(test::split_box({2, 0, 0}, {3, 1, 1}));
  s.append(test::uv_sphere({5, 0, 0}, 0.5, 8, 12));
  const PrepareResult r = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.mesh.part_count, 3);
}

TEST(Prepare, ListsEachEdgeOnceInOrderAsTheSkinFindsThem) {
  // Boundary edges (an open strip), an edge of three triangles and separate parts.
  test::Shape s = test::split_box({0, 0, 0}, {1, 1, 1});
  s.append(test::uv_sphere({3, 0, 0}, 0.5, 8, 12));
  const auto base = static_cast<std::uint32_t>(s.vertex_count());
  s.positions.insert(s.positions.end(), {5, 0, 0, 6, 0, 0, 5, 1, 0, 6, 1, 0, 5, 0, 1});
  s.triangles.insert(s.triangles.end(), {base, base + 1, base + 2, base + 1, base + 3, base + 2,
                                         base, base + 4, base + 1});
  s.triangles.insert(s.triangles.end(), {base, base + 1, base + 3});
  const PrepareResult r = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(r.ok());
  ASSERT_GT(r.mesh.report.boundary_edges, 0);
  ASSERT_GT(r.mesh.report.non_manifold_edges, 0);
  EXPECT_EQ(r.mesh.edges, unique_edges(r.mesh.triangles));
}

TEST(Prepare, RejectsBadInputWithAMessage) {
  const test::Shape box = test::split_box({0, 0, 0}, {1, 1, 1});
  std::vector<float> nan_positions = box.positions;
  nan_positions[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(prepare_mesh(nan_positions, box.triangles).error.find("non-finite"), std::string::npos);
  std::vector<float> inf_positions = box.positions;
  inf_positions[0] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(prepare_mesh(inf_positions, box.triangles).ok());

  std::vector<std::uint32_t> bad = box.triangles;
  bad[5] = 1000;
  EXPECT_NE(prepare_mesh(box.positions, bad).error.find("refers to vertex 1000"),
            std::string::npos);
  EXPECT_FALSE(prepare_mesh({}, {}).ok());
  EXPECT_FALSE(prepare_mesh(box.positions, {}).ok());

  const std::vector<float> same = {1, 1, 1, 1, 1, 1, 1, 1, 1};
  const std::vector<std::uint32_t> one = {0, 1, 2};
  EXPECT_FALSE(prepare_mesh(same, one).ok());
  const std::vector<float> line = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  EXPECT_NE(prepare_mesh(line, one).error.find("positive area"), std::string::npos);
}

TEST(Prepare, ShapesAreClosedAndOutwardFacing) {
  for (const test::Shape& s :
       {test::uv_sphere({0, 0, 0}, 1, 8, 12), test::capsule({0, 0, 0}, 0.3, 2.0, 4, 12),
        test::bent_tube(0.2, 1.0, 6, 12)}) {
    const PrepareResult r = prepare_mesh(s.positions, s.triangles);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.mesh.report.boundary_edges, 0);
    EXPECT_EQ(r.mesh.report.non_manifold_edges, 0);
    EXPECT_GT(signed_volume(r.mesh), 0.0);
  }
}

}  // namespace
}  // namespace posable::rigging
