#include <posing/pose_editor.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <posing/joint_drag.h>

namespace posable::posing {
namespace {

constexpr float pi = std::numbers::pi_v<float>;
constexpr const char* paused_message =
    "Tracking is limited, so dragging is paused. Hold the device steady over a textured surface; "
    "the drag continues when tracking recovers.";

// The angle of a screen vector (view pixels, +y down), counter-clockwise on screen from +x.
float screen_angle(const glm::vec2& v) { return std::atan2(-v.y, v.x); }

float wrap_angle(float angle) {
  while (angle > pi) angle -= 2.0f * pi;
  while (angle <= -pi) angle += 2.0f * pi;
  return angle;
}

// Exact equality of two poses (scene::Pose::operator== needs JointTransform::operator==).
bool same_pose(const scene::Pose& a, const scene::Pose& b) {
  if (a.local.size() != b.local.size()) return false;
  for (std::size_t j = 0; j < a.local.size(); ++j) {
    if (a.local[j].rotation != b.local[j].rotation ||
        a.local[j].translation != b.local[j].translation) {
      return false;
    }
  }
  return true;
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string check_pose(const scene::Skeleton& skeleton, const scene::Pose& pose) {
  if (pose.local.size() != skeleton.joints.size()) {
    return "pose has " + std::to_string(pose.local.size()) +
           " joint transforms but the skeleton has " + std::to_string(skeleton.joints.size()) +
           " joints";
  }
  for (std::size_t j = 0; j < pose.local.size(); ++j) {
    const scene::JointTransform& t = pose.local[j];
    const glm::quat& q = t.rotation;
    const float norm = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    if (!finite(t.translation) || !std::isfinite(norm) || std::abs(norm - 1.0f) > 1e-3f) {
      return "joint " + std::to_string(j) +
             " has a non-finite translation or a rotation that is not a unit quaternion";
    }
  }
  return {};
}

}  // namespace

PoseEditor::PoseEditor(PoseEditorOptions options)
    : options_(options), history_(options.history_capacity) {}

std::string PoseEditor::set_rig(scene::Skeleton skeleton, const scene::Pose& pose) {
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const scene::Joint& joint = skeleton.joints[j];
    if (joint.parent < -1 || joint.parent >= static_cast<int>(j)) {
      return "joint " + std::to_string(j) + " (" + joint.name + ") has parent " +
             std::to_string(joint.parent) + "; parents must come before their children";
    }
    if (!finite(joint.rest_position) || !std::isfinite(joint.radius) || joint.radius < 0.0f) {
      return "joint " + std::to_string(j) + " (" + joint.name +
             ") has a non-finite rest position or an invalid radius";
    }
  }
  if (std::string error = check_pose(skeleton, pose); !error.empty()) return error;

