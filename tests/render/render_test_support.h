#pragma once
// Shared helpers of the render tests: the skinned test tube of the scene tests, an offscreen
// renderer per GL API, and image comparison.

#include <render/offscreen.h>
#include <render/renderer.h>
#include <scene/model.h>
#include <scene/pose.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "../scene/tube_model.h"

namespace posable::render::testing {

// The skinned tube and its bent pose (tests/scene/tube_model.h).
using scene::testing::bent_pose;
using scene::testing::make_tube_model;

/// A context and a renderer on it, both made for one API.
struct Gpu {
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<Renderer> renderer;
  std::string error;
};
Gpu make_gpu(ContextApi api);

/// A camera at `eye` looking at `target` with +Y up, with the given intrinsics and view.
camera::Camera look_at_camera(const glm::vec3& eye, const glm::vec3& target,
                              const camera::Intrinsics& intrinsics,
                              const camera::DisplayTransform& display);

/// A frame of only the model's handles, on black, through `camera`, each at least
/// `min_radius_px` view pixels in radius (its pixels_per_mm is set to 1).
FrameParams handles_only(const camera::Camera& camera, float min_radius_px);

/// A horizontal gradient with a few coloured bars, RGB8, as a camera image.
std::vector<std::uint8_t> make_background(int width, int height);

struct ImageDiff {
  int max_channel_difference = 0;
  double bad_fraction = 0.0;  // pixels with a channel off by more than the tolerance
};
ImageDiff compare_images(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                         int tolerance);

/// Reads a PNG as RGBA8; false when it cannot.
bool read_png(const std::string& path, std::vector<std::uint8_t>& rgba, int& width, int& height);

}  // namespace posable::render::testing
