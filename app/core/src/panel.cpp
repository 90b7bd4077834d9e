// The app's panel: Dear ImGui laid out for fingers. In landscape it is a column on the left, in
// portrait a sheet along the bottom, inside the safe area either way; its first row (the menu
// toggle, the drag modes, undo and redo) stays when the rest is folded away.
#include <app/app.h>
#include <ar/pose_source.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "advice.h"
#include "ui.h"

namespace posable::app {
namespace fs = std::filesystem;
namespace {

const char* phase_name(editor::RigPhase phase) {
  switch (phase) {
    case editor::RigPhase::None:
      return "not rigged";
    case editor::RigPhase::Loading:
      return "opening the model";
    case editor::RigPhase::Preparing:
      return "studying the shape";
    case editor::RigPhase::Rigging:
      return "placing the handles";
    case editor::RigPhase::Ready:
      return "ready";
    case editor::RigPhase::Failed:
      return "failed";
    case editor::RigPhase::Cancelled:
      return "cancelled";
  }
  return "";
}

bool is_model_file(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".glb" || ext == ".gltf" || ext == ".obj" || ext == ".ply" || ext == ".off" ||
         ext == ".stl";
}

float model_extent(const scene::Model& model) {
  const auto [lo, hi] = model.bounds();
  const glm::vec3 d = hi - lo;
  return std::max({d.x, d.y, d.z});
}

// The width of a button: its label, but never less than a fingertip.
float button_width(Ui& ui, const char* label) {
  return std::max(ui.mm(touch_target_mm), ImGui::CalcTextSize(label, nullptr, true).x +
                                              2.0f * ImGui::GetStyle().FramePadding.x);
}

// A button at least a fingertip wide (drawn pressed when `selected`); true when tapped.
bool touch_button(Ui& ui, const char* label, bool selected = false) {
  if (selected) {
    ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  }
  const bool pressed = ImGui::Button(label, ImVec2(button_width(ui, label), 0.0f));
  if (selected) ImGui::PopStyleColor();
  ui.control(label);
  return pressed;
}

// Keeps the next item on this row when `width` more pixels fit, else starts a new row.
void same_row_if_fits(float width) {
  const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

}  // namespace

void App::build_panel(const FrameInput& input) {
  Ui& ui = *ui_;
  const SafeArea& safe = input.safe_area;
  const float margin = ui.mm(2.0f);
  const glm::vec2 view(input.view_size);
  const glm::vec2 lo(safe.left + margin, safe.top + margin);
  const glm::vec2 hi(view.x - safe.right - margin, view.y - safe.bottom - margin);
  const bool portrait = view.y > view.x;
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                           ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                           ImGuiWindowFlags_NoSavedSettings;
  if (portrait) {
    const float height = panel_open_ ? std::min(0.5f * view.y, hi.y - lo.y) : 0.0f;
    if (panel_open_) {
      ImGui::SetNextWindowPos(ImVec2(lo.x, hi.y - height));
      ImGui::SetNextWindowSize(ImVec2(hi.x - lo.x, height));
    } else {
      ImGui::SetNextWindowPos(ImVec2(lo.x, hi.y), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
      ImGui::SetNextWindowSizeConstraints(ImVec2(hi.x - lo.x, 0.0f), ImVec2(hi.x - lo.x, view.y));
      flags |= ImGuiWindowFlags_AlwaysAutoResize;
    }
  } else {
    const float width = std::min(ui.mm(80.0f), std::max(0.45f * view.x, ui.mm(50.0f)));
    ImGui::SetNextWindowPos(ImVec2(lo.x, lo.y));
    if (panel_open_) {
      ImGui::SetNextWindowSize(ImVec2(std::min(width, hi.x - lo.x), hi.y - lo.y));
    } else {
      flags |= ImGuiWindowFlags_AlwaysAutoResize;
    }
  }
  ImGui::Begin("Posable", nullptr, flags);
  ui.window();

  // The row that always shows.
  if (touch_button(ui, panel_open_ ? "Hide" : "Menu")) panel_open_ = !panel_open_;
  const bool rotate = session_.poser().mode() == posing::DragMode::Rotate;
  same_row_if_fits(button_width(ui, "Move"));
  if (touch_button(ui, "Move", !placement_tool_ && !rotate)) {
    command(command::SetMode{posing::DragMode::Translate});
  }
  same_row_if_fits(button_width(ui, "Turn"));
  if (touch_button(ui, "Turn", !placement_tool_ && rotate)) {
    command(command::SetMode{posing::DragMode::Rotate});
  }
  same_row_if_fits(button_width(ui, "Place"));
  if (touch_button(ui, "Place", placement_tool_)) {
    command(command::SetPlacementTool{!placement_tool_});
  }
  same_row_if_fits(button_width(ui, "Undo"));
  if (touch_button(ui, "Undo")) command(command::Undo{});
  same_row_if_fits(button_width(ui, "Redo"));
  if (touch_button(ui, "Redo")) command(command::Redo{});

  if (panel_open_) {
    // Touch scrolling: a finger dragged over the panel (not on a control) scrolls it.
    if (ImGui::IsWindowHovered() && ImGui::IsMouseDragging(ImGuiMouseButton_Left) &&
        !ImGui::IsAnyItemActive()) {
      ImGui::SetScrollY(ImGui::GetScrollY() - ImGui::GetIO().MouseDelta.y);
    }
    if (file_page_) {
      build_file_page();
    } else {
      ImGui::Separator();
      const editor::RigStatus rig = session_.rig_status();
      ImGui::SetNextItemWidth(-1.0f);
      if (ImGui::SliderInt("##handles", &handle_slider_, 2, 100, "%d handles")) {
        command(command::SetHandleCount{handle_slider_});
      }
      ui.control("handles");
      if (session_.rig_busy()) {
        const float cancel = button_width(ui, "Cancel");
        ImGui::ProgressBar(
            static_cast<float>(rig.progress),
            ImVec2(-cancel - ImGui::GetStyle().ItemSpacing.x, ui.mm(touch_target_mm)),
            phase_name(rig.phase));
        ImGui::SameLine();
        if (touch_button(ui, "Cancel")) command(command::CancelRig{});
      }

      if (touch_button(ui, "Open model...")) {
        file_page_ = true;
        files_listed_ = false;
      }
      if (session_.has_model()) {
        const float extent = model_extent(session_.model());
        float size_cm = extent * session_.placement().scale * 100.0f;
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::SliderFloat("##size", &size_cm, 1.0f, 200.0f, "size %.0f cm",
                               ImGuiSliderFlags_Logarithmic)) {
          command(command::SetSize{size_cm / 100.0f});
        }
        ui.control("size");
        float turn_degrees = glm::degrees(session_.placement().yaw);
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::SliderFloat("##turn", &turn_degrees, -180.0f, 180.0f, "turn %.0f\xC2\xB0")) {
          command(command::SetTurn{glm::radians(turn_degrees)});
        }
        ui.control("turn");
      }

      if (touch_button(ui, "Reset pose")) command(command::ResetPose{});
      same_row_if_fits(button_width(ui, "Commit"));
      if (touch_button(ui, "Commit")) command(command::Commit{});
      if (touch_button(ui, "Export")) command(command::Export{});
      same_row_if_fits(button_width(ui, "Export baked"));
      if (touch_button(ui, "Export baked")) command(command::Export{{}, true});
      same_row_if_fits(button_width(ui, "Screenshot"));
      if (touch_button(ui, "Screenshot")) command(command::Screenshot{});

      ImGui::Separator();
      const char* views[] = {"Colours", "Bones", "Heat"};
      for (int i = 0; i < 3; ++i) {
        if (i > 0) same_row_if_fits(button_width(ui, views[i]));
        if (touch_button(ui, views[i], static_cast<int>(shade_) == i)) {
          command(command::SetShading{static_cast<render::ShadeMode>(i)});
        }
      }
      same_row_if_fits(button_width(ui, "Handles"));
      if (touch_button(ui, "Handles", draw_handles_)) command(command::ShowHandles{!draw_handles_});

      if (ar::Playback* playback = host_.source ? host_.source->playback() : nullptr) {
        ImGui::Separator();
        if (touch_button(ui, paused_ ? "Play" : "Pause")) {
          if (paused_) {
            command(command::Play{});
          } else {
            command(command::Pause{});
          }
        }
        same_row_if_fits(button_width(ui, "Step"));
        if (touch_button(ui, "Step")) command(command::Step{});
        float seconds = static_cast<float>(playback->position());
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::SliderFloat("##time", &seconds, 0.0f, static_cast<float>(playback->duration()),
                               "%.1f s")) {
          command(command::Seek{seconds});
        }
        ui.control("time");
      }
      if (host_.extra_panel) {
        ImGui::Separator();
        host_.extra_panel();
      }

      ImGui::Separator();
      ImGui::TextWrapped("%s: %s, %d handles", report_.tracking.c_str(), phase_name(rig.phase),
                         rig.handles);
      if (!session_.poser().status().empty()) {
        ImGui::TextWrapped("%s", session_.poser().status().c_str());
      }
      if (const std::string advice = rig_advice(rig); !advice.empty()) {
        ImGui::TextWrapped("%s", advice.c_str());
      }
      if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
      if (!session_.autosave_error().empty()) {
        ImGui::TextWrapped("autosave: %s", session_.autosave_error().c_str());
      }
      if (!ui.font_problem().empty()) ImGui::TextWrapped("%s", ui.font_problem().c_str());
    }
  }
  ImGui::End();
}

