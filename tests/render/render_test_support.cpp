#include "render_test_support.h"

#include <stb/stb_image.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace posable::render::testing {

namespace {

float smoothstep(float a, float b, float x) {
  const float t = glm::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

scene::Model make_tube_model(int rings, int segments) {
  scene::Model model;
  model.name = "tube";
  scene::Mesh mesh;
  mesh.name = "tube";
  const float pi = 3.14159265358979f;
  for (int r = 0; r < rings; ++r) {
    const float y = 2.0f * static_cast<float>(r) / static_cast<float>(rings - 1);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::cos(phi), 0.0f, std::sin(phi));
      mesh.positions.push_back(glm::vec3(0.3f * n.x, y, 0.3f * n.z));
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(segments), y / 2.0f);
      mesh.colors.emplace_back(1.0f, 0.9f + 0.1f * std::cos(phi), 0.85f, 1.0f);
      const float a = smoothstep(0.6f, 1.4f, y);
      const float b = smoothstep(1.5f, 1.95f, y);
      mesh.joints.emplace_back(0, 1, 2, 0);
      mesh.weights.emplace_back(1.0f - a, a * (1.0f - b), a * b, 0.0f);
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto a = static_cast<std::uint32_t>(r * segments + s);
      const auto b = static_cast<std::uint32_t>(r * segments + (s + 1) % segments);
      const auto c = a + static_cast<std::uint32_t>(segments);
      const auto d = b + static_cast<std::uint32_t>(segments);
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  mesh.material = 0;
  model.meshes.push_back(mesh);

  scene::Material material;
  material.name = "checker";
  material.base_color = glm::vec4(0.95f, 0.75f, 0.55f, 1.0f);
  material.base_color_texture.texture = 0;
  model.materials.push_back(material);
  scene::Image image;
  image.name = "checker";
  image.width = 8;
  image.height = 8;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const std::uint8_t v = ((x + y) % 2 == 0) ? 255 : 150;
      image.rgba.insert(image.rgba.end(), {v, v, v, 255});
    }
  }
  model.images.push_back(image);
  scene::Sampler sampler;
  sampler.mag_filter = 0x2600;  // GL_NEAREST: crisp checks
  sampler.min_filter = 0x2600;
  model.samplers.push_back(sampler);
  model.textures.push_back({0, 0});

  model.skeleton.joints = {{"root", -1, {0.0f, 0.0f, 0.0f}, 0.32f},
                           {"middle", 0, {0.0f, 1.0f, 0.0f}, 0.3f},
                           {"tip", 1, {0.0f, 2.0f, 0.0f}, 0.25f}};
  return model;
}

scene::Pose bent_pose(const scene::Skeleton& skeleton, float bend_degrees) {
  scene::Pose pose = scene::rest_pose(skeleton);
  pose.local[0].translation += glm::vec3(0.1f, -0.05f, 0.2f);
  pose.local[0].rotation = glm::angleAxis(glm::radians(15.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  pose.local[1].rotation = glm::angleAxis(glm::radians(bend_degrees), glm::vec3(0.0f, 0.0f, 1.0f));
  pose.local[2].rotation = glm::angleAxis(glm::radians(120.0f), glm::vec3(0.0f, 1.0f, 0.0f)) *
                           glm::angleAxis(glm::radians(25.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  return pose;
}

Gpu make_gpu(ContextApi api) {
  Gpu gpu;
  gpu.context = OffscreenContext::create(api, gpu.error);
  if (!gpu.context) return gpu;
  gpu.renderer = Renderer::create(&OffscreenContext::get_proc_address, gpu.error);
  return gpu;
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
