// The CPU reference skinning (scene::skin_mesh): basic properties of LBS and DQS. The render
// tests check GPU skinning against it.

#include <gtest/gtest.h>

#include <scene/pose.h>
#include <scene/skinning.h>
#include <array>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tube_model.h"

namespace posable {
namespace {

using scene::SkinningMethod;

constexpr SkinningMethod methods[] = {SkinningMethod::Linear, SkinningMethod::DualQuaternion};

float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, glm::length(a[i] - b[i]));
  return worst;
}

TEST(CpuSkinning, IdentityPaletteLeavesTheMeshUnchanged) {
  const scene::Model model = scene::testing::make_tube_model();
  const scene::Mesh& mesh = model.meshes[0];
  const std::vector<glm::mat4> palette(3, glm::mat4(1.0f));
  for (SkinningMethod method : methods) {
    const scene::SkinnedVertices out = scene::skin_mesh(mesh, palette, method);
    EXPECT_LT(max_distance(out.positions, mesh.positions), 1e-6f);
    EXPECT_LT(max_distance(out.normals, mesh.normals), 1e-6f);
  }
}

TEST(CpuSkinning, RestPosePaletteLeavesTheMeshUnchanged) {
  const scene::Model model = scene::testing::make_tube_model();
  const auto palette = scene::skinning_palette(model.skeleton, scene::rest_pose(model.skeleton));
  for (SkinningMethod method : methods) {
    const scene::SkinnedVertices out = scene::skin_mesh(model.meshes[0], palette, method);
    EXPECT_LT(max_distance(out.positions, model.meshes[0].positions), 1e-6f);
  }
}

TEST(CpuSkinning, PureTranslationMovesEveryVertexExactly) {
  const scene::Model model = scene::testing::make_tube_model();
  const scene::Mesh& mesh = model.meshes[0];
  const glm::vec3 t(0.25f, -1.5f, 3.0f);
  const std::vector<glm::mat4> palette(3, glm::translate(glm::mat4(1.0f), t));
  for (SkinningMethod method : methods) {
    const scene::SkinnedVertices out = scene::skin_mesh(mesh, palette, method);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      EXPECT_LT(glm::length(out.positions[v] - (mesh.positions[v] + t)), 1e-5f);
      EXPECT_LT(glm::length(out.normals[v] - mesh.normals[v]), 1e-6f);
    }
  }
}

TEST(CpuSkinning, SingleInfluenceIsTheRigidTransformForBothMethods) {
  scene::Mesh mesh;
  mesh.positions = {{1.0f, 2.0f, 3.0f}, {-0.5f, 0.0f, 0.25f}};
  mesh.normals = {{0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}};
  mesh.joints = {{1, 0, 0, 0}, {1, 0, 0, 0}};
  mesh.weights = {{1.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}};
  glm::mat4 m = glm::mat4_cast(glm::angleAxis(1.1f, glm::normalize(glm::vec3(1, 2, 3))));
  m[3] = glm::vec4(0.3f, -0.2f, 0.9f, 1.0f);
  const std::vector<glm::mat4> palette = {glm::mat4(1.0f), m};
  for (SkinningMethod method : methods) {
    const scene::SkinnedVertices out = scene::skin_mesh(mesh, palette, method);
    for (std::size_t v = 0; v < 2; ++v) {
      EXPECT_LT(glm::length(out.positions[v] - glm::vec3(m * glm::vec4(mesh.positions[v], 1.0f))),
                1e-5f);
      EXPECT_LT(glm::length(out.normals[v] - glm::mat3(m) * mesh.normals[v]), 1e-5f);
    }
  }
}

