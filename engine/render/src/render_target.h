#pragma once
// The renderer's own offscreen framebuffer (RGBA8 colour, 24-bit depth with stencil), for
// headless drawing, screenshots and captures, and reading it back top row first. Private to
// posable::render; GL thread only.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl_object.h"

namespace posable::render::detail {

class RenderTarget {
 public:
  void init(const Gl& gl) { gl_ = &gl; }

  /// Binds the framebuffer, made or resized to `size` on first use. Returns an error when it is
  /// incomplete.
  std::string bind(glm::ivec2 size);

  /// Reads the bound target back as RGBA8, row 0 at the top (waits for the GPU).
  std::string read(std::vector<std::uint8_t>& rgba) const;

  [[nodiscard]] glm::ivec2 size() const { return size_; }

 private:
  const Gl* gl_ = nullptr;
  GlFramebuffer framebuffer_;
  GlRenderbuffer color_;
  GlRenderbuffer depth_;
  glm::ivec2 size_{0};
};

}  // namespace posable::render::detail
