#include <rigging/rig.h>

#include <gtest/gtest.h>

#include "shapes.h"

namespace posable::rigging {
namespace {

TEST(Rig, RigsACapsuleInItsOwnCoordinates) {
  const test::Shape s = test::capsule({10, 20, 30}, 0.5, 4.0, 8, 24);
  RiggerResult made = Rigger::create({s.positions, s.triangles});
  ASSERT_TRUE(made.ok()) << made.error;
  const Rigger& rigger = *made.rigger;
  EXPECT_EQ(rigger.min_handles(), 1);
  const RigResult r = rigger.rig(5);
  ASSERT_TRUE(r.ok()) << r.error;
  const Rig& rig = r.rig;
  ASSERT_EQ(rig.position.size(), 5u);
  EXPECT_EQ(rig.report.roots, 1);
  for (std::size_t j = 0; j < rig.position.size(); ++j) {
    EXPECT_LT(std::hypot(rig.position[j].x() - 10, rig.position[j].z() - 30), 0.05);
    EXPECT_GT(rig.radius[j], 0.3);
    EXPECT_LT(rig.parent[j], static_cast<int>(j));
  }
  ASSERT_EQ(rig.weights.size(), static_cast<std::size_t>(s.vertex_count()));
  for (std::size_t v = 0; v < rig.weights.size(); ++v) {
    const auto& w = rig.weights[v];
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0f, 1e-6f);
    EXPECT_GE(w[0], w[1]);
    for (int k = 0; k < 4; ++k) {
      EXPECT_LT(rig.joints[v][k], 5);
      EXPECT_GE(w[k], 0.0f);
    }
  }
}

TEST(Rig, ClampsTheHandleCountAndSaysSo) {
  const test::Shape s = test::uv_sphere({0, 0, 0}, 1, 6, 8);
  RiggerResult made = Rigger::create({s.positions, s.triangles});
  ASSERT_TRUE(made.ok());
  const RigResult r = made.rigger->rig(1000);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.rig.report.handles, made.rigger->max_handles());
  ASSERT_FALSE(r.rig.report.notes.empty());
  EXPECT_NE(r.rig.report.notes[0].find("asked for 1000"), std::string::npos);
}

TEST(Rig, FailsCleanlyOnBadInputAndCancels) {
  const std::vector<float> nan = {0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
  const std::vector<std::uint32_t> tri = {0, 1, 2};
  const RiggerResult bad = Rigger::create({nan, tri});
  EXPECT_FALSE(bad.ok());
  EXPECT_FALSE(bad.error.empty());

  const test::Shape s = test::uv_sphere({0, 0, 0}, 1, 40, 80);
  const RiggerResult cancelled = Rigger::create({s.positions, s.triangles},
                                                [](double f) { return f < 0.3; });
  EXPECT_TRUE(cancelled.cancelled);
  EXPECT_FALSE(cancelled.ok());

  RiggerResult made = Rigger::create({s.positions, s.triangles});
  const RigResult stopped = made.rigger->rig(10, [](double f) { return f < 0.5; });
  EXPECT_TRUE(stopped.cancelled);
}

}  // namespace
}  // namespace posable::rigging
