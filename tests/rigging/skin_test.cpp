#include <rigging/skin.h>

#include <gtest/gtest.h>

#include <random>

#include "shapes.h"

namespace posable::rigging {
namespace {

TEST(Skin, UniqueEdgesTakeEachEdgeOnceLowerEndFirst) {
  Eigen::MatrixX3i triangles(3, 3);
  triangles << 0, 1, 2,  //
      2, 1, 3,           // shares 1-2 with the first, the other way round
      3, 1, 2;           // the same edges again, as a duplicate face would
  const std::vector<std::array<int, 2>> expected = {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(unique_edges(triangles), expected);
}

TEST(Skin, SameSkinFromEdgesOrTrianglesOnAnyThreads) {
  // A sphere with random weights for 30 joints, sparse as heat weights are, so that islands form
  // and are cut; over 8192 vertices, so that two threads join the pieces of two ranges of them.
  const test::Shape s = test::uv_sphere({0, 0, 0}, 1.0, 80, 128);
  const int n = s.vertex_count();
  ASSERT_GT(n, 8192);
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(s.triangles.size() / 3), 3);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) triangles(t, k) = static_cast<int>(s.triangles[3 * t + k]);
  }
  constexpr int joints = 30;
  WeightMatrix weights = WeightMatrix::Zero(n, joints);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < joints; ++j) {
      const float x = unit(random);
      weights(i, j) = x > 0.7f ? x : x * 1e-4f;
    }
    weights.row(i) /= weights.row(i).sum();
  }
  const std::vector<int> part_of(static_cast<std::size_t>(n), 0);
  std::vector<int> welded_of(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) welded_of[i] = i;
  WeightStats from_triangles, from_edges;
  const Skin a = limited_skin(weights, triangles, part_of, welded_of, from_triangles, 1);
  const Skin b = limited_skin(weights, unique_edges(triangles), part_of, welded_of, from_edges, 2);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(from_triangles.max_dropped, from_edges.max_dropped);
  EXPECT_EQ(from_triangles.mean_dropped, from_edges.mean_dropped);
  EXPECT_EQ(from_triangles.vertices_with_more_than_4, from_edges.vertices_with_more_than_4);
  EXPECT_EQ(from_triangles.vertices_over_limit, from_edges.vertices_over_limit);
  EXPECT_GT(from_triangles.vertices_over_limit, 0);
  // Each vertex keeps its 8 largest, largest first, renormalized.
  for (int i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (int k = 0; k < max_influences; ++k) {
      sum += a.weights[i][k];
      if (k > 0) {
        EXPECT_LE(a.weights[i][k], a.weights[i][k - 1]);
      }
    }
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace posable::rigging
