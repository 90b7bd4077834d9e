#pragma once
// A 2D user interface to draw over a frame, as immediate-mode UI libraries produce it: lists of
// indexed triangles in view pixels (origin top left, +y down), each list cut into commands that
// share a scissor rectangle and a texture. The renderer knows no UI library; the app converts
// its library's draw data into these plain values. Colours are sRGB RGBA8 with red in the low
// byte, blended over the frame with straight alpha.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace posable::render {

struct UiVertex {
  glm::vec2 position{0.0f};  // view pixels
  glm::vec2 uv{0.0f};
  std::uint32_t color = 0xffffffffu;
};

struct UiCommand {
  glm::vec4 clip{0.0f};       // x0, y0, x1, y1 in view pixels; nothing outside is drawn
  std::uint32_t texture = 0;  // a texture from Renderer::create_ui_texture
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
};

struct UiList {
  std::vector<UiVertex> vertices;
  std::vector<std::uint16_t> indices;  // into this list's vertices
  std::vector<UiCommand> commands;
};

/// Lists in drawing order (later ones over earlier ones).
using UiDrawing = std::vector<UiList>;

}  // namespace posable::render
