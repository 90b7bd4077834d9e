#include "ui.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>

namespace posable::app {
namespace {

constexpr float font_mm = 2.7f;  // text height: about a phone's body text
constexpr float min_font_pixels = 14.0f;

// Latin-1 and the punctuation the panel uses (the bundled font holds these and no more).
const ImWchar glyph_ranges[] = {0x0020, 0x00FF, 0x2013, 0x2014, 0x2018, 0x201D, 0x2022,
                                0x2022, 0x2026, 0x2026, 0x2190, 0x2193, 0};

bool file_exists(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  std::fclose(f);
  return true;
}

}  // namespace

Ui::Ui(std::string font_file) : font_file_(std::move(font_file)) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the session file is the only thing the app saves
  io.LogFilename = nullptr;
  io.ConfigFlags |= ImGuiConfigFlags_IsTouchScreen;
  io.BackendRendererName = "posable::render";
  ImGui::SetCurrentContext(previous);
}

Ui::~Ui() { ImGui::DestroyContext(context_); }

void Ui::build_fonts(render::Renderer& renderer) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const float pixels = std::max(min_font_pixels, std::round(font_mm * pixels_per_mm_));
  ImFont* font = nullptr;
  font_problem_.clear();
  if (file_exists(font_file_)) {
    ImFontConfig config;
    config.OversampleH = 2;
    config.OversampleV = 1;
    font = io.Fonts->AddFontFromFileTTF(font_file_.c_str(), pixels, &config, glyph_ranges);
  }
  if (font == nullptr) {
    font_problem_ = font_file_ + ": cannot read the panel's font; using a plain one";
    ImFontConfig config;
    config.SizePixels = pixels;
    io.Fonts->AddFontDefault(&config);
  }
  unsigned char* pixels_rgba = nullptr;
  int width = 0;
  int height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels_rgba, &width, &height);
  std::string error;
  atlas_texture_ = renderer.create_ui_texture(pixels_rgba, width, height, error);
  // Dear ImGui names textures by a pointer-sized id; the GL name is carried in it, as its GL
  // backends do.
  // NOLINTNEXTLINE(performance-no-int-to-ptr)
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(atlas_texture_)));
  io.Fonts->ClearTexData();
  if (atlas_texture_ == 0) font_problem_ = error;
  atlas_pixels_per_mm_ = pixels_per_mm_;
}

void Ui::apply_style() {
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  const float font = ImGui::GetIO().Fonts->Fonts.empty() ? min_font_pixels
                                                         : ImGui::GetIO().Fonts->Fonts[0]->FontSize;
  // Every frame (button, slider, checkbox) is at least a fingertip tall.
  const float frame = std::max(mm(touch_target_mm), font + 6.0f);
  style.FramePadding = ImVec2(mm(2.0f), std::ceil((frame - font) / 2.0f));
  style.ItemSpacing = ImVec2(mm(1.5f), mm(1.5f));
  style.ItemInnerSpacing = ImVec2(mm(1.5f), mm(1.5f));
  style.WindowPadding = ImVec2(mm(2.5f), mm(2.5f));
  style.ScrollbarSize = mm(2.5f);
  style.GrabMinSize = mm(6.0f);
  style.WindowRounding = mm(1.5f);
  style.FrameRounding = mm(1.0f);
  style.GrabRounding = mm(1.0f);
  style.WindowBorderSize = 0.0f;
  style.TouchExtraPadding = ImVec2(0.0f, 0.0f);
  style.Colors[ImGuiCol_WindowBg].w = 0.82f;
  ImGui::GetStyle() = style;
}

void Ui::touch(const posing::TouchEvent& event) { touches_.push_back(event); }

