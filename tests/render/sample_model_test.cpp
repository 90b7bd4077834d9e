// A real sample model (imported with scene::load_model) with a synthetic skin: GPU skinning
// equals the CPU reference when posed, and the textured model renders without GL errors.

#include <gtest/gtest.h>
#include <scene/import.h>
#include <scene/pose.h>
#include <scene/skinning.h>

#include <algorithm>
#include <glm/gtc/quaternion.hpp>

#include "render_test_support.h"

namespace posable::render {
namespace {

// A chain of `count` joints along the box's longest axis; every vertex gets its 4 nearest
// joints with inverse-distance weights (smooth, overlapping influences like a real skin).
void add_synthetic_skin(scene::Model& model, int count) {
  const auto [lo, hi] = model.bounds();
  const glm::vec3 extent = hi - lo;
  int axis = 0;
  if (extent.y > extent[axis]) axis = 1;
  if (extent.z > extent[axis]) axis = 2;
  const glm::vec3 centre = 0.5f * (lo + hi);
  for (int j = 0; j < count; ++j) {
    glm::vec3 p = centre;
    p[axis] = lo[axis] + extent[axis] * (static_cast<float>(j) + 0.5f) / static_cast<float>(count);
    model.skeleton.joints.push_back({std::to_string(j), j - 1, p, 0.1f * extent[axis]});
  }
  for (scene::Mesh& m : model.meshes) {
    m.joints.assign(m.positions.size(), glm::u16vec4(0));
    m.weights.assign(m.positions.size(), glm::vec4(0.0f));
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      std::vector<std::pair<float, int>> near;
      near.reserve(static_cast<std::size_t>(count));
      for (int j = 0; j < count; ++j) {
        near.emplace_back(
            glm::length(m.positions[v] -
                        model.skeleton.joints[static_cast<std::size_t>(j)].rest_position),
            j);
      }
      std::sort(near.begin(), near.end());
      float total = 0.0f;
      for (int i = 0; i < 4; ++i) {
        const float w = 1.0f / (near[static_cast<std::size_t>(i)].first + 1e-3f * extent[axis]);
        m.joints[v][i] = static_cast<std::uint16_t>(near[static_cast<std::size_t>(i)].second);
        m.weights[v][i] = w;
        total += w;
      }
      m.weights[v] /= total;
    }
  }
}

TEST(SampleModel, PosedFoxSkinsTheSameOnGpuAndCpu) {
  scene::LoadResult loaded = scene::load_model(std::string(POSABLE_TEST_DATA) + "/meshes/fox.glb");
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  scene::Model& model = loaded.model;
  add_synthetic_skin(model, 6);
  scene::Pose pose = scene::rest_pose(model.skeleton);
  for (std::size_t j = 1; j < pose.local.size(); ++j) {
    pose.local[j].rotation = glm::angleAxis(glm::radians(25.0f * static_cast<float>(j)),
                                            glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f)));
  }
  const auto palette = scene::skinning_palette(model.skeleton, pose);
  const auto [lo, hi] = [&] {
    glm::vec3 a(1e30f);
    glm::vec3 b(-1e30f);
    for (const scene::Mesh& m : model.meshes) {
      for (const glm::vec3& p : m.positions) {
        a = glm::min(a, p);
        b = glm::max(b, p);
      }
    }
    return std::pair(a, b);
  }();
  const float tolerance = 1e-4f * glm::length(hi - lo);

  for (ContextApi api : {ContextApi::Gles3, ContextApi::Desktop33}) {
    testing::Gpu gpu = testing::make_gpu(api);
    ASSERT_TRUE(gpu.renderer) << gpu.error;
    ASSERT_EQ(gpu.renderer->upload(model), "");
    ASSERT_EQ(gpu.renderer->set_palette(palette), "");
    for (scene::SkinningMethod method :
         {scene::SkinningMethod::Linear, scene::SkinningMethod::DualQuaternion}) {
      for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const auto cpu = scene::skin_mesh(model.meshes[m], palette, method);
        scene::SkinnedVertices out;
        ASSERT_EQ(gpu.renderer->read_skinned(static_cast<int>(m), method, out), "");
        float worst = 0.0f;
        for (std::size_t v = 0; v < cpu.positions.size(); ++v) {
          worst = std::max(worst, glm::length(out.positions[v] - cpu.positions[v]));
        }
        EXPECT_LE(worst, tolerance) << "mesh " << m;
      }
    }
    // The textured model draws lit, posed, with handles and shadow, and without GL errors.
    const glm::vec3 centre = 0.5f * (lo + hi);
    FrameParams params;
    params.camera = testing::look_at_camera(
        centre + glm::vec3(0.0f, 0.3f, 1.6f) * glm::length(hi - lo), centre,
        camera::Intrinsics{300.0f, 300.0f, 79.5f, 59.5f, 160, 120}, {{160, 120}, 0});
    params.camera.near_plane = 0.05f * glm::length(hi - lo);
    params.camera.far_plane = 20.0f * glm::length(hi - lo);
    params.plane = GroundPlane{glm::vec3(0.0f, lo.y, 0.0f)};
    params.draw_handles = true;
    std::vector<std::uint8_t> rgba;
    ASSERT_EQ(gpu.renderer->draw_to_image(params, rgba), "");
    EXPECT_EQ(gpu.renderer->take_gl_error(), "");
    int covered = 0;
    for (std::size_t p = 0; p < rgba.size(); p += 4) {
      if (std::abs(rgba[p] - rgba[0]) > 25) ++covered;
    }
    EXPECT_GT(covered, 500);
    if (api == ContextApi::Gles3) {
      write_png(::testing::TempDir() + "posable_fox.png", rgba, 160, 120);
    }
  }
}

}  // namespace
}  // namespace posable::render
