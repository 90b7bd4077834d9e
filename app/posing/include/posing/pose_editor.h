#pragma once
// The stateful side of posing: turns a stream of touch events and frames into pose edits with
// selection, translate or rotate drags, the two-finger twist, undo/redo and reset. Headless; the
// math is in handle_pick.h and joint_drag.h.
//
// Thread: the app's frame thread. Every member is called there, in event order, with the camera
// of the frame the touch belongs to; nothing here locks or blocks, and no call throws.
//
// A gesture is everything from the first finger down to the last finger up, and is one undo step
// (recorded only when it changed the pose):
// - One finger on a handle selects it and drags it in the current mode. Translate keeps the
//   point grabbed under the finger at the depth it had when touched, locked to the camera, so
//   moving the device between frames pushes or pulls the handle. Rotate turns the bone about the
//   view axis through its parent by the angle swept around the parent's projection.
// - A second finger while a handle is selected twists it: the change of angle of the line between
//   the two fingers rotates the selected handle as Rotate does, whatever the mode.
// - A tap (down and up without moving more than tap_slop_mm) on nothing deselects.
// - Cancelled puts back the pose the gesture started from and records nothing.
// - While tracking is not normal, drags pause (the pose holds still and status() says why);
//   when tracking recovers the drag picks up from where the handle is, without a jump.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <camera/camera.h>
#include <posing/handle_pick.h>
#include <posing/pose_history.h>
#include <posing/touch.h>
#include <scene/model.h>
#include <scene/pose.h>

namespace posable::posing {

enum class DragMode { Translate, Rotate };

/// What a frame looks like to posing: its camera (pose, intrinsics, view fit, pixel density),
/// where the model stands in the world, and whether tracking is normal (ARKit's "normal",
/// ARCore's "tracking"); when it is not, the camera pose may jump and drags pause.
struct GestureView {
  camera::Camera camera;
  glm::mat4 model_to_world{1.0f};  // a similarity: rotation, uniform scale, translation
  bool tracking_normal = true;
};

struct PoseEditorOptions {
  PickOptions pick;
  float tap_slop_mm = 3.0f;  // a touch that moves less than this is a tap
  /// Sweep angles are not measured while the finger is within this of the pivot's projection,
  /// where a tiny move would be a large angle.
  float rotate_dead_zone_mm = 1.5f;
  std::size_t history_capacity = 256;
};

class PoseEditor {
 public:
  explicit PoseEditor(PoseEditorOptions options = {});

  /// Replaces the rig and its pose, clears selection, gesture and history. Returns why the input
  /// was refused (parents not before children, pose size not the joint count, a non-finite
  /// transform), or an empty string when accepted; a refused rig leaves the editor unchanged.
  [[nodiscard]] std::string set_rig(scene::Skeleton skeleton, const scene::Pose& pose);

  /// Sets the pose as one undo step (a loaded session, a pose from elsewhere). Returns why it was
  /// refused, or an empty string. Ends any gesture first.
  [[nodiscard]] std::string set_pose(const scene::Pose& pose);

  /// Feeds one touch event with the frame it belongs to.
  void touch(const TouchEvent& event, const GestureView& view);

  /// Feeds a new frame without a touch: an active drag follows the camera (push/pull).
  void frame(const GestureView& view);

  void set_mode(DragMode mode) { mode_ = mode; }  // applies from the next gesture
  [[nodiscard]] DragMode mode() const { return mode_; }

  /// Undo and redo one step; false when there is none. An active gesture is ended first (its
  /// edit kept as its own step) and its fingers do nothing more until they lift.
  bool undo();
  bool redo();
  /// Back to the rest pose, as one undo step (none when already there).
  void reset_pose();

  /// Selects a handle (-1 or an out-of-range index deselects). A drag in progress ends, its edit
  /// kept as its own step, and its fingers do nothing more until they lift.
  void select(int joint);
  [[nodiscard]] int selected() const { return selected_; }

  [[nodiscard]] const scene::Skeleton& skeleton() const { return skeleton_; }
  [[nodiscard]] const scene::Pose& pose() const { return pose_; }
  /// Model-space joint transforms and the skinning palette of pose(), kept current.
  [[nodiscard]] const std::vector<glm::mat4>& globals() const { return globals_; }
  [[nodiscard]] const std::vector<glm::mat4>& palette() const { return palette_; }
  /// Bumped on every pose change, so a renderer can tell when to upload the palette.
  [[nodiscard]] std::uint64_t pose_version() const { return pose_version_; }

  [[nodiscard]] bool gesture_active() const { return state_ != State::Idle; }
  [[nodiscard]] bool dragging() const;  // a handle is being moved or turned right now
  [[nodiscard]] bool paused() const { return paused_; }
  /// A message for the person when something needs their attention (paused drag); empty
  /// otherwise.
  [[nodiscard]] const std::string& status() const { return status_; }

  [[nodiscard]] const PoseHistory& history() const { return history_; }

 private:
  enum class State {
    Idle,       // no finger down
    Pending,    // one finger on nothing: may become a tap
    Translate,  // one finger dragging the selected handle in the camera plane
    Rotate,     // one finger turning the selected handle about its pivot
    Twist,      // two fingers turning the selected handle
    Inert,      // fingers down that do nothing until all lift
  };
  struct Finger {
    std::int64_t id = 0;
    glm::vec2 position{0.0f};
  };

  void begin_finger(const TouchEvent& event, const GestureView& view);
  void end_finger(const TouchEvent& event);
  void apply(const GestureView& view);
  void anchor(const GestureView& view);  // (re)starts the drag from the current pose
  void commit_gesture();
  // Ends any gesture in progress as its own step, then undoes or redoes one step.
  bool step_history(bool (PoseHistory::*step)(scene::Pose&));
  void cancel_gesture();
  void set_current(const scene::Pose& pose);
  [[nodiscard]] float pivot_angle(const GestureView& view, const glm::vec2& finger,
                                  bool& valid) const;
  [[nodiscard]] Finger* find_finger(std::int64_t id);

  PoseEditorOptions options_;
  scene::Skeleton skeleton_;
  scene::Pose rest_;
  scene::Pose pose_;
  std::vector<glm::mat4> globals_;
  std::vector<glm::mat4> palette_;
  std::uint64_t pose_version_ = 0;
  PoseHistory history_;
  DragMode mode_ = DragMode::Translate;
  int selected_ = -1;

  State state_ = State::Idle;
  std::vector<Finger> fingers_;  // at most two tracked; others are ignored
  scene::Pose gesture_start_;    // the pose before the gesture, for its undo step
  glm::vec2 tap_origin_{0.0f};
  bool tap_moved_ = false;

  // The drag's anchor: the pose and globals it is applied to, and what it measures from.
  scene::Pose base_;
  std::vector<glm::mat4> base_globals_;
  float depth_ = 0.0f;        // translate: locked camera depth of the handle
  glm::vec2 grab_offset_{0};  // translate: handle projection minus finger at grab
  float last_angle_ = 0.0f;   // rotate/twist: last measured angle
  bool angle_valid_ = false;
  float total_angle_ = 0.0f;  // rotate/twist: swept since the anchor
  bool paused_ = false;
  std::string status_;
};

}  // namespace posable::posing
