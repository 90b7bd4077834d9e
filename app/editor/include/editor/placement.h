#pragma once
// Where a model stands in the world: upright on a horizontal plane, turned about the world's +Y,
// uniformly scaled. Thread-safe: plain data and pure functions.

#include <glm/glm.hpp>

#include <camera/camera.h>
#include <scene/model.h>

namespace posable::editor {

struct Placement {
  glm::vec3 position{0.0f};  // world point under the model's base centre, metres
  float yaw = 0.0f;          // radians about world +Y, counter-clockwise seen from above
  float scale = 1.0f;        // metres per model unit; positive
  bool operator==(const Placement&) const = default;
};

/// The model's base centre in model coordinates: the centre of its bounding box in X and Z at
/// the box's lowest Y. The point that Placement::position puts on the ground.
glm::vec3 base_centre(const scene::Model& model);

/// The model-to-world transform of a placement: translate(position) * rotateY(yaw) *
/// scale(scale) * translate(-base). A similarity, as posing needs.
glm::mat4 placement_matrix(const Placement& placement, const glm::vec3& base);

/// The scale that makes a model's largest bounding-box side `size_metres` long (1 for an empty or
/// flat-to-a-point model).
float fit_scale(const scene::Model& model, float size_metres);

/// How a model is first stood on the ground in front of a camera: at `ground` (world), turned to
/// show the camera a three-quarter view (its front, +Z as in glTF, 35 degrees off the line to the
/// camera; 60 when it is longer along Z than wide, so its length is seen), and sized so that its
/// largest side spans `view_share` of the narrower side of `free_size` (view pixels: the part of
/// the view the model must fit in; zero for the whole view) at its depth (between 3 cm and 2 m),
/// leaving room around it as the camera comes closer. The field is what the view shows, after the
/// display's rotation and crop; the image's own field of view when the camera has no view size.
Placement placement_in_view(const scene::Model& model, const glm::vec3& ground,
                            const camera::Camera& camera, glm::vec2 free_size = {},
                            float view_share = 0.35f);

}  // namespace posable::editor
