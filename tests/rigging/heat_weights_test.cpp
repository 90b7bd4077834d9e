#include <rigging/heat_weights.h>

#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include <rigging/skeleton.h>

#include "shapes.h"

namespace posable::rigging {
namespace {

void expect_partition_of_unity(const HeatWeights& h) {
  ASSERT_TRUE(h.ok()) << h.error;
  for (Eigen::Index i = 0; i < h.weights.rows(); ++i) {
    EXPECT_GE(h.weights.row(i).minCoeff(), 0.0f);
    EXPECT_NEAR(h.weights.row(i).cast<double>().sum(), 1.0, 1e-6) << i;
  }
}

// Bones at the spheres of the sphere mesh with `count` spheres.
std::vector<Sphere> bones_at(const PreparedMesh& mesh, int count) {
  const SphereMesh m = sphere_mesh_at(build_collapse_history(mesh), count);
  return build_skeleton(m).joints;
}

TEST(HeatWeights, PartitionOfUnityOnShapes) {
  test::Shape parts = test::split_box({0, 0, 0}, {1, 1, 1});
  parts.append(test::split_box({1, 0, 0}, {2, 1, 1}));
  parts.append(test::uv_sphere({6, 0.5, 0.5}, 0.5, 10, 20));
  for (const test::Shape& s :
       {test::uv_sphere({0, 0, 0}, 1, 16, 32), test::capsule({0, 0, 0}, 0.3, 2.0, 8, 24),
        test::bent_tube(0.2, 1.0, 10, 16), parts}) {
    PrepareResult p = prepare_mesh(s.positions, s.triangles);
    ASSERT_TRUE(p.ok());
    HeatSolver solver(p.mesh);
    for (int count : {2, 5, 12}) {
      SCOPED_TRACE(count);
      expect_partition_of_unity(solver.solve(bones_at(p.mesh, count)));
    }
  }
}

TEST(HeatWeights, VertexNextToABoneIsDominatedByIt) {
  const test::Shape s = test::capsule({0, 0, 0}, 0.2, 3.0, 8, 24);
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(p.ok());
  const std::vector<Sphere> bones = bones_at(p.mesh, 6);
  HeatSolver solver(p.mesh);
  const HeatWeights h = solver.solve(bones);
  expect_partition_of_unity(h);
  for (std::size_t j = 0; j < bones.size(); ++j) {
    // The vertex closest to the bone's surface.
    Eigen::Index best = 0;
    double gap = 1e300;
    for (Eigen::Index i = 0; i < p.mesh.positions.rows(); ++i) {
      const double g = std::abs((p.mesh.positions.row(i).transpose() - bones[j].center).norm() -
                                bones[j].radius);
      if (g < gap) {
        gap = g;
        best = i;
      }
    }
    Eigen::Index argmax = 0;
    h.weights.row(best).maxCoeff(&argmax);
    EXPECT_EQ(argmax, static_cast<Eigen::Index>(j));
    EXPECT_GT(h.weights(best, static_cast<Eigen::Index>(j)), 0.5f);
  }
}

TEST(HeatWeights, HalvesOfABentLimbFollowTheirOwnBone) {
  const double leg = 1.0;
  const test::Shape s = test::bent_tube(0.15, leg, 16, 16);
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(p.ok());
  const PreparedMesh& m = p.mesh;
  // One bone in the middle of each leg, in normalized coordinates.
  const auto normalized = [&](const Eigen::Vector3d& x) {
    return ((x - m.center) / m.scale).eval();
  };
  const std::vector<Sphere> bones = {{normalized({0.5 * leg, 0, 0}), 0.15 / m.scale},
                                     {normalized({leg, 0.5 * leg, 0}), 0.15 / m.scale}};
  HeatSolver solver(m);
  const HeatWeights h = solver.solve(bones);
  expect_partition_of_unity(h);
  int checked = 0;
  for (Eigen::Index i = 0; i < m.positions.rows(); ++i) {
    const Eigen::Vector3d x = m.to_input(m.positions.row(i));
    if (x.x() < 0.6 * leg && x.y() < 0.3) {
      EXPECT_GT(h.weights(i, 0), 0.9f) << x.transpose();
      ++checked;
    } else if (x.y() > 0.4 * leg && x.x() > 0.7) {
      EXPECT_GT(h.weights(i, 1), 0.9f) << x.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(HeatWeights, PartThatSeesNoBoneFallsBackToTheNearest) {
  // A box with one bone inside, plus a sphere whose inside holds no bone.
  test::Shape s = test::split_box({0, 0, 0}, {1, 1, 1});
  s.append(test::uv_sphere({3, 0.5, 0.5}, 0.5, 10, 20));
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(p.ok());
  const Eigen::Vector3d inside = (Eigen::Vector3d(0.5, 0.5, 0.5) - p.mesh.center) / p.mesh.scale;
  HeatSolver solver(p.mesh);
  const HeatWeights h = solver.solve({{inside, 0.1}});
  expect_partition_of_unity(h);
  EXPECT_GT(h.stats.unseen_vertices, 0);
  EXPECT_EQ(h.stats.unseen_parts, 1);
}

TEST(HeatWeights, ALimbPushedIntoTheBodySeesTheBodysBoneThroughIt) {
  // A bar pushed halfway into a ball, as modelled figures push arms into bodies: two closed
  // shells that overlap. The ball's centre is in sight of every vertex through the inside of
  // the union, though the ball's surface (or the bar's end inside it) is in the way.
  test::Shape s = test::uv_sphere({0, 0, 0}, 1.0, 16, 32);
  s.append(test::split_box({0.5, -0.3, -0.3}, {3.0, 0.3, 0.3}));
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p.mesh.part_count, 2);
  const Eigen::Vector3d centre = -p.mesh.center / p.mesh.scale;
  HeatSolver solver(p.mesh);
  const HeatWeights h = solver.solve({{centre, 0.05}});
  expect_partition_of_unity(h);
  EXPECT_EQ(h.stats.unseen_vertices, 0);
}

TEST(HeatWeights, AVertexThatSeesNoJointSeesTheBoneBetweenThem) {
  // A limb with a joint at each end and two hollows inside, one on the way from a vertex at the
  // middle of the side to each joint: the vertex sees neither joint but sees the bone between
  // them, and is shared by the two (Baran and Popović test visibility to bone segments).
  test::Shape s = test::capsule({0, 0, 0}, 0.5, 4.0, 8, 24);
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.25, 1.5, 0), Eigen::Vector3d(0.25, 3.5, 0)}) {
    test::Shape hollow = test::uv_sphere(at, 0.12, 8, 16);
    for (std::size_t t = 0; t + 2 < hollow.triangles.size(); t += 3) {
      std::swap(hollow.triangles[t + 1], hollow.triangles[t + 2]);  // facing into the hollow
    }
    s.append(hollow);
  }
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(p.ok());
  const auto normalized = [&](const Eigen::Vector3d& x) {
    return ((x - p.mesh.center) / p.mesh.scale).eval();
  };
  const std::vector<Sphere> bones = {{normalized({0, 0.5, 0}), 0.02},
                                     {normalized({0, 4.5, 0}), 0.02}};
  Eigen::Index side = 0;
  (p.mesh.positions.rowwise() - normalized({0.5, 2.5, 0}).transpose())
      .rowwise()
      .squaredNorm()
      .minCoeff(&side);
  HeatSolver solver(p.mesh);
  const HeatWeights points = solver.solve(bones);
  const HeatWeights segments = solver.solve(bones, {-1, 0});
  expect_partition_of_unity(segments);
  // Without the segment, the vertex sees nothing and reaches a seen neighbour along the surface.
  EXPECT_LT(segments.stats.unseen_vertices + segments.stats.reached_vertices,
            points.stats.unseen_vertices + points.stats.reached_vertices);
  EXPECT_NEAR(segments.weights(side, 0), 0.5, 0.1);
  EXPECT_NEAR(segments.weights(side, 1), 0.5, 0.1);
}

TEST(HeatWeights, SolverIsReusableAcrossBoneSets) {
  const test::Shape s = test::capsule({0, 0, 0}, 0.3, 2.0, 8, 24);
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  HeatSolver reused(p.mesh);
  reused.solve(bones_at(p.mesh, 7));
  const HeatWeights again = reused.solve(bones_at(p.mesh, 4));
  HeatSolver fresh(p.mesh);
  const HeatWeights once = fresh.solve(bones_at(p.mesh, 4));
  EXPECT_EQ(again.weights, once.weights);
}

// Solves the bones of a 40-sphere rig of a bent tube and a sphere (over 2048 vertices, so that the
// elimination tree is split, and more than 16 bones, so that blocks of every width are solved)
// under each of the variants `variants_for` gives for its vertex count, and expects the same
// weights, bit for bit.
void expect_same_weights(
    const std::function<std::vector<HeatOptions>(double vertices)>& variants_for) {
  test::Shape s = test::bent_tube(0.2, 1.0, 40, 48);
  s.append(test::uv_sphere({0.3, 1.4, 0}, 0.25, 24, 48));
  PrepareResult p = prepare_mesh(s.positions, s.triangles);
  ASSERT_TRUE(p.ok()) << p.error;
  ASSERT_GT(p.mesh.positions.rows(), 2048);
  const std::vector<HeatOptions> variants =
      variants_for(static_cast<double>(p.mesh.positions.rows()));
  const SphereMesh m = sphere_mesh_at(build_collapse_history(p.mesh), 40);
  const Skeleton skeleton = build_skeleton(m);
  ASSERT_GT(skeleton.joints.size(), 16u);
  std::vector<HeatWeights> all;
  for (const HeatOptions& options : variants) {
    const HeatSolver solver(p.mesh, options);
    all.push_back(solver.solve(skeleton.joints, skeleton.parent));
    ASSERT_TRUE(all.back().ok()) << all.back().error;
  }
  for (const HeatWeights& h : all) {
    EXPECT_EQ(h.weights, all[0].weights);  // bit for bit
    EXPECT_EQ(h.stats.min_weight, all[0].stats.min_weight);
    EXPECT_EQ(h.stats.max_sum_error, all[0].stats.max_sum_error);
  }
}

void expect_same_weights(const std::vector<HeatOptions>& variants) {
  expect_same_weights([&](double) { return variants; });
}

TEST(HeatWeights, SameWeightsOnAnyThreadsAndWorkspaceBudget) {
  // A workspace per thread of 16 columns of doubles a vertex, of 8 (the budget just holds them,
  // not 16), of 4, and none (each block is then solved on every thread over the subtrees).
  expect_same_weights([](double vertices) {
    std::vector<HeatOptions> variants;
    for (int threads : {1, 2, 3}) {
      const double per_column = threads * vertices * sizeof(double);
      for (double budget : {1e12, 8 * per_column, 4 * per_column, 0.0}) {
        HeatOptions options;
        options.threads = threads;
        options.solve_workspace_bytes = budget;
        variants.push_back(options);
      }
    }
    return variants;
  });
}

TEST(HeatWeights, SameWeightsInVectorsOfAnyWidth) {
  // The factorization, the solves and the scaling in vectors of 2 doubles (as on phones), 4 and
  // 8, where this processor has them: every operation is lane by lane, so the weights are the
  // same bits.
  std::vector<HeatOptions> variants;
  for (int lanes : {2, 4, 8, 0}) {
    for (int threads : {1, 2}) {
      HeatOptions options;
      options.threads = threads;
      options.vector_lanes = lanes;
      variants.push_back(options);
    }
  }
  expect_same_weights(variants);
}

}  // namespace
}  // namespace posable::rigging
