// App::command: what each typed command does.
#include <app/app.h>
#include <ar/pose_source.h>

#include <algorithm>
#include <type_traits>

namespace posable::app {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// The largest side of the model at scale 1, model units.
float model_extent(const scene::Model& model) {
  const auto [lo, hi] = model.bounds();
  const glm::vec3 d = hi - lo;
  return std::max({d.x, d.y, d.z});
}

}  // namespace

std::string App::command(const Command& c) {
  ar::Playback* playback = host_.source ? host_.source->playback() : nullptr;
  std::string result = std::visit(
      Overloaded{
          [&](const command::SetMode& m) -> std::string {
            session_.set_mode(m.mode);
            placement_tool_ = false;
            return {};
          },
          [&](const command::SetHandleCount& h) -> std::string {
            if (h.count < 1) return "handles: the count must be at least 1";
            handle_slider_ = h.count;
            session_.set_handle_count(h.count);
            return {};
          },
          [&](const command::CancelRig&) -> std::string {
            session_.cancel_rig();
            return {};
          },
          [&](const command::Undo&) -> std::string {
            session_.undo();
            return {};
          },
          [&](const command::Redo&) -> std::string {
            session_.redo();
            return {};
          },
          [&](const command::ResetPose&) -> std::string {
            session_.reset_pose();
            return {};
          },
          [&](const command::Commit&) -> std::string { return session_.commit(); },
          [&](const command::Play&) -> std::string {
            paused_ = false;
            if (playback != nullptr) playback->set_paused(false);
            return {};
          },
          [&](const command::Pause&) -> std::string {
            paused_ = true;
            if (playback != nullptr) playback->set_paused(true);
            return {};
          },
          [&](const command::Step&) -> std::string {
            step_once_ = true;
            return {};
          },
          [&](const command::Seek& s) -> std::string {
            if (playback == nullptr) return "seek: no recorded session to seek in";
            playback->seek(s.seconds);
            step_once_ = true;
            return {};
          },
          [&](const command::PlaceAt& p) -> std::string {
            if (view_size_.x <= 0 || frame_.intrinsics.width <= 0) {
              return "place: nothing has been shown yet";
            }
            if (!session_.place_at(frame_, camera::DisplayTransform{view_size_, display_rotation_},
                                   p.view_pixel)) {
              return "place: no plane under that point";
            }
            placed_ = true;
            return {};
          },
          [&](const command::SetPlacementTool& t) -> std::string {
            placement_tool_ = t.on;
            return {};
          },
          [&](const command::SetSize& s) -> std::string {
            if (!session_.has_model()) return "size: no model yet";
            const float extent = model_extent(session_.model());
            if (!(s.metres > 0.0f) || !(extent > 0.0f)) return "size: must be more than 0";
            editor::Placement placement = session_.placement();
            placement.scale = s.metres / extent;
            session_.set_placement(placement);
            return {};
          },
          [&](const command::SetTurn& t) -> std::string {
            editor::Placement placement = session_.placement();
            placement.yaw = t.radians;
            session_.set_placement(placement);
            return {};
          },
          [&](const command::OpenModel& o) -> std::string {
            if (o.path.empty()) return "open: which model?";
            session_.open_model(o.path, handle_slider_);
            message_ = "opening " + o.path;
            return {};
          },
          [&](const command::Export& e) -> std::string {
            const std::string path =
                e.path.empty() ? new_export_path(e.baked ? "-baked" : "-posed", ".glb") : e.path;
            const editor::ExportKind kind =
                e.baked ? editor::ExportKind::Baked : editor::ExportKind::Skinned;
            if (std::string refused = session_.export_glb_async(
                    path, kind,
                    [this, path](const std::string& error) {
                      message_ = error.empty() ? "exported " + path : error;
                    });
                !refused.empty()) {
              return refused;
            }
            message_ = "exporting " + path;
            return {};
          },
          [&](const command::Screenshot& s) -> std::string {
            screenshot_path_ = s.path.empty() ? new_export_path("", ".png") : s.path;
            screenshot_ui_ = s.with_ui;
            return {};
          },
          [&](const command::SetShading& s) -> std::string {
            shade_ = s.mode;
            return {};
          },
          [&](const command::ShowHandles& h) -> std::string {
            draw_handles_ = h.on;
            return {};
          },
      },
      c);
  if (!result.empty()) message_ = result;
  return result;
}

}  // namespace posable::app