TEST(CpuSkinning, TheSecondSetOfFourInfluencesBlendsLikeTheFirst) {
  // 8 influences in two sets of 4 skin as the same 8 would in one list: 6 translations of
  // weights that sum to 1 across both sets move the vertex by their weighted mean.
  scene::Mesh mesh;
  mesh.positions = {{0.5f, 1.0f, -0.25f}};
  mesh.normals = {{0.0f, 1.0f, 0.0f}};
  mesh.joints = {{0, 1, 2, 3}};
  mesh.weights = {{0.3f, 0.2f, 0.15f, 0.1f}};
  mesh.joints_1 = {{4, 5, 0, 0}};
  mesh.weights_1 = {{0.15f, 0.1f, 0.0f, 0.0f}};
  ASSERT_TRUE(mesh.has_second_influences());
  std::vector<glm::mat4> palette;
  glm::vec3 expected = mesh.positions[0];
  const std::array<float, 6> w = {0.3f, 0.2f, 0.15f, 0.1f, 0.15f, 0.1f};
  for (int j = 0; j < 6; ++j) {
    const glm::vec3 t(0.1f * static_cast<float>(j), -0.05f * static_cast<float>(j * j), 0.2f);
    palette.push_back(glm::translate(glm::mat4(1.0f), t));
    expected += w[static_cast<std::size_t>(j)] * t;
  }
  for (SkinningMethod method : methods) {
    const scene::SkinnedVertices out = scene::skin_mesh(mesh, palette, method);
    EXPECT_LT(glm::length(out.positions[0] - expected), 1e-5f);
    EXPECT_LT(glm::length(out.normals[0] - mesh.normals[0]), 1e-5f);
  }
  // A second set that is not whole is not read.
  mesh.weights_1.clear();
  EXPECT_FALSE(mesh.has_second_influences());
  const scene::SkinnedVertices four = scene::skin_mesh(mesh, palette, SkinningMethod::Linear);
  EXPECT_GT(glm::length(four.positions[0] - expected), 1e-3f);
}

TEST(CpuSkinning, DualQuaternionsKeepTheTubeRadiusUnderTwist) {
  // A 150-degree twist of the middle joint: LBS pinches the blended ring towards the axis (the
  // candy-wrapper artefact), DQS keeps it on the tube's radius.
  scene::Model model = scene::testing::make_tube_model();
  scene::Pose pose = scene::rest_pose(model.skeleton);
  pose.local[1].rotation = glm::angleAxis(glm::radians(150.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  const auto palette = scene::skinning_palette(model.skeleton, pose);
  const scene::Mesh& mesh = model.meshes[0];
  float lbs_min = 1.0f;
  float dqs_min = 1.0f;
  const auto lbs = scene::skin_mesh(mesh, palette, SkinningMethod::Linear);
  const auto dqs = scene::skin_mesh(mesh, palette, SkinningMethod::DualQuaternion);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    lbs_min = std::min(lbs_min, glm::length(glm::vec2(lbs.positions[v].x, lbs.positions[v].z)));
    dqs_min = std::min(dqs_min, glm::length(glm::vec2(dqs.positions[v].x, dqs.positions[v].z)));
  }
  EXPECT_LT(lbs_min, 0.15f);
  EXPECT_NEAR(dqs_min, 0.3f, 1e-4f);
}

TEST(CpuSkinning, UnskinnedMeshAndBadJointIndicesAreSafe) {
  scene::Mesh mesh;
  mesh.positions = {{1.0f, 0.0f, 0.0f}};
  const auto out = scene::skin_mesh(mesh, {glm::mat4(2.0f)}, SkinningMethod::Linear);
  EXPECT_EQ(out.positions, mesh.positions);
  mesh.joints = {{7, 0, 0, 0}};
  mesh.weights = {{0.5f, 0.5f, 0.0f, 0.0f}};
  const glm::mat4 t = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 0.0f));
  for (SkinningMethod method : methods) {
    const auto skinned = scene::skin_mesh(mesh, {t}, method);
    ASSERT_EQ(skinned.positions.size(), 1u);
    EXPECT_TRUE(std::isfinite(skinned.positions[0].y));
  }
}

}  // namespace
}  // namespace posable
