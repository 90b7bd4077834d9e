#include <rigging/skeleton.h>

#include <gtest/gtest.h>

#include "shapes.h"

namespace posable::rigging {
namespace {

// Checks the forest properties every skeleton must have.
void expect_forest(const Skeleton& s, const SphereMesh& m, int groups) {
  ASSERT_EQ(s.joints.size(), m.spheres.size());
  int roots = 0;
  for (std::size_t j = 0; j < s.parent.size(); ++j) {
    if (s.parent[j] < 0) {
      ++roots;
    } else {
      EXPECT_LT(s.parent[j], static_cast<int>(j)) << "parents come before children";
      // Every bone is an edge of the sphere mesh.
      const int a = s.sphere_of[j];
      const int b = s.sphere_of[s.parent[j]];
      const std::array<int, 2> e{std::min(a, b), std::max(a, b)};
      EXPECT_TRUE(std::binary_search(m.edges.begin(), m.edges.end(), e));
    }
    EXPECT_EQ(s.joint_of[s.sphere_of[j]], static_cast<int>(j));
  }
  EXPECT_EQ(roots, groups);
  EXPECT_EQ(s.roots, groups);
}

TEST(Skeleton, IsAForestWithOneRootPerGroup) {
  test::Shape shape = test::capsule({0, 0, 0}, 0.2, 1.5, 6, 16);
  shape.append(test::uv_sphere({5, 0, 0}, 0.4, 12, 24));
  PrepareResult p = prepare_mesh(shape.positions, shape.triangles);
  ASSERT_TRUE(p.ok());
  const CollapseHistory history = build_collapse_history(p.mesh);
  ASSERT_EQ(history.min_count(), 2);
  for (int count : {2, 3, 6, 12, 40}) {
    const SphereMesh m = sphere_mesh_at(history, count);
    expect_forest(build_skeleton(m), m, 2);
  }
}

TEST(Skeleton, RootIsTheCentralLargeSphere) {
  SphereMesh m;
  m.spheres = {
      {{-2, 0, 0}, 0.2}, {{-1, 0, 0}, 0.4}, {{0, 0, 0}, 1.0}, {{1, 0, 0}, 0.4}, {{2, 0, 0}, 0.2}};
  m.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  const Skeleton s = build_skeleton(m);
  EXPECT_EQ(s.sphere_of[0], 2);
  expect_forest(s, m, 1);
  // Chains follow the limb: the tips hang off their neighbours, not off the root.
  EXPECT_EQ(s.sphere_of[s.parent[s.joint_of[0]]], 1);
  EXPECT_EQ(s.sphere_of[s.parent[s.joint_of[4]]], 3);
}

// A big sphere at one end (a robot's head, which holds no tip: its face does) does not pull the
// centre the root is chosen by onto itself; the trunk between the limbs is the root.
TEST(Skeleton, ABigHeadIsNotTheRoot) {
  SphereMesh m;
  m.spheres = {{{0, 3, 0}, 0.9},   {{0, 1.2, 0}, 0.5},     {{-0.5, 0, 0}, 0.2},
               {{0.5, 0, 0}, 0.2}, {{-1.2, 1.5, 0}, 0.15}, {{1.2, 1.5, 0}, 0.15}};
  m.edges = {{0, 1}, {1, 2}, {1, 3}, {1, 4}, {1, 5}};
  m.tip_prominence = {0.0, 0.0, 0.3, 0.3, 0.3, 0.3};
  const Skeleton s = build_skeleton(m);
  EXPECT_EQ(s.sphere_of[0], 1);
  expect_forest(s, m, 1);
}

// Where every sphere holds a tip, the body is where the limbs meet, even where its own tip (the
// top of a mantle, a stool's seat) stands out more than the limbs' and the limbs' spheres are
// larger.
TEST(Skeleton, WhereEverySphereHoldsATipTheRootIsWhereTheLimbsMeet) {
  SphereMesh m;
  m.spheres = {{{0, 0, 0}, 0.3},
               {{1, 0, 0}, 0.35},
               {{-1, 0, 0}, 0.35},
               {{0, 1, 0}, 0.35},
               {{0, -1, 0}, 0.35}};
  m.edges = {{0, 1}, {0, 2}, {0, 3}, {0, 4}};
  m.tip_prominence = {0.5, 0.2, 0.2, 0.2, 0.2};
  const Skeleton s = build_skeleton(m);
  EXPECT_EQ(s.sphere_of[0], 0);
  expect_forest(s, m, 1);
}

TEST(Skeleton, IsDeterministic) {
  const test::Shape shape = test::bent_tube(0.2, 1.0, 8, 12);
  PrepareResult p = prepare_mesh(shape.positions, shape.triangles);
  const SphereMesh m = sphere_mesh_at(build_collapse_history(p.mesh), 9);
  const Skeleton a = build_skeleton(m);
  const Skeleton b = build_skeleton(m);
  EXPECT_EQ(a.parent, b.parent);
  EXPECT_EQ(a.sphere_of, b.sphere_of);
}

}  // namespace
}  // namespace posable::rigging
