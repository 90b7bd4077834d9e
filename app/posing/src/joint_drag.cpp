#include <posing/joint_drag.h>

#include <cassert>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

namespace posable::posing {

glm::vec3 joint_world_position(const std::vector<glm::mat4>& globals,
                               const glm::mat4& model_to_world, int joint) {
  return glm::vec3(model_to_world * globals[static_cast<std::size_t>(joint)][3]);
}

int rotation_pivot(const scene::Skeleton& skeleton, int joint) {
  const int parent = skeleton.joints[static_cast<std::size_t>(joint)].parent;
  return parent < 0 ? joint : parent;
}

glm::vec3 towards_camera(const camera::Camera& camera) {
  return glm::normalize(glm::vec3(camera.camera_to_world[2]));
}

glm::vec3 view_direction(const camera::Camera& camera) { return -towards_camera(camera); }

float swept_angle(const glm::vec2& pivot, const glm::vec2& from, const glm::vec2& to) {
  // View pixels have +y down; flip y so that counter-clockwise on screen is positive.
  const glm::vec2 a(from.x - pivot.x, pivot.y - from.y);
  const glm::vec2 b(to.x - pivot.x, pivot.y - to.y);
  if ((a.x == 0.0f && a.y == 0.0f) || (b.x == 0.0f && b.y == 0.0f)) return 0.0f;
  const float cross = a.x * b.y - a.y * b.x;
  const float dot = a.x * b.x + a.y * b.y;
  float angle = std::atan2(cross, dot);
  if (angle <= -std::numbers::pi_v<float>) angle = std::numbers::pi_v<float>;
  return angle;
}

void translate_joint(const scene::Skeleton& skeleton, const std::vector<glm::mat4>& globals,
                     const glm::mat4& model_to_world, int joint, const glm::vec3& world_position,
                     scene::Pose& pose) {
  const auto j = static_cast<std::size_t>(joint);
  assert(j < skeleton.joints.size() && pose.local.size() == skeleton.joints.size() &&
         globals.size() == skeleton.joints.size());
  const glm::vec4 model = glm::inverse(model_to_world) * glm::vec4(world_position, 1.0f);
  const int parent = skeleton.joints[j].parent;
  // Only the translation moves, so the rotation keeps its exact bits.
  pose.local[j].translation =
      parent < 0 ? glm::vec3(model)
                 : glm::vec3(glm::inverse(globals[static_cast<std::size_t>(parent)]) * model);
}

void rotate_joint(const scene::Skeleton& skeleton, const std::vector<glm::mat4>& globals,
                  const glm::mat4& model_to_world, int joint, const glm::vec3& world_axis,
                  float angle, scene::Pose& pose) {
  const auto j = static_cast<std::size_t>(joint);
  assert(j < skeleton.joints.size() && pose.local.size() == skeleton.joints.size() &&
         globals.size() == skeleton.joints.size());
  const glm::vec3 pivot =
      joint_world_position(globals, model_to_world, rotation_pivot(skeleton, joint));
  const glm::mat4 about = glm::translate(glm::mat4(1.0f), pivot) *
                          glm::rotate(glm::mat4(1.0f), angle, world_axis) *
                          glm::translate(glm::mat4(1.0f), -pivot);
  // The world turn seen from the model frame; rigid because model_to_world is a similarity.
  const glm::mat4 in_model = glm::inverse(model_to_world) * about * model_to_world;
  scene::set_global_transform(skeleton, pose, globals, joint, in_model * globals[j]);
}

glm::vec3 drag_target(const camera::Camera& camera, const glm::vec2& view_pixel, float depth) {
  return camera::unproject_from_view(camera, view_pixel, depth);
}

}  // namespace posable::posing
