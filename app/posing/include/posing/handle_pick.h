#pragma once
// Choosing the handle under a finger. Handles are the joints of a skeleton, drawn as spheres of
// scene::handle_radii around their posed positions; the touch target of each is at least a disc
// of a fixed diameter in millimetres on screen, however small the sphere is drawn, so small or
// distant handles stay easy to hit. The drawn radius on screen is camera::projected_size, the same
// the renderer uses. The renderer's own on-screen minimum (FrameParams::handle_min_radius_mm, a few
// millimetres so a handle stays visible) is smaller than this touch target on purpose: a finger
// covers more than the eye needs to see, and drawing 9 mm discs would hide the model.
// Thread-safe: pure functions.

#include <vector>

#include <glm/glm.hpp>

#include <camera/camera.h>
#include <scene/model.h>

namespace posable::posing {

struct PickOptions {
  /// Smallest touch target, as a diameter on screen in millimetres (48 dp / 44 pt is about 9 mm).
  float min_target_mm = 9.0f;
  /// Candidates whose screen distances differ by no more than this many view pixels count as
  /// equally near; the one nearer the camera wins. This resolves handles drawn on top of
  /// each other (one behind another along the touch ray).
  float tie_pixels = 1.0f;
  /// Radius of the finger's contact, view pixels (TouchEvent::radius; 0 when unknown). A broad
  /// finger reaches a handle as far as its contact does, up to the width of the smallest target
  /// (a palm or a reported 50 mm must not reach every handle on screen).
  float touch_radius = 0.0f;
};

/// A handle under the finger: the joint, its distance on screen from the touch (view pixels) and
/// its depth along the camera's view axis (metres, positive in front).
struct Pick {
  int joint = -1;  // -1: nothing under the finger
  float screen_distance = 0.0f;
  float depth = 0.0f;
  [[nodiscard]] bool hit() const { return joint >= 0; }
};

/// The handle under `view_pixel`. `globals` are the model-space joint transforms of the current
/// pose (scene::global_transforms); `model_to_world` places the model in the world and must be a
/// similarity (rotation, uniform scale, translation). A handle is a candidate when it lies in
/// front of the near plane and the touch falls within max(drawn radius, min_target_mm / 2, touch
/// radius up to min_target_mm) of its projected centre; among candidates the smallest screen
/// distance wins, then the smallest depth. Returns a Pick with joint -1 when there is none, or when
/// the inputs do not match (globals.size() != skeleton.joints.size()).
Pick pick_handle(const scene::Skeleton& skeleton, const std::vector<glm::mat4>& globals,
                 const glm::mat4& model_to_world, const camera::Camera& camera,
                 const glm::vec2& view_pixel, const PickOptions& options = {});

}  // namespace posable::posing
