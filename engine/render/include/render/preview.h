#pragma once
// One call that renders a model to a PNG without any window: the rigged model with its handles
// next to its bone-segmentation weight view, from a default camera that frames the model. Used by
// `posable-rig --render OUT.png`.
//
// Threads: creates, uses and destroys its own EGL context on the calling thread; call it from a
// thread with no GL context current (or one whose context may be replaced).

#include <camera/camera.h>
#include <scene/model.h>
#include <scene/pose.h>

#include <string>

namespace posable::render {

struct PreviewOptions {
  bool draw_handles = true;
  bool weight_view = true;  // right half: bone segmentation colours (needs a skeleton)
  bool ground_shadow = true;
  float yaw_degrees = 30.0f;          // camera azimuth around the model's up (+Y) axis
  float pitch_degrees = 20.0f;        // camera elevation
  const scene::Pose* pose = nullptr;  // none: the rest pose
};

/// Renders `model` to `png_path` (width x height pixels in all; with the weight view each half is
/// width/2 wide). Returns "" on success, else a message naming the problem (no GL context, empty
/// model, bad size, unwritable path). The file is written atomically.
std::string render_rig_preview(const scene::Model& model, const std::string& png_path, int width,
                               int height, const PreviewOptions& options = {});

/// The default camera for a view of `size` pixels that looks at a bounding box (model units)
/// from the given azimuth and elevation, fitting the box's bounding sphere with a margin.
camera::Camera framing_camera(const glm::vec3& box_min, const glm::vec3& box_max, glm::ivec2 size,
                              float yaw_degrees, float pitch_degrees);

}  // namespace posable::render