void App::build_file_page() {
  Ui& ui = *ui_;
  if (!files_listed_) {
    // The folders are listed on the I/O thread; the page shows what came back.
    files_listed_ = true;
    model_files_.clear();
    std::vector<std::string> dirs{(fs::path(host_.asset_dir) / "models").string()};
    dirs.insert(dirs.end(), host_.model_dirs.begin(), host_.model_dirs.end());
    session_.io().post([this, dirs]() -> editor::IoWorker::Completion {
      std::vector<std::string> found;
      for (const std::string& dir : dirs) {
        std::error_code ec;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
          if (it->is_regular_file(ec) && is_model_file(it->path())) {
            found.push_back(it->path().string());
          }
        }
      }
      std::sort(found.begin(), found.end());
      return [this, found] { model_files_ = found; };
    });
  }
  ImGui::Separator();
  if (touch_button(ui, "Back")) file_page_ = false;
  if (model_files_.empty()) ImGui::TextWrapped("No model files found yet.");
  for (const std::string& file : model_files_) {
    const std::string label = fs::path(file).filename().string() + "##" + file;
    if (ImGui::Button(label.c_str(), ImVec2(-1.0f, 0.0f))) {
      command(command::OpenModel{file});
      file_page_ = false;
    }
    ui.control(fs::path(file).filename().string());
  }
}

}  // namespace posable::app
