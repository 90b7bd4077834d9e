#pragma once
// The scenes of the golden-image and API-parity tests.

#include <functional>
#include <string>
#include <vector>

#include "render_test_support.h"

namespace posable::render::testing {

struct GoldenScene {
  std::string name;
  /// Draws the scene with `renderer` into `rgba`; returns an error or "".
  std::function<std::string(Renderer& renderer, std::vector<std::uint8_t>& rgba, int& width,
                            int& height)>
      draw;
};

std::vector<GoldenScene> golden_scenes();

}  // namespace posable::render::testing
