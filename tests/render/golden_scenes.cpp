#include "golden_scenes.h"

#include <scene/pose.h>

namespace posable::render::testing {
namespace {

camera::Intrinsics camera_intrinsics() {
  camera::Intrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = 300.0f;
  k.fy = 300.0f;
  k.cx = 161.0f;
  k.cy = 118.0f;
  return k;
}

std::string draw_tube(Renderer& renderer, const FrameParams& params, scene::SkinningMethod method,
                      std::vector<std::uint8_t>& rgba) {
  const scene::Model model = make_tube_model();
  if (std::string e = renderer.upload(model); !e.empty()) return e;
  const auto palette = scene::skinning_palette(model.skeleton, bent_pose(model.skeleton));
  if (std::string e = renderer.set_palette(palette); !e.empty()) return e;
  FrameParams p = params;
  p.skinning = method;
  p.camera.pixels_per_mm = 1.2f;  // a small view: keep the minimum handle size small too
  if (std::string e = renderer.draw_to_image(p, rgba); !e.empty()) return e;
  return renderer.take_gl_error();
}

}  // namespace

std::vector<GoldenScene> golden_scenes() {
  std::vector<GoldenScene> scenes;
  scenes.push_back(
      {"lit_background_shadow", [](Renderer& r, std::vector<std::uint8_t>& rgba, int& w, int& h) {
         static const std::vector<std::uint8_t> background = make_background(320, 240);
         FrameParams p;
         p.camera = look_at_camera({2.2f, 2.0f, 4.2f}, {0.0f, 0.9f, 0.0f}, camera_intrinsics(),
                                   {{200, 150}, 0});
         p.background = ImageView{background.data(), 320, 240, 3};
         p.light.color = glm::vec3(1.0f, 0.95f, 0.85f);
         p.light.intensity = 1.1f;
         p.plane = GroundPlane{};
         p.draw_handles = true;
         w = 200;
         h = 150;
         return draw_tube(r, p, scene::SkinningMethod::DualQuaternion, rgba);
       }});
  scenes.push_back(
      {"segmentation", [](Renderer& r, std::vector<std::uint8_t>& rgba, int& w, int& h) {
         FrameParams p;
         p.camera = look_at_camera({0.5f, 1.2f, 4.5f}, {0.0f, 1.0f, 0.0f}, camera_intrinsics(),
                                   {{160, 160}, 0});
         p.shade = ShadeMode::Segmentation;
         w = 160;
         h = 160;
         return draw_tube(r, p, scene::SkinningMethod::Linear, rgba);
       }});
  scenes.push_back(
      {"heat_pose_mode_rotated", [](Renderer& r, std::vector<std::uint8_t>& rgba, int& w, int& h) {
         static const std::vector<std::uint8_t> background = make_background(320, 240);
         FrameParams p;
         p.camera = look_at_camera({-1.5f, 1.5f, 4.0f}, {0.0f, 1.0f, 0.0f}, camera_intrinsics(),
                                   {{120, 180}, 90});
         p.background = ImageView{background.data(), 320, 240, 3};
         p.shade = ShadeMode::BoneHeat;
         p.heat_joint = 1;
         p.pose_mode = true;
         p.draw_handles = true;
         p.selected_handle = 1;
         p.plane = GroundPlane{};
         w = 120;
         h = 180;
         return draw_tube(r, p, scene::SkinningMethod::DualQuaternion, rgba);
       }});
  return scenes;
}

}  // namespace posable::render::testing
