// GPU skinning (shaders/skinning.glsl, read back through transform feedback) against the CPU
// reference scene::skin_mesh, on both GL APIs.

#include <gtest/gtest.h>
#include <scene/pose.h>
#include <scene/skinning.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "render_test_support.h"

namespace posable::render {
namespace {

using scene::SkinningMethod;

struct Case {
  ContextApi api;
  SkinningMethod method;
};

class GpuSkinning : public ::testing::TestWithParam<Case> {};

float model_size(const scene::Mesh& mesh) {
  glm::vec3 lo(1e30f);
  glm::vec3 hi(-1e30f);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

void expect_gpu_matches_cpu(Renderer& renderer, const scene::Model& model, const scene::Pose& pose,
                            SkinningMethod method) {
  ASSERT_EQ(renderer.upload(model), "");
  const auto palette = scene::skinning_palette(model.skeleton, pose);
  ASSERT_EQ(renderer.set_palette(palette), "");
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const scene::Mesh& mesh = model.meshes[m];
    const scene::SkinnedVertices cpu = scene::skin_mesh(mesh, palette, method);
    scene::SkinnedVertices gpu;
    ASSERT_EQ(renderer.read_skinned(static_cast<int>(m), method, gpu), "");
    ASSERT_EQ(gpu.positions.size(), cpu.positions.size());
    const float tolerance = 1e-4f * model_size(mesh);
    float worst = 0.0f;
    float worst_normal = 0.0f;
    for (std::size_t v = 0; v < cpu.positions.size(); ++v) {
      worst = std::max(worst, glm::length(gpu.positions[v] - cpu.positions[v]));
      if (!cpu.normals.empty()) {
        worst_normal = std::max(worst_normal, glm::length(gpu.normals[v] - cpu.normals[v]));
      }
    }
    EXPECT_LE(worst, tolerance) << "mesh " << m;
    EXPECT_LE(worst_normal, 1e-4f) << "mesh " << m;
  }
  EXPECT_EQ(renderer.take_gl_error(), "");
}

TEST_P(GpuSkinning, BentTubeMatchesCpuReference) {
  testing::Gpu gpu = testing::make_gpu(GetParam().api);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  const scene::Model model = testing::make_tube_model();
  expect_gpu_matches_cpu(*gpu.renderer, model, testing::bent_pose(model.skeleton),
                         GetParam().method);
}

TEST_P(GpuSkinning, ThousandJointPaletteMatchesCpuReference) {
  // 1200 joints in a chain, each vertex influenced by 4 scattered joints with random poses:
  // the palette texture must address all of them.
  testing::Gpu gpu = testing::make_gpu(GetParam().api);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  scene::Model model = testing::make_tube_model(40, 30);
  const int joints = 1200;
  model.skeleton.joints.clear();
  for (int j = 0; j < joints; ++j) {
    const float y = 2.0f * static_cast<float>(j) / static_cast<float>(joints - 1);
    model.skeleton.joints.push_back({std::to_string(j), j - 1, {0.0f, y, 0.0f}, 0.01f});
  }
  scene::Mesh& mesh = model.meshes[0];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto base = static_cast<std::uint16_t>((v * 37) % (joints - 4));
    mesh.joints[v] = glm::u16vec4(base, base + 1, static_cast<std::uint16_t>(joints - 1 - base),
                                  static_cast<std::uint16_t>((base * 7) % joints));
    mesh.weights[v] = glm::vec4(0.4f, 0.3f, 0.2f, 0.1f);
  }
  scene::Pose pose = scene::rest_pose(model.skeleton);
  for (int j = 0; j < joints; ++j) {
    const float a = 0.002f * static_cast<float>(j % 17);
    pose.local[static_cast<std::size_t>(j)].rotation =
        glm::angleAxis(a, glm::normalize(glm::vec3(1.0f, 0.3f * static_cast<float>(j % 5), 0.5f)));
  }
  expect_gpu_matches_cpu(*gpu.renderer, model, pose, GetParam().method);
}

TEST_P(GpuSkinning, EightInfluencesMatchCpuReference) {
  // The rig's skin: 8 influences per vertex in two sets of 4, on a bent chain, each vertex
  // blending the 8 joints nearest to it along the tube (the heat weights' shape).
  testing::Gpu gpu = testing::make_gpu(GetParam().api);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  scene::Model model = testing::make_tube_model(40, 30);
  const int joints = 24;
  model.skeleton.joints.clear();
  for (int j = 0; j < joints; ++j) {
    const float y = 2.0f * static_cast<float>(j) / static_cast<float>(joints - 1);
    model.skeleton.joints.push_back({std::to_string(j), j - 1, {0.0f, y, 0.0f}, 0.05f});
  }
  scene::Mesh& mesh = model.meshes[0];
  mesh.joints_1.resize(mesh.positions.size());
  mesh.weights_1.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const float at = mesh.positions[v].y * static_cast<float>(joints - 1) / 2.0f;
    const int first = std::clamp(static_cast<int>(at) - 3, 0, joints - 8);
    float total = 0.0f;
    std::array<float, 8> w{};
    for (int k = 0; k < 8; ++k) {
      w[k] = 1.0f / (1.0f + std::abs(at - static_cast<float>(first + k)));
      total += w[k];
    }
    for (int k = 0; k < 4; ++k) {
      mesh.joints[v][k] = static_cast<std::uint16_t>(first + k);
      mesh.weights[v][k] = w[k] / total;
      mesh.joints_1[v][k] = static_cast<std::uint16_t>(first + 4 + k);
      mesh.weights_1[v][k] = w[4 + k] / total;
    }
  }
  ASSERT_TRUE(mesh.has_second_influences());
  scene::Pose pose = scene::rest_pose(model.skeleton);
  for (int j = 0; j < joints; ++j) {
    pose.local[static_cast<std::size_t>(j)].rotation = glm::angleAxis(
        0.12f, glm::normalize(glm::vec3(1.0f, 0.0f, 0.3f * static_cast<float>(j % 3))));
  }
  expect_gpu_matches_cpu(*gpu.renderer, model, pose, GetParam().method);
  // The second set counts: without it the same pose skins elsewhere.
  const auto palette = scene::skinning_palette(model.skeleton, pose);
  scene::Mesh first_only = mesh;
  first_only.joints_1.clear();
  first_only.weights_1.clear();
  const scene::SkinnedVertices eight = scene::skin_mesh(mesh, palette, GetParam().method);
  const scene::SkinnedVertices four = scene::skin_mesh(first_only, palette, GetParam().method);
  float apart = 0.0f;
  for (std::size_t v = 0; v < eight.positions.size(); ++v) {
    apart = std::max(apart, glm::length(eight.positions[v] - four.positions[v]));
  }
  EXPECT_GT(apart, 1e-2f * model_size(mesh));
}

