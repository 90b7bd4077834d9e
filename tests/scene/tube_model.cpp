#include "tube_model.h"

#include <cmath>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>

namespace posable::scene::testing {

namespace {

float smoothstep(float a, float b, float x) {
  const float t = glm::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

Model make_tube_model(int rings, int segments) {
  Model model;
  model.name = "tube";
  Mesh mesh;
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

  Material material;
  material.name = "checker";
  material.base_color = glm::vec4(0.95f, 0.75f, 0.55f, 1.0f);
  material.base_color_texture.texture = 0;
  model.materials.push_back(material);
  Image image;
  image.name = "checker";
  image.width = 8;
  image.height = 8;
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const std::uint8_t v = ((x + y) % 2 == 0) ? 255 : 150;
      rgba.insert(rgba.end(), {v, v, v, 255});
    }
  }
  image.rgba = std::move(rgba);
  model.images.push_back(image);
  Sampler sampler;
  sampler.mag_filter = 0x2600;  // GL_NEAREST: crisp checks
  sampler.min_filter = 0x2600;
  model.samplers.push_back(sampler);
  model.textures.push_back({0, 0});

  model.skeleton.joints = {{"root", -1, {0.0f, 0.0f, 0.0f}, 0.32f},
                           {"middle", 0, {0.0f, 1.0f, 0.0f}, 0.3f},
                           {"tip", 1, {0.0f, 2.0f, 0.0f}, 0.25f}};
  return model;
}

Pose bent_pose(const Skeleton& skeleton, float bend_degrees) {
  Pose pose = rest_pose(skeleton);
  pose.local[0].translation += glm::vec3(0.1f, -0.05f, 0.2f);
  pose.local[0].rotation = glm::angleAxis(glm::radians(15.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  pose.local[1].rotation = glm::angleAxis(glm::radians(bend_degrees), glm::vec3(0.0f, 0.0f, 1.0f));
  pose.local[2].rotation = glm::angleAxis(glm::radians(120.0f), glm::vec3(0.0f, 1.0f, 0.0f)) *
                           glm::angleAxis(glm::radians(25.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  return pose;
}

}  // namespace posable::scene::testing
