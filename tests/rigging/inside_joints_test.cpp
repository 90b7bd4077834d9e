// Joints inside the shape: the sphere of a curled arm sits in the hollow of its curl and that of a
// splayed leg beside it, but the joint a limb turns about, and that the heat is seen from, must be
// inside. Checked on the closed one-part creatures at low counts, where the spheres are largest.

#include <gtest/gtest.h>

#include <rigging/rig.h>

#include "creatures.h"
#include "ray_scene.h"

namespace posable::rigging::test {
namespace {

TEST(InsideJoints, EveryJointOfAClosedCreatureIsInsideIt) {
  for (const Creature& c : {biped_with_tiny_arms(), horned_quadruped(), insect(), octopus()}) {
    const int n = c.shape.vertex_count();
    Eigen::MatrixX3d positions(n, 3);
    for (int i = 0; i < n; ++i) positions.row(i) = c.shape.vertex(i);
    const auto t = static_cast<Eigen::Index>(c.shape.triangles.size() / 3);
    Eigen::MatrixX3i triangles(t, 3);
    for (Eigen::Index f = 0; f < t; ++f) {
      for (int k = 0; k < 3; ++k) {
        triangles(f, k) = static_cast<int>(c.shape.triangles[static_cast<std::size_t>(3 * f + k)]);
      }
    }
    const RayScene shape(positions, triangles);
    ASSERT_TRUE(shape.ok()) << shape.error();
    auto made = Rigger::create({c.shape.positions, c.shape.triangles});
    ASSERT_TRUE(made.ok()) << c.name << ": " << made.error;
    for (const int handles : {3, 5, 8, 10, 20}) {
      const RigResult r = made.rigger->rig(handles);
      ASSERT_TRUE(r.ok()) << r.error;
      for (std::size_t j = 0; j < r.rig.position.size(); ++j) {
        EXPECT_EQ(shape.shells_around(r.rig.position[j]), 1)
            << c.name << " at " << handles << " handles: joint " << j << " at "
            << r.rig.position[j].transpose() << " is not inside";
      }
    }
  }
}

}  // namespace
}  // namespace posable::rigging::test