  skeleton_ = std::move(skeleton);
  rest_ = scene::rest_pose(skeleton_);
  history_.clear();
  fingers_.clear();
  state_ = State::Idle;
  selected_ = -1;
  paused_ = false;
  status_.clear();
  set_current(pose);
  gesture_start_ = pose_;
  return {};
}

std::string PoseEditor::set_pose(const scene::Pose& pose) {
  if (std::string error = check_pose(skeleton_, pose); !error.empty()) return error;
  if (state_ != State::Idle) {
    commit_gesture();
    state_ = State::Inert;
  }
  if (!same_pose(pose, pose_)) {
    history_.record(pose_);
    set_current(pose);
  }
  gesture_start_ = pose_;
  return {};
}

void PoseEditor::select(int joint) {
  if (state_ == State::Translate || state_ == State::Rotate || state_ == State::Twist) {
    // The drag belongs to the old selection; moving another joint from its anchor would jump.
    commit_gesture();
    state_ = State::Inert;
    paused_ = false;
    status_.clear();
  }
  selected_ = joint >= 0 && joint < static_cast<int>(skeleton_.joints.size()) ? joint : -1;
}

bool PoseEditor::dragging() const {
  return !paused_ &&
         (state_ == State::Translate || state_ == State::Rotate || state_ == State::Twist);
}

PoseEditor::Finger* PoseEditor::find_finger(std::int64_t id) {
  for (Finger& f : fingers_) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

void PoseEditor::touch(const TouchEvent& event, const GestureView& view) {
  const bool position_ok = std::isfinite(event.position.x) && std::isfinite(event.position.y);
  Finger* finger = find_finger(event.id);
  switch (event.phase) {
    case TouchPhase::Began:
      if (finger == nullptr && position_ok && fingers_.size() < 2) begin_finger(event, view);
      break;
    case TouchPhase::Moved:
      if (finger == nullptr || !position_ok) break;
      finger->position = event.position;
      if (state_ == State::Pending && glm::length(event.position - tap_origin_) >
                                          options_.tap_slop_mm * view.camera.pixels_per_mm) {
        tap_moved_ = true;
      }
      apply(view);
      break;
    case TouchPhase::Ended:
      if (finger != nullptr) end_finger(event);
      break;
    case TouchPhase::Cancelled:
      if (finger == nullptr) break;
      cancel_gesture();
      end_finger(event);
      break;
  }
}

void PoseEditor::frame(const GestureView& view) { apply(view); }

void PoseEditor::begin_finger(const TouchEvent& event, const GestureView& view) {
  fingers_.push_back({event.id, event.position});
  if (state_ == State::Idle) {
    gesture_start_ = pose_;
    tap_origin_ = event.position;
    tap_moved_ = false;
    paused_ = false;
    status_.clear();
    PickOptions pick_options = options_.pick;
    pick_options.touch_radius = event.radius;
    const Pick pick = pick_handle(skeleton_, globals_, view.model_to_world, view.camera,
                                  event.position, pick_options);
    if (!pick.hit()) {
      state_ = State::Pending;
      return;
    }
    selected_ = pick.joint;
    state_ = mode_ == DragMode::Translate ? State::Translate : State::Rotate;
    anchor(view);
    return;
  }
  const bool single =
      state_ == State::Pending || state_ == State::Translate || state_ == State::Rotate;
  if (single && selected_ >= 0) {
    state_ = State::Twist;
    anchor(view);
  } else {
    state_ = State::Inert;
    paused_ = false;
    status_.clear();
  }
}

void PoseEditor::end_finger(const TouchEvent& event) {
  std::erase_if(fingers_, [&](const Finger& f) { return f.id == event.id; });
  if (!fingers_.empty()) {
    // The finger left behind after a twist would jump if it took over; it waits to lift.
    state_ = State::Inert;
    paused_ = false;
    status_.clear();
    return;
  }
  if (state_ == State::Pending && !tap_moved_) selected_ = -1;
  commit_gesture();
  state_ = State::Idle;
  paused_ = false;
  status_.clear();
}

void PoseEditor::commit_gesture() {
  if (!same_pose(pose_, gesture_start_)) history_.record(gesture_start_);
  gesture_start_ = pose_;
}

void PoseEditor::cancel_gesture() {
  if (!same_pose(pose_, gesture_start_)) set_current(gesture_start_);
  state_ = State::Inert;
  paused_ = false;
  status_.clear();
}

float PoseEditor::pivot_angle(const GestureView& view, const glm::vec2& finger, bool& valid) const {
  valid = false;
  const glm::vec2 dead = glm::vec2(options_.rotate_dead_zone_mm * view.camera.pixels_per_mm);
  glm::vec2 d(0.0f);
  if (state_ == State::Twist) {
    if (fingers_.size() < 2) return 0.0f;
    d = fingers_[1].position - fingers_[0].position;
  } else {
    const glm::vec3 pivot = joint_world_position(base_globals_, view.model_to_world,
                                                 rotation_pivot(skeleton_, selected_));
    const glm::vec3 projected = camera::project_to_view(view.camera, pivot);
    if (!(projected.z > view.camera.near_plane)) return 0.0f;
    d = finger - glm::vec2(projected);
  }
  if (!(glm::length(d) > dead.x)) return 0.0f;
  valid = true;
  return screen_angle(d);
}

void PoseEditor::anchor(const GestureView& view) {
  base_ = pose_;
  base_globals_ = globals_;
  total_angle_ = 0.0f;
  angle_valid_ = false;
  if (!view.tracking_normal) {
    // The camera may be wrong now; measure from the first good frame instead.
    paused_ = true;
    status_ = paused_message;
    return;
  }
  paused_ = false;
  status_.clear();
  if (fingers_.empty() || selected_ < 0) {
    state_ = State::Inert;
    return;
  }
  if (state_ == State::Translate) {
    const glm::vec3 handle = joint_world_position(base_globals_, view.model_to_world, selected_);
    const glm::vec3 projected = camera::project_to_view(view.camera, handle);
    if (!(projected.z > view.camera.near_plane)) {
      state_ = State::Inert;  // behind the camera: nothing sensible to drag
      return;
    }
    depth_ = projected.z;
    grab_offset_ = glm::vec2(projected) - fingers_[0].position;
  } else {
    last_angle_ = pivot_angle(view, fingers_[0].position, angle_valid_);
  }
}

void PoseEditor::apply(const GestureView& view) {
  if (state_ != State::Translate && state_ != State::Rotate && state_ != State::Twist) return;
  if (!view.tracking_normal) {
    paused_ = true;
    status_ = paused_message;
    return;
  }
  if (paused_) {
    // Resume from where the handle is now, under the finger as it is now: no jump.
    anchor(view);
    return;
  }
  const glm::vec2 finger = fingers_[0].position;
  pose_ = base_;
  if (state_ == State::Translate) {
    const glm::vec3 target = drag_target(view.camera, finger + grab_offset_, depth_);
    translate_joint(skeleton_, base_globals_, view.model_to_world, selected_, target, pose_);
  } else {
    bool valid = false;
    const float angle = pivot_angle(view, finger, valid);
    if (valid) {
      if (angle_valid_) total_angle_ += wrap_angle(angle - last_angle_);
      last_angle_ = angle;
      angle_valid_ = true;
    }
    rotate_joint(skeleton_, base_globals_, view.model_to_world, selected_,
                 towards_camera(view.camera), total_angle_, pose_);
  }
  globals_ = scene::global_transforms(skeleton_, pose_);
  palette_ = scene::skinning_palette(skeleton_, pose_);
  ++pose_version_;
}

void PoseEditor::set_current(const scene::Pose& pose) {
  pose_ = pose;
  globals_ = scene::global_transforms(skeleton_, pose_);
  palette_ = scene::skinning_palette(skeleton_, pose_);
  ++pose_version_;
}

bool PoseEditor::step_history(bool (PoseHistory::*step)(scene::Pose&)) {
  if (state_ != State::Idle) {
    commit_gesture();
    state_ = State::Inert;
    paused_ = false;
    status_.clear();
  }
  scene::Pose pose = pose_;
  if (!(history_.*step)(pose)) return false;
  set_current(pose);
  gesture_start_ = pose_;
  return true;
}

bool PoseEditor::undo() { return step_history(&PoseHistory::undo); }

bool PoseEditor::redo() { return step_history(&PoseHistory::redo); }

void PoseEditor::reset_pose() {
  // set_pose only refuses poses that do not fit the rig, and the rest pose always fits.
  [[maybe_unused]] const std::string error = set_pose(rest_);
}

}  // namespace posable::posing
