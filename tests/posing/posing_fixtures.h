#pragma once
// A small known rig and cameras for the posing tests: a chain along +X with a side branch, seen
// by a pinhole camera whose view either shows the image 1:1, crops it by aspect fill, or shows it
// rotated for a phone held in portrait.

#include <cmath>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <camera/camera.h>
#include <posing/joint_drag.h>
#include <posing/pose_editor.h>
#include <scene/model.h>
#include <scene/pose.h>

namespace posable::posing::testing {

// 0 root (0,0,0) -> 1 (0.2,0,0) -> 2 (0.4,0,0); 3 (0.2,0.15,0) hangs off 1.
inline scene::Skeleton chain_rig() {
  scene::Skeleton s;
  s.joints.push_back({"root", -1, {0.0f, 0.0f, 0.0f}, 0.01f});
  s.joints.push_back({"mid", 0, {0.2f, 0.0f, 0.0f}, 0.01f});
  s.joints.push_back({"tip", 1, {0.4f, 0.0f, 0.0f}, 0.01f});
  s.joints.push_back({"side", 1, {0.2f, 0.15f, 0.0f}, 0.01f});
  return s;
}

enum class Fit { Identity, Crop, Portrait };

// A 640x480 sensor with square pixels, 1 m in front of the origin, looking down -Z.
inline camera::Camera camera_at(const glm::vec3& eye, Fit fit = Fit::Identity) {
  camera::Camera c;
  c.camera_to_world = glm::translate(glm::mat4(1.0f), eye);
  c.intrinsics = {500.0f, 500.0f, 319.5f, 239.5f, 640, 480};
  switch (fit) {
    case Fit::Identity:
      c.display = {{640, 480}, 0};
      break;
    case Fit::Crop:  // wider than the image: scaled by 1.25 with the top and bottom cut off
      c.display = {{800, 400}, 0};
      break;
    case Fit::Portrait:  // a phone in portrait shows the landscape sensor turned by 90 degrees
      c.display = {{390, 844}, 90};
      break;
  }
  c.pixels_per_mm = 6.0f;
  return c;
}

inline GestureView view_of(const camera::Camera& camera,
                           const glm::mat4& model_to_world = glm::mat4(1.0f),
                           bool tracking = true) {
  return {camera, model_to_world, tracking};
}

inline glm::vec3 world_of(const PoseEditor& editor, const glm::mat4& model_to_world, int joint) {
  return joint_world_position(editor.globals(), model_to_world, joint);
}

inline glm::vec2 screen_of(const PoseEditor& editor, const GestureView& view, int joint) {
  return glm::vec2(
      camera::project_to_view(view.camera, world_of(editor, view.model_to_world, joint)));
}

inline TouchEvent touch_event(std::int64_t id, TouchPhase phase, glm::vec2 p, double t = 0.0) {
  return {id, phase, p, t};
}

// A point at `radius` pixels from `centre` at `angle` radians counter-clockwise on screen.
inline glm::vec2 on_circle(const glm::vec2& centre, float radius, float angle) {
  return centre + radius * glm::vec2(std::cos(angle), -std::sin(angle));
}

inline float degrees(float radians) { return radians * 180.0f / 3.14159265358979f; }
inline float radians(float degrees) { return degrees * 3.14159265358979f / 180.0f; }

}  // namespace posable::posing::testing
