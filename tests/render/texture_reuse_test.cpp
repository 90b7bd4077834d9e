// A re-rig uploads a copy of the model that shares its images: the renderer keeps the textures it
// made of those very pixels and draws the same picture, and sends a texture again only for new
// pixels or a new sampler.
#include <gtest/gtest.h>

#include "render_test_support.h"

namespace posable::render::testing {
namespace {

std::vector<std::uint8_t> shot(Renderer& renderer, const scene::Model& model) {
  EXPECT_EQ(renderer.set_palette(
                scene::skinning_palette(model.skeleton, scene::rest_pose(model.skeleton))),
            "");
  FrameParams params;
  params.camera = look_at_camera({0.0f, 1.0f, 4.2f}, {0.0f, 1.0f, 0.0f},
                                 {300.0f, 300.0f, 159.5f, 119.5f, 320, 240}, {{320, 240}, 0});
  params.clear_color = {0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<std::uint8_t> rgba;
  EXPECT_EQ(renderer.draw_to_image(params, rgba), "");
  return rgba;
}

TEST(TextureReuse, ACopyOfTheModelKeepsItsTexturesAndLooksTheSame) {
  Gpu gpu = make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  const scene::Model tube = make_tube_model();
  ASSERT_EQ(tube.textures.size(), 1u);
  ASSERT_EQ(gpu.renderer->upload(tube), "");
  EXPECT_EQ(gpu.renderer->last_upload().textures_sent, 1);
  EXPECT_EQ(gpu.renderer->last_upload().textures_kept, 0);
  const std::vector<std::uint8_t> first = shot(*gpu.renderer, tube);

  const scene::Model copy = tube;  // a re-rig's model
  ASSERT_EQ(gpu.renderer->upload(copy), "");
  EXPECT_EQ(gpu.renderer->last_upload().textures_sent, 0);
  EXPECT_EQ(gpu.renderer->last_upload().textures_kept, 1);
  const std::vector<std::uint8_t> again = shot(*gpu.renderer, copy);
  EXPECT_EQ(compare_images(first, again, 0).max_channel_difference, 0);

  // Pixels made anew (though equal) and a changed sampler are sent again.
  scene::Model fresh = tube;
  fresh.images[0].rgba = tube.images[0].rgba.bytes();  // a copy of the vector
  ASSERT_EQ(gpu.renderer->upload(fresh), "");
  EXPECT_EQ(gpu.renderer->last_upload().textures_sent, 1);
  EXPECT_EQ(compare_images(first, shot(*gpu.renderer, fresh), 0).max_channel_difference, 0);
  scene::Model smooth = fresh;
  smooth.samplers[0].mag_filter = 0x2601;  // GL_LINEAR
  ASSERT_EQ(gpu.renderer->upload(smooth), "");
  EXPECT_EQ(gpu.renderer->last_upload().textures_sent, 1);
  EXPECT_EQ(gpu.renderer->last_upload().textures_kept, 0);

  // Other pixels are drawn, not the kept ones.
  scene::Model grey = smooth;
  grey.images[0].rgba = std::vector<std::uint8_t>(tube.images[0].rgba.size(), 40);
  ASSERT_EQ(gpu.renderer->upload(grey), "");
  EXPECT_EQ(gpu.renderer->last_upload().textures_sent, 1);
  EXPECT_GT(compare_images(first, shot(*gpu.renderer, grey), 8).bad_fraction, 0.01);
}

}  // namespace
}  // namespace posable::render::testing