void Ui::feed_touches() {
  ImGuiIO& io = ImGui::GetIO();
  // One press or release per frame, so a tap that began and ended between two frames still
  // reaches ImGui as a press followed by a release.
  bool changed = false;
  while (!touches_.empty()) {
    const posing::TouchEvent& e = touches_.front();
    const bool down = e.phase == posing::TouchPhase::Began || e.phase == posing::TouchPhase::Moved;
    if (down != finger_down_ && changed) break;
    if (down != finger_down_) changed = true;
    finger_down_ = down;
    finger_ = e.position;
    if (e.phase == posing::TouchPhase::Cancelled) finger_ = glm::vec2(-FLT_MAX);  // no click
    touches_.pop_front();
  }
  io.MouseDown[0] = finger_down_;
  // A touch screen has no hover: once the finger is up, the pointer leaves.
  const bool pressed_this_frame = finger_down_ || changed;
  io.MousePos = pressed_this_frame ? ImVec2(finger_.x, finger_.y) : ImVec2(-FLT_MAX, -FLT_MAX);
}

void Ui::begin_frame(render::Renderer& renderer, const FrameInput& input, double dt) {
  ImGui::SetCurrentContext(context_);
  pixels_per_mm_ = std::max(1.0f, input.pixels_per_mm);
  if (atlas_texture_ == 0 ||
      std::abs(pixels_per_mm_ - atlas_pixels_per_mm_) > 0.05f * atlas_pixels_per_mm_) {
    build_fonts(renderer);
  }
  apply_style();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize =
      ImVec2(static_cast<float>(input.view_size.x), static_cast<float>(input.view_size.y));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = dt > 0.0 ? static_cast<float>(dt) : 1.0f / 60.0f;
  feed_touches();
  controls_.clear();
  windows_.clear();
  ImGui::NewFrame();
}

const render::UiDrawing& Ui::end_frame() {
  interacting_ = ImGui::IsAnyItemActive();
  ImGui::Render();
  last_windows_ = windows_;
  const ImDrawData* data = ImGui::GetDrawData();
  drawing_.resize(data != nullptr ? static_cast<std::size_t>(data->CmdListsCount) : 0);
  for (std::size_t l = 0; l < drawing_.size(); ++l) {
    const ImDrawList& in = *data->CmdLists[l];
    render::UiList& out = drawing_[l];
    out.vertices.resize(static_cast<std::size_t>(in.VtxBuffer.Size));
    for (std::size_t v = 0; v < out.vertices.size(); ++v) {
      const ImDrawVert& iv = in.VtxBuffer[static_cast<int>(v)];
      out.vertices[v] = {{iv.pos.x, iv.pos.y}, {iv.uv.x, iv.uv.y}, iv.col};
    }
    out.indices.assign(in.IdxBuffer.Data, in.IdxBuffer.Data + in.IdxBuffer.Size);
    out.commands.clear();
    for (const ImDrawCmd& c : in.CmdBuffer) {
      if (c.UserCallback != nullptr || c.ElemCount == 0) continue;
      const ImVec2 o = data->DisplayPos;
      out.commands.push_back(
          {{c.ClipRect.x - o.x, c.ClipRect.y - o.y, c.ClipRect.z - o.x, c.ClipRect.w - o.y},
           static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(c.TextureId)),
           c.IdxOffset,
           c.ElemCount});
    }
  }
  ImGui::SetCurrentContext(nullptr);
  return drawing_;
}

bool Ui::hit(glm::vec2 p) const {
  return std::any_of(last_windows_.begin(), last_windows_.end(), [&](const glm::vec4& r) {
    return p.x >= r.x && p.x < r.z && p.y >= r.y && p.y < r.w;
  });
}

void Ui::control(std::string label) {
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  controls_.push_back({std::move(label), {a.x, a.y, b.x, b.y}});
}

void Ui::window() {
  const ImVec2 p = ImGui::GetWindowPos();
  const ImVec2 s = ImGui::GetWindowSize();
  windows_.emplace_back(p.x, p.y, p.x + s.x, p.y + s.y);
}

}  // namespace posable::app
