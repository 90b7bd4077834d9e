// The simulator's Dear ImGui panel. Only ImGui's core is used here; the platform layer owns the
// ImGui backends and opens and renders the ImGui frame around App::frame().
#include <imgui.h>

#include <ar/pose_source.h>
#include <simulator/app.h>

namespace posable::simulator {
namespace {

const char* phase_name(editor::RigPhase phase) {
  switch (phase) {
    case editor::RigPhase::None: return "not rigged";
    case editor::RigPhase::Preparing: return "preparing";
    case editor::RigPhase::Rigging: return "rigging";
    case editor::RigPhase::Ready: return "ready";
    case editor::RigPhase::Failed: return "failed";
    case editor::RigPhase::Cancelled: return "cancelled";
  }
  return "";
}

}  // namespace

void App::build_panel() {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Posable");

  ImGui::InputText("model", model_field_, sizeof(model_field_));
  if (ImGui::Button("Open model")) {
    const std::string error = session_.load_model(model_field_, handle_slider_);
    message_ = error.empty() ? std::string("opened ") + model_field_ : error;
    if (error.empty()) placed_ = false;
  }
  ImGui::InputText("session", session_field_, sizeof(session_field_));
  if (ImGui::Button("Open session")) {
    const std::string error = open_source(session_field_);
    message_ = error.empty() ? std::string("replaying ") + session_field_ : error;
  }
  ImGui::Separator();

  // Rigging: the count follows the slider live; the worker re-rigs while the view keeps drawing.
  if (ImGui::SliderInt("handles", &handle_slider_, 2, 120)) {
    session_.set_handle_count(handle_slider_);
  }
  const editor::RigStatus rig = session_.rig_status();
  if (session_.rig_busy()) {
    ImGui::ProgressBar(static_cast<float>(rig.progress), ImVec2(-80, 0), phase_name(rig.phase));
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) session_.cancel_rig();
  }

  int mode = session_.poser().mode() == posing::DragMode::Rotate ? 1 : 0;
  if (ImGui::RadioButton("Translate", &mode, 0)) session_.set_mode(posing::DragMode::Translate);
  ImGui::SameLine();
  if (ImGui::RadioButton("Rotate", &mode, 1)) session_.set_mode(posing::DragMode::Rotate);
  ImGui::SameLine();
  ImGui::Checkbox("Place", &place_tool_);

  if (ImGui::Button("Undo")) session_.undo();
  ImGui::SameLine();
  if (ImGui::Button("Redo")) session_.redo();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) session_.reset_pose();
  ImGui::SameLine();
  if (ImGui::Button("Commit")) {
    const std::string error = session_.commit();
    if (!error.empty()) message_ = error;
  }

  editor::Placement placement = session_.placement();
  bool moved = ImGui::DragFloat3("position", &placement.position.x, 0.005f);
  moved |= ImGui::SliderAngle("turn", &placement.yaw, -180.0f, 180.0f);
  float size_scale = placement.scale;
  if (ImGui::DragFloat("scale", &size_scale, placement.scale * 0.01f, 1e-6f, 1e6f, "%.5f")) {
    placement.scale = size_scale;
    moved = true;
  }
  if (moved && placement.scale > 0.0f) session_.set_placement(placement);

  ImGui::InputText("export", export_field_, sizeof(export_field_));
  ImGui::Checkbox("baked", &export_baked_);
  ImGui::SameLine();
  if (ImGui::Button("Export GLB")) {
    command("export", export_field_, 0.0, export_baked_, {});
  }
  ImGui::InputText("shot", screenshot_field_, sizeof(screenshot_field_));
  if (ImGui::Button("Screenshot")) request_screenshot(screenshot_field_);

  int shade = static_cast<int>(shade_);
  const char* shades[] = {"lit", "bone segmentation", "bone heat (selected)"};
  if (ImGui::Combo("view", &shade, shades, 3)) shade_ = static_cast<render::ShadeMode>(shade);
  ImGui::Checkbox("handles", &draw_handles_);
  ImGui::Separator();

  // Replay.
  if (source_ && source_->playback() != nullptr) {
    ar::Playback& playback = *source_->playback();
    if (ImGui::Button(paused_ ? "Play" : "Pause")) command(paused_ ? "play" : "pause", "", 0, false, {});
    ImGui::SameLine();
    if (ImGui::Button("Step")) command("step", "", 0, false, {});
    float seconds = static_cast<float>(playback.position());
    if (ImGui::SliderFloat("time", &seconds, 0.0f, static_cast<float>(playback.duration()),
                           "%.2f s")) {
      command("seek", "", seconds, false, {});
    }
  }
  if (ImGui::Checkbox("free camera (WASD QE, arrows)", &free_camera_) && free_camera_) {
    command("pause", "", 0, false, {});
  }
  ImGui::Separator();

  ImGui::Text("tracking: %s", report_.tracking.c_str());
  ImGui::Text("rig: %s, %d handles; prepare %.0f ms, rig %.0f ms, skin %.0f ms",
              phase_name(rig.phase), rig.handles, rig.prepare_seconds * 1e3,
              rig.rig_seconds * 1e3, rig.skin_seconds * 1e3);
  ImGui::Text("frame: %.1f ms CPU, %.0f fps", report_.draw_ms,
              static_cast<double>(ImGui::GetIO().Framerate));
  if (!session_.poser().status().empty()) ImGui::TextWrapped("%s", session_.poser().status().c_str());
  if (!rig.message.empty()) ImGui::TextWrapped("%s", rig.message.c_str());
  if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
  if (!session_.autosave_error().empty()) {
    ImGui::TextWrapped("autosave: %s", session_.autosave_error().c_str());
  }
  ImGui::End();
}

}  // namespace posable::simulator
