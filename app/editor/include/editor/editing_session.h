#pragma once
// The editing session around one model: load it, stand it on a detected plane, rig it on a worker
// thread at a chosen handle count, pose it by touch, change the handle count without losing the
// pose, commit the pose into the rest shape, export GLB, and save, restore and autosave all of
// it.
//
// Thread: every member is called on the app's frame thread. Rigging runs on one worker thread
// that the session owns; it works on its own copy of the model, reports progress through an
// atomic, stops early when cancelled, and hands its result back through poll(), so the frame loop
// never waits on it. File work (opening models, autosaves, the committed model, exports) runs on
// a second thread (editor/io_worker.h) for the same reason; the members that block on files say
// so and are for tools, tests, start-up and shutdown. No member throws, and nothing thrown on a
// worker escapes it; failures come back as messages and leave the session as it was.
//
// Opening: a model is read with its images encoded and starts rigging at once; the images its
// materials' base colours show are decoded on the I/O thread meanwhile and reach the model as
// drawn (and every rig) when done, so a large texture delays neither the first rig nor the
// handles. Copies of the model (one per rig) share the images' bytes and pixels.
//
// Rigging: the model's ModelRigger (preparation and the sphere-mesh collapse history) is built
// once per model on the worker; every handle count after that re-rigs from it. Changing the count
// keeps the pose by fitting it onto the new rig (editor/pose_transfer.h). Commit bakes the pose
// into the rest shape, which makes a new model: its rigger is built afresh, at the same count.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

#include <ar/frame.h>
#include <camera/display.h>
#include <editor/io_worker.h>
#include <editor/model_rig.h>
#include <editor/placement.h>
#include <editor/session_file.h>
#include <posing/pose_editor.h>
#include <scene/model.h>

namespace posable::editor {

enum class RigPhase { None, Loading, Preparing, Rigging, Ready, Failed, Cancelled };

/// What the rig worker is doing or last did, for the status line.
struct RigStatus {
  RigPhase phase = RigPhase::None;
  double progress = 0.0;  // of the current phase, 0..1
  int requested_handles = 0;
  int handles = 0;               // of the rig in use (0 before the first)
  double prepare_seconds = 0.0;  // building the ModelRigger (once per model)
  double rig_seconds = 0.0;      // spheres and skeleton at this count
  double skin_seconds = 0.0;     // bone-heat weights and the 4-influence skin
  std::string message;           // why rigging or opening a model failed; "" otherwise
  rigging::RigReport report;     // of the rig in use
  int welded_vertices = 0;       // of the model being rigged, once prepared
};

enum class ExportKind {
  Skinned,  // the rig and skin, with the pose on the joint nodes
  Baked,    // the posed shape as a static mesh
};

class EditingSession {
 public:
  EditingSession();
  ~EditingSession();  // cancels and joins the worker
  EditingSession(const EditingSession&) = delete;
  EditingSession& operator=(const EditingSession&) = delete;

  /// Loads a model file and starts rigging it at `handles` on the worker. On failure (unreadable
  /// or hostile file) returns the message and keeps the current model, rig and pose. Blocks on
  /// the file: the frame loop uses open_model().
  std::string load_model(const std::string& path, int handles);
  /// The same without blocking: the file is read on the I/O thread and the model replaces the
  /// current one in a later poll() (RigPhase::Loading until then). A failure is reported through
  /// rig_status().message and keeps the current model. A second call supersedes the first.
  void open_model(const std::string& path, int handles);

  [[nodiscard]] bool has_model() const { return model_ != nullptr; }
  /// The model as drawn: rigged once a rig is in, static before. Valid until the next poll().
  [[nodiscard]] const scene::Model& model() const { return *model_; }
  /// Bumped whenever model() is replaced (a renderer re-uploads then).
  [[nodiscard]] std::uint64_t model_version() const { return model_version_; }
  [[nodiscard]] bool rigged() const { return model_ && !model_->skeleton.empty(); }
  [[nodiscard]] const std::string& model_path() const { return model_path_; }
  /// Bumped whenever a model file or a saved session has been opened (not by re-rigs or commits).
  [[nodiscard]] std::uint64_t opened() const { return opened_; }
  /// The current model's placement came from a saved session (else it is the default one, until
  /// set_placement or place_at stands the model on the ground; a session saved before that holds
  /// no placement, and reopening it leaves the model to be stood anew).
  [[nodiscard]] bool placement_restored() const { return placement_restored_; }

  /// Takes finished work from the rig worker and the I/O thread, and starts queued work. Cheap;
  /// call once a frame. Returns true when model() changed.
  bool poll();
  /// Polls until the worker is idle and the model's textures are decoded, or `timeout_seconds`
  /// pass; true when idle. For tests, tools and the headless simulator.
  bool wait_for_rig(double timeout_seconds);
  [[nodiscard]] bool rig_busy() const {
    return worker_.joinable() || pending_handles_ > 0 || loading_ != 0;
  }
  [[nodiscard]] RigStatus rig_status() const;

  /// Re-rigs at `handles` (clamped by rigging), keeping the pose. A rig in progress at another
  /// count is cancelled; building the rigger is never thrown away.
  void set_handle_count(int handles);
  [[nodiscard]] int handle_count() const { return handles_; }
  /// Stops the rig work in progress; the current rig stays.
  void cancel_rig();

  /// Placement of the model in the world.
  void set_placement(const Placement& placement);
  [[nodiscard]] const Placement& placement() const { return placement_; }
  [[nodiscard]] glm::mat4 model_to_world() const;
  /// Stands the model on the plane hit under `view_pixel`, keeping its turn and scale. False
  /// (nothing changed) when no plane is there.
  bool place_at(const ar::CameraFrame& frame, const camera::DisplayTransform& display,
                const glm::vec2& view_pixel);

