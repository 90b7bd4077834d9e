// Pose mode as a person sees it: the model keeps its own colours, only lighter and see-through, so
// it stays recognisable, and its handles (all of one size, the root marked by colour) leave most
// of it in sight.
#include <gtest/gtest.h>

#include "render_test_support.h"

namespace posable::render::testing {
namespace {

struct Shot {
  std::vector<std::uint8_t> rgba;
  int blue = 0;  // pixels where the model's own blue shows
  double lightness = 0.0;
};

Shot draw(Renderer& renderer, bool pose_mode, float lighten = FrameParams{}.pose_mode_lighten) {
  FrameParams params;
  params.camera = look_at_camera({0.0f, 1.0f, 4.2f}, {0.0f, 1.0f, 0.0f},
                                 {300.0f, 300.0f, 159.5f, 119.5f, 320, 240}, {{320, 240}, 0});
  params.clear_color = {0.0f, 0.0f, 0.0f, 1.0f};
  params.pose_mode = pose_mode;
  params.draw_handles = pose_mode;
  params.pose_mode_lighten = lighten;
  Shot shot;
  EXPECT_EQ(renderer.draw_to_image(params, shot.rgba), "");
  long sum = 0;
  for (std::size_t i = 0; i + 3 < shot.rgba.size(); i += 4) {
    const int r = shot.rgba[i], g = shot.rgba[i + 1], b = shot.rgba[i + 2];
    if (b > r + 30 && b > g + 30) {
      ++shot.blue;
      sum += r + g + b;
    }
  }
  shot.lightness = shot.blue > 0 ? static_cast<double>(sum) / shot.blue : 0.0;
  return shot;
}

}  // namespace

TEST(PoseMode, KeepsTheModelsColoursLighterAndMostOfItInSight) {
  Gpu gpu = make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  scene::Model tube = make_tube_model();
  tube.materials.at(0).base_color = {0.05f, 0.12f, 0.6f, 1.0f};  // a dark blue model
  tube.materials.at(0).base_color_texture = {};
  for (scene::Mesh& mesh : tube.meshes) {
    for (glm::vec4& c : mesh.colors) c = glm::vec4(1.0f);
  }
  ASSERT_EQ(gpu.renderer->upload(tube), "");
  ASSERT_EQ(gpu.renderer->set_palette(
                scene::skinning_palette(tube.skeleton, scene::rest_pose(tube.skeleton))),
            "");
  const Shot lit = draw(*gpu.renderer, false);
  const Shot posing = draw(*gpu.renderer, true);
  const Shot see_through = draw(*gpu.renderer, true, 0.0f);
  ASSERT_GT(lit.blue, 2000);
  // Its own hue, lighter than it would be merely see-through: a dark model still reads.
  EXPECT_GT(posing.lightness, see_through.lightness + 30.0);
  // The handles cover little of it.
  EXPECT_GT(posing.blue, static_cast<int>(0.75 * lit.blue));
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
}

}  // namespace posable::render::testing
