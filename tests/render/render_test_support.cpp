#include "render_test_support.h"

#include <stb/stb_image.h>

#include <cmath>

namespace posable::render::testing {

Gpu make_gpu(ContextApi api) {
  Gpu gpu;
  gpu.context = OffscreenContext::create(api, gpu.error);
  if (!gpu.context) return gpu;
  gpu.renderer = Renderer::create(&OffscreenContext::get_proc_address, gpu.error);
  return gpu;
}

FrameParams handles_only(const camera::Camera& camera, float min_radius_px) {
  FrameParams params;
  params.camera = camera;
  params.camera.pixels_per_mm = 1.0f;
  params.handle_min_radius_mm = min_radius_px;
  params.clear_color = glm::vec4(0.0f);
  params.draw_model = false;
  params.draw_handles = true;
  return params;
}

camera::Camera look_at_camera(const glm::vec3& eye, const glm::vec3& target,
                              const camera::Intrinsics& intrinsics,
                              const camera::DisplayTransform& display) {
  camera::Camera camera;
  const glm::vec3 z = glm::normalize(eye - target);
  const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), z));
  const glm::vec3 y = glm::cross(z, x);
  camera.camera_to_world =
      glm::mat4(glm::vec4(x, 0.0f), glm::vec4(y, 0.0f), glm::vec4(z, 0.0f), glm::vec4(eye, 1.0f));
  camera.intrinsics = intrinsics;
  camera.display = display;
  camera.near_plane = 0.05f;
  camera.far_plane = 50.0f;
  return camera;
}

std::vector<std::uint8_t> make_background(int width, int height) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
      p[0] = static_cast<std::uint8_t>(40 + 150 * x / width);
      p[1] = static_cast<std::uint8_t>(60 + 120 * y / height);
      p[2] = static_cast<std::uint8_t>(90);
      if ((x / 16) % 5 == 0) p[2] = 200;  // vertical bars show the crop and rotation
      if (y < height / 10) p[0] = 230;    // a red band marks the image's top
    }
  }
  return rgb;
}

ImageDiff compare_images(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                         int tolerance) {
  ImageDiff diff;
  if (a.size() != b.size() || a.empty()) {
    diff.max_channel_difference = 255;
    diff.bad_fraction = 1.0;
    return diff;
  }
  std::size_t bad = 0;
  for (std::size_t p = 0; p < a.size(); p += 4) {
    int worst = 0;
    for (std::size_t c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a[p + c] - b[p + c]));
    diff.max_channel_difference = std::max(diff.max_channel_difference, worst);
    if (worst > tolerance) ++bad;
  }
  diff.bad_fraction = static_cast<double>(bad) / static_cast<double>(a.size() / 4);
  return diff;
}

bool read_png(const std::string& path, std::vector<std::uint8_t>& rgba, int& width, int& height) {
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (data == nullptr) return false;
  rgba.assign(data, data + static_cast<std::size_t>(width) * height * 4);
  stbi_image_free(data);
  return true;
}

}  // namespace posable::render::testing
