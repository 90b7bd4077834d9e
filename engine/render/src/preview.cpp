#include <render/offscreen.h>
#include <render/preview.h>
#include <render/renderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace posable::render {

camera::Camera framing_camera(const glm::vec3& box_min, const glm::vec3& box_max, glm::ivec2 size,
                              float yaw_degrees, float pitch_degrees) {
  camera::Camera camera;
  camera.intrinsics.width = size.x;
  camera.intrinsics.height = size.y;
  // A 40-degree vertical field of view, square pixels, centred principal point.
  const float fy = 0.5f * static_cast<float>(size.y) / std::tan(glm::radians(20.0f));
  camera.intrinsics.fx = fy;
  camera.intrinsics.fy = fy;
  camera.intrinsics.cx = 0.5f * static_cast<float>(size.x) - 0.5f;
  camera.intrinsics.cy = 0.5f * static_cast<float>(size.y) - 0.5f;
  camera.display.view_size = size;
  const glm::vec3 centre = 0.5f * (box_min + box_max);
  const float radius = std::max(0.5f * glm::length(box_max - box_min), 1e-4f);
  const float half_fov = std::atan(0.5f * static_cast<float>(std::min(size.x, size.y)) / fy);
  const float distance = 1.05f * radius / std::sin(half_fov);
  const float yaw = glm::radians(yaw_degrees);
  const float pitch = glm::radians(pitch_degrees);
  const glm::vec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                       std::cos(yaw) * std::cos(pitch));
  const glm::vec3 eye = centre + distance * back;
  const glm::vec3 z = back;  // the camera looks down -Z
  const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), z));
  const glm::vec3 y = glm::cross(z, x);
  camera.camera_to_world =
      glm::mat4(glm::vec4(x, 0.0f), glm::vec4(y, 0.0f), glm::vec4(z, 0.0f), glm::vec4(eye, 1.0f));
  camera.near_plane = std::max(distance - 2.0f * radius, distance * 0.01f);
  camera.far_plane = distance + 4.0f * radius;
  return camera;
}

std::string render_rig_preview(const scene::Model& model, const std::string& png_path, int width,
                               int height, const PreviewOptions& options) {
  if (width <= 1 || height <= 0 || width > 16384 || height > 16384) {
    return "cannot render " + png_path + ": bad size " + std::to_string(width) + "x" +
           std::to_string(height);
  }
  if (model.vertex_count() == 0) {
    return "cannot render " + png_path + ": model '" + model.name + "' has no vertices";
  }
  std::string error;
  auto context = OffscreenContext::create(ContextApi::Gles3, error);
  if (!context) return "cannot render " + png_path + ": " + error;
  std::unique_ptr<Renderer> renderer = Renderer::create(&OffscreenContext::get_proc_address, error);
  if (!renderer) return "cannot render " + png_path + ": " + error;
  if (error = renderer->upload(model); !error.empty())
    return "cannot render " + png_path + ": " + error;
  const bool rigged = !model.skeleton.empty();
  if (rigged && options.pose != nullptr) {
    if (options.pose->local.size() != model.skeleton.joints.size()) {
      return "cannot render " + png_path + ": the pose does not match the skeleton";
    }
    error = renderer->set_palette(scene::skinning_palette(model.skeleton, *options.pose));
    if (!error.empty()) return "cannot render " + png_path + ": " + error;
  }

  const bool split = options.weight_view && rigged;
  const int panel_width = split ? width / 2 : width;
  const auto [box_min, box_max] = renderer->model_bounds();
  FrameParams params;
  params.camera = framing_camera(box_min, box_max, {panel_width, height}, options.yaw_degrees,
                                 options.pitch_degrees);
  params.camera.pixels_per_mm = static_cast<float>(std::min(panel_width, height)) / 120.0f;
  params.draw_handles = options.draw_handles && rigged;
  params.pose_mode = params.draw_handles;
  params.pose_mode_opacity = 0.6f;
  params.skinning = scene::SkinningMethod::DualQuaternion;
  if (options.ground_shadow) params.plane = GroundPlane{glm::vec3(0.0f, box_min.y, 0.0f)};

  std::vector<std::uint8_t> left;
  if (error = renderer->draw_to_image(params, left); !error.empty()) {
    return "cannot render " + png_path + ": " + error;
  }
  if (!split) return write_png(png_path, left, width, height);

  params.shade = ShadeMode::Segmentation;
  params.pose_mode = false;
  params.draw_handles = false;
  std::vector<std::uint8_t> right;
  if (error = renderer->draw_to_image(params, right); !error.empty()) {
    return "cannot render " + png_path + ": " + error;
  }
  std::vector<std::uint8_t> image(static_cast<std::size_t>(width) * height * 4, 0);
  const auto row = static_cast<std::size_t>(panel_width) * 4;
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    std::uint8_t* dst = image.data() + y * static_cast<std::size_t>(width) * 4;
    std::memcpy(dst, left.data() + y * row, row);
    std::memcpy(dst + row, right.data() + y * row, row);
  }
  // An odd width leaves one column: repeat the last so the image has no black seam.
  if (width % 2 == 1) {
    for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
      std::uint8_t* dst = image.data() + y * static_cast<std::size_t>(width) * 4;
      std::memcpy(dst + 2 * row, dst + 2 * row - 4, 4);
    }
  }
  return write_png(png_path, image, width, height);
}

}  // namespace posable::render
