#pragma once
// The app's panel toolkit: a Dear ImGui context of its own, sized for fingers from the view's
// density, fed by the touches that land on it and drawn through the renderer's UI pass. Private
// to posable::app. GL thread only.

#include <app/app.h>
#include <app/host.h>
#include <posing/touch.h>
#include <render/renderer.h>
#include <render/ui_drawing.h>

#include <cstdint>
#include <deque>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

struct ImGuiContext;

namespace posable::app {

class Ui {
 public:
  /// Makes the ImGui context. The font is read from `font_file` when the atlas is first built;
  /// a missing or broken font falls back to ImGui's own (and says so in font_problem()).
  explicit Ui(std::string font_file);
  ~Ui();
  Ui(const Ui&) = delete;
  Ui& operator=(const Ui&) = delete;

  /// Starts a panel frame: builds the font atlas for this density when it changed (uploading it
  /// through `renderer`), applies the panel's touches, and opens the ImGui frame. The ImGui
  /// context is current until end_frame().
  void begin_frame(render::Renderer& renderer, const FrameInput& input, double dt);
  /// Closes the frame and returns what to draw (valid until the next begin_frame()).
  const render::UiDrawing& end_frame();
  /// The renderer went with its context: its textures are gone; the next frame makes them anew.
  void renderer_lost() { atlas_texture_ = 0; }

  /// True when `view_pixel` lies on one of the panel's windows as last drawn.
  [[nodiscard]] bool hit(glm::vec2 view_pixel) const;
  /// A finger that the panel owns (see hit()); applied in order, one press or release per frame.
  void touch(const posing::TouchEvent& event);
  /// A control is being dragged or held (a slider): the app holds autosaves meanwhile.
  [[nodiscard]] bool interacting() const { return interacting_; }

  /// Millimetres to view pixels at this frame's density.
  [[nodiscard]] float mm(float millimetres) const { return millimetres * pixels_per_mm_; }
  /// Records the last ImGui item as an interactive control named `label` (for the 9 mm check).
  void control(std::string label);
  /// Records the current ImGui window as one that takes touches; call between Begin and End.
  void window();
  [[nodiscard]] const std::vector<UiControl>& controls() const { return controls_; }
  [[nodiscard]] const std::vector<glm::vec4>& windows() const { return windows_; }
  [[nodiscard]] const std::string& font_problem() const { return font_problem_; }

 private:
  void build_fonts(render::Renderer& renderer);
  void apply_style();
  void feed_touches();

  std::string font_file_;
  std::string font_problem_;
  ImGuiContext* context_ = nullptr;
  float pixels_per_mm_ = 0.0f;
  float atlas_pixels_per_mm_ = 0.0f;
  std::uint32_t atlas_texture_ = 0;

  std::deque<posing::TouchEvent> touches_;
  glm::vec2 finger_{0.0f};
  bool finger_down_ = false;
  bool interacting_ = false;

  std::vector<UiControl> controls_;
  std::vector<glm::vec4> windows_;       // this frame's, being recorded
  std::vector<glm::vec4> last_windows_;  // the last finished frame's, for hit()
  render::UiDrawing drawing_;
};

}  // namespace posable::app