  /// Posing. A rigged model only; without a rig these do nothing.
  void touch(const posing::TouchEvent& event, const posing::GestureView& view);
  void frame(const posing::GestureView& view);
  bool undo();
  bool redo();
  void reset_pose();
  void set_mode(posing::DragMode mode);
  [[nodiscard]] const posing::PoseEditor& poser() const { return poser_; }
  [[nodiscard]] posing::PoseEditor& poser() { return poser_; }
  [[nodiscard]] const scene::Pose& pose() const { return poser_.pose(); }

  /// Bakes the pose into the rest shape and re-rigs that at the same count (a new model, so its
  /// rigger is built afresh on the worker). Returns an error, or "" when started.
  std::string commit();

  /// Writes the posed model as GLB (atomically). Returns "" or a message naming the file. Blocks
  /// on the file: the frame loop uses export_glb_async().
  std::string export_glb(const std::string& path, ExportKind kind) const;
  /// The same on the I/O thread; `done` runs on the frame thread in a later poll() with "" or the
  /// message. Returns a message at once (and never calls `done`) when there is nothing to export.
  std::string export_glb_async(const std::string& path, ExportKind kind,
                               std::function<void(const std::string& error)> done);

  /// The state to save; `view` is what the app last gave set_view_state().
  [[nodiscard]] SessionState state() const;
  void set_view_state(const ViewState& view) { view_ = view; }
  [[nodiscard]] const ViewState& view_state() const { return view_; }

  /// Saves the session to `path` (atomically). After a Commit the baked model is written beside
  /// it as committed.glb. Returns "" or a message. Blocks until it is written (behind any save
  /// already queued): for pause, shutdown, tools and tests.
  std::string save(const std::string& path);
  /// Restores a saved session: loads its model, placement, handle count and view, and applies its
  /// pose once the rig is in. A bad or missing file returns a message and changes nothing. Blocks
  /// on the files: the frame loop uses open_saved().
  std::string restore(const std::string& path);
  /// The same without blocking, reported like open_model().
  void open_saved(const std::string& path);

  /// Saves to `path` after every finished gesture, undo, redo, reset, placement, handle count
  /// change and commit, so a crash loses at most the gesture in progress. Empty turns it off.
  /// Saves run on the I/O thread; while one waits its turn, newer states replace it.
  void set_autosave(const std::string& path) { autosave_path_ = path; }
  /// While held (a slider or a placement gesture is moving), autosaves wait; releasing saves
  /// once if anything changed meanwhile.
  void hold_autosave(bool hold);
  [[nodiscard]] const std::string& autosave_path() const { return autosave_path_; }
  /// The last autosave error ("" when it worked).
  [[nodiscard]] const std::string& autosave_error() const { return autosave_error_; }
  [[nodiscard]] std::uint64_t autosave_count() const { return autosave_count_; }

  /// The I/O thread, for the app's own file work (screenshots) and for tests.
  [[nodiscard]] IoWorker& io() { return io_; }

 private:
  struct Job;
  struct Done;
  struct Loaded;
  void start_job(int handles);
  void retire_worker();
  void install(Done done);
  std::string install_model(Loaded loaded);
  void decode_images();
  void autosave();
  void autosave_if_changed();
  void post_save(const std::string& path, std::function<void(const std::string&)> done);

  std::shared_ptr<const scene::Model> base_;  // the static model being rigged
  std::uint64_t base_shape_ = 0;  // bumped when base_'s shape changes (not when pixels arrive)
  std::shared_ptr<const scene::Model> model_;       // what is drawn: base_ rigged, or base_
  std::shared_ptr<const ModelRigger> rigger_;       // built once per base_
  std::shared_ptr<const scene::Model> model_base_;  // the base_ that model_'s rig was made from
  std::string model_path_;
  bool committed_ = false;
  // Where the committed model was last written, and which one: a save writes it only when either
  // differs from the model and place it needs.
  std::string committed_written_to_;
  std::shared_ptr<const scene::Model> committed_written_;
  std::uint64_t model_version_ = 0;
  std::uint64_t opened_ = 0;
  bool placement_restored_ = false;
  bool placed_ = false;  // stood on the ground since opened (or restored so), and saved so
  int handles_ = 24;

  posing::PoseEditor poser_;
  std::optional<scene::Pose> restored_pose_;  // applied when the restored rig arrives
  Placement placement_;
  glm::vec3 base_point_{0.0f};
  ViewState view_;

  // Rig worker. `shared_` is written by the worker under its mutex; the rest by the frame thread.
  struct Shared;
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
  std::vector<std::thread> retired_;  // workers of replaced models, joined by poll() when done
  std::vector<std::shared_ptr<Shared>> retired_shared_;
  int pending_handles_ = 0;  // queued count, started when the worker is free
  RigStatus status_;
  std::uint64_t loading_ = 0;   // the open_model()/open_saved() whose result is awaited; 0: none
  std::uint64_t decoding_ = 0;  // the opened_ whose textures are being decoded; 0: none
  std::uint64_t load_serial_ = 0;

  std::string autosave_path_;
  std::string autosave_error_;
  std::uint64_t autosave_count_ = 0;
  std::uint64_t saved_pose_version_ = 0;
  bool autosave_held_ = false;
  bool autosave_wanted_ = false;  // asked for while held

  IoWorker io_;  // last: destroyed first, finishing the saves still queued
};

}  // namespace posable::editor