TEST(RendererErrors, RejectsOutOfRangeJointsInTheSecondSet) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  scene::Model model = testing::make_tube_model();
  scene::Mesh& mesh = model.meshes[0];
  mesh.joints_1.assign(mesh.positions.size(), glm::u16vec4(0));
  mesh.weights_1.assign(mesh.positions.size(), glm::vec4(0.0f));
  mesh.joints_1[5] = glm::u16vec4(0, 11, 0, 0);
  mesh.weights_1[5] = glm::vec4(0.0f, 0.1f, 0.0f, 0.0f);
  const std::string error = gpu.renderer->upload(model);
  EXPECT_NE(error.find("joint 11"), std::string::npos) << error;
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
}

std::string case_name(const ::testing::TestParamInfo<Case>& param_info) {
  const bool gles = param_info.param.api == ContextApi::Gles3;
  const bool linear = param_info.param.method == SkinningMethod::Linear;
  return std::string(gles ? "Gles3" : "Gl33") + std::string(linear ? "Linear" : "DualQuaternion");
}

INSTANTIATE_TEST_SUITE_P(ApisAndMethods, GpuSkinning,
                         ::testing::Values(Case{ContextApi::Gles3, SkinningMethod::Linear},
                                           Case{ContextApi::Gles3, SkinningMethod::DualQuaternion},
                                           Case{ContextApi::Desktop33, SkinningMethod::Linear},
                                           Case{ContextApi::Desktop33,
                                                SkinningMethod::DualQuaternion}),
                         case_name);

TEST(RendererErrors, RejectsOutOfRangeJointsAndWrongPaletteSize) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  scene::Model model = testing::make_tube_model();
  EXPECT_NE(gpu.renderer->set_palette({glm::mat4(1.0f)}), "");
  model.meshes[0].joints[5] = glm::u16vec4(9, 0, 0, 0);
  const std::string error = gpu.renderer->upload(model);
  EXPECT_NE(error.find("joint 9"), std::string::npos) << error;
  model.meshes[0].joints[5] = glm::u16vec4(0);
  model.meshes[0].indices.push_back(100000);
  EXPECT_NE(gpu.renderer->upload(model), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
}

}  // namespace
}  // namespace posable::render
