#include <imgui.h>
#include <mobile/phone_panel.h>

#include <utility>

namespace posable::mobile {

std::function<void()> phone_panel(PhonePanel panel) {
  return [panel = std::move(panel)] {
    const ImVec2 full_width(-1.0f, 0.0f);
    if (panel.pick_model && ImGui::Button("Open a file...", full_width)) panel.pick_model();
    if (panel.share_last_export && ImGui::Button("Share the last export", full_width)) {
      panel.share_last_export();
    }
    if (panel.offer_ar && panel.use_camera && panel.offer_ar() &&
        ImGui::Button("Use the camera", full_width)) {
      panel.use_camera();
    }
  };
}

}  // namespace posable::mobile
