#include <rigging/sphere_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "shapes.h"

namespace posable::rigging {
namespace {

PreparedMesh prepared(const test::Shape& s) {
  PrepareResult r = prepare_mesh(s.positions, s.triangles);
  EXPECT_TRUE(r.ok()) << r.error;
  return std::move(r.mesh);
}

TEST(SphereMesh, FineSphereCollapsesToItself) {
  const Eigen::Vector3d centre(1.0, 2.0, -3.0);
  const double radius = 0.7;
  const PreparedMesh mesh = prepared(test::uv_sphere(centre, radius, 48, 96));
  const CollapseHistory history = build_collapse_history(mesh);
  ASSERT_EQ(history.min_count(), 1);
  const SphereMesh one = sphere_mesh_at(history, 1);
  ASSERT_EQ(one.spheres.size(), 1u);
  const Eigen::Vector3d c = mesh.to_input(one.spheres[0].center);
  const double r = one.spheres[0].radius * mesh.scale;
  EXPECT_LT((c - centre).norm(), 0.01 * radius);
  EXPECT_NEAR(r, radius, 0.01 * radius);
  EXPECT_TRUE(one.edges.empty());
}

// The tips of a capsule are on its two caps: the farthest points from its middle, both standing
// out by half its length. (Distances run along the mesh's edges, which are longer than the
// surface's geodesics and wander off the pole by up to the cap's size.)
TEST(SphereMesh, TheTipsOfACapsuleAreOnItsCaps) {
  const double radius = 0.25;
  const double length = 2.0;
  const PreparedMesh mesh = prepared(test::capsule({0, 0, 0}, radius, length, 12, 32));
  const CollapseHistory history = build_collapse_history(mesh);
  ASSERT_EQ(history.tips.size(), 2u);
  std::vector<double> heights;
  for (const int v : history.tips) {
    heights.push_back(mesh.to_input(mesh.positions.row(v).transpose()).y());
  }
  std::sort(heights.begin(), heights.end());
  EXPECT_LT(heights[0], radius);
  EXPECT_GT(heights[1], length + radius);
  // The sphere holding a pole is where the capsule ends, at every count.
  for (int count : {2, 3, 5}) {
    const SphereMesh level = sphere_mesh_at(history, count);
    int holding = 0;
    for (const double h : level.tip_prominence) holding += h > 0.0 ? 1 : 0;
    EXPECT_EQ(holding, 2) << count;
  }
}

// With no prominence nor length asked for, every maximum of the distance from the middle is a
// tip; above the whole size, none is.
TEST(SphereMesh, TipProminenceBoundsTheTips) {
  const PreparedMesh mesh = prepared(test::capsule({0, 0, 0}, 0.25, 2.0, 12, 32));
  SphereMeshOptions none;
  none.tip_prominence = 2.0;
  EXPECT_TRUE(build_collapse_history(mesh, none).tips.empty());
  SphereMeshOptions all;
  all.tip_prominence = 0.0;
  all.tip_length = 0.0;
  EXPECT_GE(build_collapse_history(mesh, all).tips.size(), 2u);
}

TEST(SphereMesh, CapsuleSpheresLieOnItsAxis) {
  const double radius = 0.25;
  const double length = 2.0;
  const PreparedMesh mesh = prepared(test::capsule({0, 0, 0}, radius, length, 12, 32));
  const CollapseHistory history = build_collapse_history(mesh);
  for (int count : {2, 3, 5, 8}) {
    const SphereMesh level = sphere_mesh_at(history, count);
    ASSERT_EQ(static_cast<int>(level.spheres.size()), count);
    for (const Sphere& s : level.spheres) {
      const Eigen::Vector3d c = mesh.to_input(s.center);
      EXPECT_LT(std::hypot(c.x(), c.z()), 0.01 * (length + 2 * radius)) << count;
      EXPECT_GT(c.y(), -0.01);
      EXPECT_LT(c.y(), length + 2 * radius + 0.01);
      EXPECT_LE(s.radius * mesh.scale, radius * 1.05);  // caps tilt the width rays
    }
    // A chain: count - 1 edges between neighbouring spheres.
    EXPECT_EQ(static_cast<int>(level.edges.size()), count - 1) << count;
  }
}

TEST(SphereMesh, LevelFromHistoryEqualsFreshCollapse) {
  const PreparedMesh mesh = prepared(test::bent_tube(0.2, 1.0, 8, 12));
  const CollapseHistory full = build_collapse_history(mesh);
  for (int count : {1, 4, 10, 37}) {
    SphereMeshOptions options;
    options.stop_at = count;
    const CollapseHistory fresh = build_collapse_history(mesh, options);
    ASSERT_EQ(fresh.min_count(), count);
    const SphereMesh a = sphere_mesh_at(full, count);
    const SphereMesh b = sphere_mesh_at(fresh, count);
    ASSERT_EQ(a.spheres.size(), b.spheres.size());
    for (std::size_t i = 0; i < a.spheres.size(); ++i) {
      EXPECT_EQ(a.spheres[i].center, b.spheres[i].center);
      EXPECT_EQ(a.spheres[i].radius, b.spheres[i].radius);
    }
    EXPECT_EQ(a.edges, b.edges);
    EXPECT_EQ(a.sphere_of, b.sphere_of);
  }
}

TEST(SphereMesh, EveryLevelHasItsCountAndValidSpheres) {
  const PreparedMesh mesh = prepared(test::bent_tube(0.2, 1.0, 6, 10));
  const CollapseHistory history = build_collapse_history(mesh);
  for (int count = history.min_count(); count <= history.max_count(); count += 7) {
    const SphereMesh level = sphere_mesh_at(history, count);
    ASSERT_EQ(static_cast<int>(level.spheres.size()), count);
    for (const Sphere& s : level.spheres) {
      EXPECT_TRUE(s.center.allFinite());
      EXPECT_GE(s.radius, 0.0);
    }
    for (int v : level.sphere_of) {
      EXPECT_GE(v, 0);
      EXPECT_LT(v, count);
    }
  }
  // Counts outside the range are clamped.
  EXPECT_EQ(sphere_mesh_at(history, 0).spheres.size(), 1u);
  EXPECT_EQ(static_cast<int>(sphere_mesh_at(history, 1 << 30).spheres.size()), history.max_count());
}

TEST(SphereMesh, TouchingPartsJoinAndDistantPartsStayApart) {
  // Two boxes almost touching join; a sphere far away stays its own group.
  test::Shape s = test::split_box({0, 0, 0}, {1, 1, 1});
  s.append(test::split_box({1.01, 0, 0}, {2, 1, 1}));
  s.append(test::uv_sphere({8, 0.5, 0.5}, 0.5, 8, 16));
  const PreparedMesh mesh = prepared(s);
  ASSERT_EQ(mesh.part_count, 3);
  const CollapseHistory history = build_collapse_history(mesh);
  EXPECT_GT(history.bridges, 0);
  EXPECT_EQ(history.min_count(), 2);
}

TEST(SphereMesh, EachVertexBridgesToItsNearestVertexOfAnotherPart) {
  // A large sphere with a smaller one beside it and a third beside that: bridges go from the
  // largest part to the others, back, and between the two small ones.
  test::Shape s = test::uv_sphere({0, 0, 0}, 1.0, 32, 64);
  s.append(test::uv_sphere({1.305, 0, 0}, 0.3, 16, 32));
  s.append(test::uv_sphere({1.81, 0.05, 0}, 0.2, 12, 24));
  const PreparedMesh mesh = prepared(s);
  ASSERT_EQ(mesh.part_count, 3);
  const SphereMeshOptions options;
  // Every vertex's nearest vertex of another part within the bridge distance (the lower index
  // among equals), found by comparing all pairs.
  std::vector<std::array<int, 2>> expected = mesh.edges;
  const auto n = static_cast<int>(mesh.positions.rows());
  int bridged_from_largest = 0;
  for (int v = 0; v < n; ++v) {
    int best = -1;
    double best_d2 = options.bridge_distance * options.bridge_distance;
    for (int u = 0; u < n; ++u) {
      if (mesh.part_of[u] == mesh.part_of[v]) continue;
      const double d2 = (mesh.positions.row(u) - mesh.positions.row(v)).squaredNorm();
      if (d2 < best_d2 || (d2 == best_d2 && best >= 0 && u < best)) {
        best = u;
        best_d2 = d2;
      }
    }
    if (best < 0) continue;
    expected.push_back({std::min(v, best), std::max(v, best)});
    bridged_from_largest += mesh.part_of[v] == mesh.part_of[0] ? 1 : 0;
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_GT(bridged_from_largest, 0);

  // The bridges join all three parts, so no gap between groups adds any.
  const CollapseHistory history = build_collapse_history(mesh);
  EXPECT_GT(history.bridges, 0);
  EXPECT_EQ(history.candidates, expected);
}

TEST(SphereMesh, CanBeCancelled) {
  const PreparedMesh mesh = prepared(test::uv_sphere({0, 0, 0}, 1, 48, 96));
  int calls = 0;
  const CollapseHistory history =
      build_collapse_history(mesh, {}, [&](double) { return ++calls < 2; });
  EXPECT_TRUE(history.cancelled);
  EXPECT_LT(history.steps.size(), static_cast<std::size_t>(mesh.positions.rows() - 1));
}

}  // namespace
}  // namespace posable::rigging
