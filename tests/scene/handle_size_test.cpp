// Handle sizes: a shrunk sphere, never more than a small share of the skeleton, the same for the
// root as for any other joint of its size.
#include <gtest/gtest.h>
#include <scene/handle_size.h>

namespace posable::scene {

TEST(HandleSize, ShrinksSpheresAndCapsTheBigOnes) {
  Skeleton s;
  s.joints.push_back({"body", -1, {0.0f, 0.0f, 0.0f}, 0.5f});  // a big body sphere, the root
  s.joints.push_back({"leg", 0, {1.0f, 0.0f, 0.0f}, 0.02f});
  s.joints.push_back({"tail", 0, {-2.0f, 0.0f, 0.0f}, 0.08f});
  const std::vector<float> r = handle_radii(s);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_FLOAT_EQ(r[1], handle_shrink * 0.02f);
  // The box of the spheres runs from (-2.08, -0.5, -0.5) to (1.02, 0.5, 0.5).
  const float cap = handle_cap * glm::length(glm::vec3(3.1f, 1.0f, 1.0f));
  EXPECT_NEAR(r[0], cap, 1e-6f);
  EXPECT_NEAR(r[2], std::min(handle_shrink * 0.08f, cap), 1e-6f);
  EXPECT_LT(r[0], 0.25f * 0.5f) << "the root's handle would hide the body";
  EXPECT_TRUE(handle_radii({}).empty());
}

}  // namespace posable::scene
