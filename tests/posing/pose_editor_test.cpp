#include <posing/pose_editor.h>

#include <bit>
#include <cstdint>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "posing_fixtures.h"

namespace posable::posing {
namespace {

using testing::camera_at;
using testing::chain_rig;
using testing::degrees;
using testing::Fit;
using testing::on_circle;
using testing::radians;
using testing::screen_of;
using testing::touch_event;
using testing::view_of;
using testing::world_of;

constexpr TouchPhase began = TouchPhase::Began;
constexpr TouchPhase moved = TouchPhase::Moved;
constexpr TouchPhase ended = TouchPhase::Ended;

PoseEditor rest_editor() {
  PoseEditor editor;
  const scene::Skeleton s = chain_rig();
  EXPECT_EQ(editor.set_rig(s, scene::rest_pose(s)), "");
  return editor;
}

bool bits_equal(const scene::Pose& a, const scene::Pose& b) {
  if (a.local.size() != b.local.size()) return false;
  const auto same = [](float x, float y) {
    return std::bit_cast<std::uint32_t>(x) == std::bit_cast<std::uint32_t>(y);
  };
  for (std::size_t j = 0; j < a.local.size(); ++j) {
    const auto& p = a.local[j];
    const auto& q = b.local[j];
    for (int k = 0; k < 4; ++k) {
      if (!same(p.rotation[k], q.rotation[k])) return false;
    }
    for (int k = 0; k < 3; ++k) {
      if (!same(p.translation[k], q.translation[k])) return false;
    }
  }
  return true;
}

// The model's placements the gesture tests run under: as is, and 1.2 m away, turned about Y and
// scaled by 1.5 (the editor's place/turn/scale as a whole).
glm::mat4 placement(int which) {
  if (which == 0) return glm::mat4(1.0f);
  return glm::translate(glm::mat4(1.0f), glm::vec3(-0.1f, 0.05f, -0.2f)) *
         glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0.0f, 1.0f, 0.0f)) *
         glm::scale(glm::mat4(1.0f), glm::vec3(1.5f));
}

struct Setup {
  Fit fit;
  int placement;
};

class Gestures : public ::testing::TestWithParam<Setup> {
 protected:
  GestureView view() const {
    return view_of(camera_at({0.0f, 0.0f, 1.0f}, GetParam().fit), placement(GetParam().placement));
  }
};

TEST_P(Gestures, TranslateKeepsTheHandleUnderTheFingerAtItsLockedDepth) {
  PoseEditor editor = rest_editor();
  const GestureView v = view();
  const glm::vec2 start = screen_of(editor, v, 1);
  const float depth = camera::project_to_view(v.camera, world_of(editor, v.model_to_world, 1)).z;
  const glm::vec3 tip_offset =
      world_of(editor, v.model_to_world, 2) - world_of(editor, v.model_to_world, 1);
  const glm::vec3 root = world_of(editor, v.model_to_world, 0);

  editor.touch(touch_event(1, began, start), v);
  ASSERT_EQ(editor.selected(), 1);
  for (int i = 1; i <= 10; ++i) {
    const glm::vec2 finger = start + glm::vec2(7.3f * i, -4.1f * i * (i % 3 == 0 ? -1.0f : 1.0f));
    editor.touch(touch_event(1, moved, finger, 0.016 * i), v);
    EXPECT_TRUE(editor.dragging());
    const glm::vec2 at = screen_of(editor, v, 1);
    EXPECT_LE(glm::distance(at, finger), 0.5f) << "move " << i;
    const float d = camera::project_to_view(v.camera, world_of(editor, v.model_to_world, 1)).z;
    EXPECT_NEAR(d, depth, 1e-5f);
    // The subtree follows rigidly; the parent stays.
    const glm::vec3 offset =
        world_of(editor, v.model_to_world, 2) - world_of(editor, v.model_to_world, 1);
    EXPECT_NEAR(glm::distance(offset, tip_offset), 0.0f, 1e-5f);
    EXPECT_EQ(world_of(editor, v.model_to_world, 0), root);
  }
  editor.touch(touch_event(1, ended, start + glm::vec2(73.0f, -41.0f), 0.2), v);
  EXPECT_FALSE(editor.gesture_active());
  EXPECT_EQ(editor.history().undo_count(), 1u);
  EXPECT_EQ(editor.selected(), 1);
}

TEST_P(Gestures, TranslateKeepsTheGrabOffset) {
  PoseEditor editor = rest_editor();
  const GestureView v = view();
  const glm::vec2 offset(-12.0f, 8.0f);  // inside the 27 px target, off the centre
  const glm::vec2 start = screen_of(editor, v, 2) - offset;
  editor.touch(touch_event(1, began, start), v);
  ASSERT_EQ(editor.selected(), 2);
  const glm::vec2 finger = start + glm::vec2(-60.0f, 35.0f);
  editor.touch(touch_event(1, moved, finger), v);
  EXPECT_LE(glm::distance(screen_of(editor, v, 2), finger + offset), 0.5f);
}

TEST_P(Gestures, MovingTheDeviceWhileHoldingPushesAndPulls) {
  PoseEditor editor = rest_editor();
  GestureView v = view();
  // The device looks slightly sideways, so "along the view" is not a world axis.
  v.camera.camera_to_world = glm::translate(glm::mat4(1.0f), glm::vec3(0.05f, 0.0f, 1.0f)) *
                             glm::rotate(glm::mat4(1.0f), 0.2f, glm::vec3(0.0f, 1.0f, 0.0f)) *
                             glm::rotate(glm::mat4(1.0f), -0.1f, glm::vec3(1.0f, 0.0f, 0.0f));
  const glm::vec2 finger = screen_of(editor, v, 1);
  editor.touch(touch_event(1, began, finger), v);
  ASSERT_EQ(editor.selected(), 1);
  const glm::vec3 before = world_of(editor, v.model_to_world, 1);
  const glm::vec3 forward = view_direction(v.camera);
  for (const float d : {0.25f, -0.4f, 0.1f}) {
    GestureView shifted = v;
    shifted.camera.camera_to_world =
        glm::translate(glm::mat4(1.0f), d * forward) * v.camera.camera_to_world;
    editor.frame(shifted);
    const glm::vec3 after = world_of(editor, v.model_to_world, 1);
    EXPECT_NEAR(glm::distance(after, before + d * forward), 0.0f, 2e-5f) << "d = " << d;
    EXPECT_LE(glm::distance(screen_of(editor, shifted, 1), finger), 0.5f);
  }
}

// Drives a one-finger rotate of `joint` by sweeping `sweep` radians around its pivot's
// projection in `steps` moves, starting `lead` pixels off the handle's centre.
void sweep_rotate(PoseEditor& editor, const GestureView& v, int joint, float sweep, int steps,
                  glm::vec2 lead = glm::vec2(0.0f)) {
  const int pivot = rotation_pivot(editor.skeleton(), joint);
  const glm::vec2 centre = screen_of(editor, v, pivot);
  const glm::vec2 start = screen_of(editor, v, joint) + lead;
  const glm::vec2 arm = start - centre;
  const float radius = glm::length(arm);
  const float a0 = std::atan2(-arm.y, arm.x);
  editor.touch(touch_event(7, began, start), v);
  ASSERT_EQ(editor.selected(), joint);
  for (int i = 1; i <= steps; ++i) {
    editor.touch(touch_event(7, moved, on_circle(centre, radius, a0 + sweep * i / steps)), v);
  }
  editor.touch(touch_event(7, ended, on_circle(centre, radius, a0 + sweep)), v);
}

// The world rotation that took joint j from `before` to `after` (model-to-world rotation part
// removed by comparing world positions and frames).
glm::quat world_turn(const std::vector<glm::mat4>& before, const std::vector<glm::mat4>& after,
                     const glm::mat4& m, int j) {
  const glm::mat3 r0 = glm::mat3(m * before[static_cast<std::size_t>(j)]);
  const glm::mat3 r1 = glm::mat3(m * after[static_cast<std::size_t>(j)]);
  return glm::normalize(glm::quat_cast(r1 * glm::inverse(r0)));
}

TEST_P(Gestures, RotateTurnsAboutTheViewAxisByTheSweptAngle) {
  for (const float sweep_degrees : {75.0f, -50.0f, 300.0f}) {
    PoseEditor editor = rest_editor();
    editor.set_mode(DragMode::Rotate);
    const GestureView v = view();
    const auto before = editor.globals();
    const glm::vec2 pivot_px = screen_of(editor, v, 1);
    const glm::vec2 tip_px = screen_of(editor, v, 2);
    const float sweep = radians(sweep_degrees);
    sweep_rotate(editor, v, 2, sweep, 30);

    const glm::vec3 pivot = world_of(editor, v.model_to_world, 1);
    const glm::vec3 from = joint_world_position(before, v.model_to_world, 2) - pivot;
    const glm::vec3 to = world_of(editor, v.model_to_world, 2) - pivot;
    EXPECT_NEAR(glm::length(to), glm::length(from), 1e-5f);  // bone length kept

    // One turn about the axis towards the camera, by the swept angle (CCW positive).
    const glm::quat turn = world_turn(before, editor.globals(), v.model_to_world, 2);
    const glm::quat expected = glm::angleAxis(sweep, towards_camera(v.camera));
    EXPECT_NEAR(std::abs(glm::dot(turn, expected)), 1.0f, 1e-6f) << sweep_degrees;
    const float angle = degrees(2.0f * std::acos(std::min(1.0f, std::abs(turn.w))));
    const float wrapped = std::abs(std::remainder(sweep_degrees, 360.0f));
    EXPECT_NEAR(angle, wrapped, 0.1f);
    const glm::vec3 axis = glm::normalize(glm::vec3(turn.x, turn.y, turn.z));
    EXPECT_NEAR(std::abs(glm::dot(axis, view_direction(v.camera))), 1.0f, 1e-4f);
    EXPECT_NEAR(glm::distance(to, expected * from), 0.0f, 1e-5f);

    // Seen on screen the tip went round the parent the same way the finger did. Unplaced, the
    // bone lies at one depth facing the camera, so the on-screen angle is the 3D angle.
    if (GetParam().placement == 0) {
      const float seen = swept_angle(pivot_px, tip_px, screen_of(editor, v, 2));
      EXPECT_NEAR(degrees(seen), std::remainder(sweep_degrees, 360.0f), 0.1f);
    }
    EXPECT_EQ(editor.history().undo_count(), 1u);
  }
}

TEST_P(Gestures, RotatingARootTurnsItAboutItsOwnCentre) {
  PoseEditor editor = rest_editor();
  editor.set_mode(DragMode::Rotate);
  const GestureView v = view();
  const auto before = editor.globals();
  const glm::vec3 centre = world_of(editor, v.model_to_world, 0);
  sweep_rotate(editor, v, 0, radians(45.0f), 9, glm::vec2(0.0f, -20.0f));
  EXPECT_NEAR(glm::distance(world_of(editor, v.model_to_world, 0), centre), 0.0f, 1e-5f);
  const glm::quat expected = glm::angleAxis(radians(45.0f), towards_camera(v.camera));
  for (const int j : {1, 2, 3}) {
    const glm::vec3 want =
        centre + expected * (joint_world_position(before, v.model_to_world, j) - centre);
    EXPECT_NEAR(glm::distance(world_of(editor, v.model_to_world, j), want), 0.0f, 2e-5f);
  }
}

TEST_P(Gestures, TwoFingerTwistRotatesTheSelectedHandleInEitherMode) {
  for (const DragMode mode : {DragMode::Translate, DragMode::Rotate}) {
    PoseEditor editor = rest_editor();
    editor.set_mode(mode);
    const GestureView v = view();
    const auto before = editor.globals();
    // First finger on the tip, second 80 px away; the second swings 30 degrees about the first.
    const glm::vec2 a = screen_of(editor, v, 2);
    editor.touch(touch_event(1, began, a), v);
    ASSERT_EQ(editor.selected(), 2);
    const float a0 = radians(-100.0f);
    editor.touch(touch_event(2, began, on_circle(a, 80.0f, a0)), v);
    for (int i = 1; i <= 6; ++i) {
      editor.touch(touch_event(2, moved, on_circle(a, 80.0f, a0 + radians(5.0f * i))), v);
    }
    editor.touch(touch_event(2, ended, on_circle(a, 80.0f, a0 + radians(30.0f))), v);
    // The finger left behind does nothing more.
    const scene::Pose twisted = editor.pose();
    editor.touch(touch_event(1, moved, a + glm::vec2(40.0f, 0.0f)), v);
    EXPECT_TRUE(bits_equal(editor.pose(), twisted));
    editor.touch(touch_event(1, ended, a + glm::vec2(40.0f, 0.0f)), v);

    const glm::vec3 pivot = world_of(editor, v.model_to_world, 1);
    const glm::quat expected = glm::angleAxis(radians(30.0f), towards_camera(v.camera));
    const glm::vec3 want =
        pivot + expected * (joint_world_position(before, v.model_to_world, 2) - pivot);
    EXPECT_NEAR(glm::distance(world_of(editor, v.model_to_world, 2), want), 0.0f, 1e-5f);
    EXPECT_EQ(editor.history().undo_count(), 1u);
    ASSERT_TRUE(editor.undo());
    EXPECT_TRUE(bits_equal(editor.pose(), scene::rest_pose(editor.skeleton())));
  }
}

std::string setup_name(const ::testing::TestParamInfo<Setup>& param) {
  static constexpr const char* fits[] = {"Identity", "Crop", "Portrait"};
  return std::string(fits[static_cast<int>(param.param.fit)]) +
         (param.param.placement != 0 ? "Placed" : "");
}

INSTANTIATE_TEST_SUITE_P(Views, Gestures,
                         ::testing::Values(Setup{Fit::Identity, 0}, Setup{Fit::Crop, 0},
                                           Setup{Fit::Portrait, 0}, Setup{Fit::Identity, 1},
                                           Setup{Fit::Portrait, 1}),
                         setup_name);

// The sign convention on a rig where the answer is known by eye: the camera looks down -Z at a
// bone pointing +X; a counter-clockwise sweep on screen must swing the tip towards +Y (up), which
// is counter-clockwise as seen from the camera. In portrait the same holds on the turned screen.
// The finger's contact radius, as the phone reports it with the touch, widens the target.
TEST(PoseEditor, ABroadFingerPicksAHandleBeyondTheNineMillimetreTarget) {
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  for (const float radius : {0.0f, 40.0f}) {
    PoseEditor editor = rest_editor();
    const glm::vec2 tip = screen_of(editor, v, 2);
    const glm::vec2 beyond = tip + 35.0f * glm::normalize(tip - screen_of(editor, v, 1));
    TouchEvent down = touch_event(1, began, beyond);
    down.radius = radius;
    editor.touch(down, v);
    EXPECT_EQ(editor.selected(), radius > 0.0f ? 2 : -1) << radius;
  }
}

TEST(PoseEditor, CounterClockwiseOnScreenIsCounterClockwiseAsSeen) {
  for (const Fit fit : {Fit::Identity, Fit::Portrait}) {
    PoseEditor editor = rest_editor();
    editor.set_mode(DragMode::Rotate);
    const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}, fit));
    sweep_rotate(editor, v, 2, radians(90.0f), 10);
    const glm::vec3 tip = world_of(editor, v.model_to_world, 2);
    EXPECT_NEAR(tip.x, 0.2f, 1e-5f);
    EXPECT_NEAR(tip.y, 0.2f, 1e-5f);
    EXPECT_NEAR(tip.z, 0.0f, 1e-5f);
  }
}

TEST(PoseEditor, TwistTurnsAnEarlierSelectionWithBothFingersOffIt) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  const auto before = editor.globals();
  editor.select(2);
  const glm::vec2 centre(100.0f, 400.0f);  // far from every handle
  editor.touch(touch_event(1, began, on_circle(centre, 60.0f, 0.0f)), v);
  editor.touch(touch_event(2, began, on_circle(centre, 60.0f, radians(180.0f))), v);
  for (int i = 1; i <= 4; ++i) {
    const float a = radians(-5.0f * i);  // both fingers turn clockwise by 20 degrees
    editor.touch(touch_event(1, moved, on_circle(centre, 60.0f, a)), v);
    editor.touch(touch_event(2, moved, on_circle(centre, 60.0f, radians(180.0f) + a)), v);
  }
  editor.touch(touch_event(1, ended, on_circle(centre, 60.0f, radians(-20.0f))), v);
  editor.touch(touch_event(2, ended, on_circle(centre, 60.0f, radians(160.0f))), v);
  EXPECT_EQ(editor.selected(), 2);
  const glm::vec3 pivot = world_of(editor, v.model_to_world, 1);
  const glm::vec3 want = pivot + glm::angleAxis(radians(-20.0f), towards_camera(v.camera)) *
                                     (joint_world_position(before, v.model_to_world, 2) - pivot);
  EXPECT_NEAR(glm::distance(world_of(editor, v.model_to_world, 2), want), 0.0f, 1e-5f);
  EXPECT_EQ(editor.history().undo_count(), 1u);
}

TEST(PoseEditor, SelectingDuringADragEndsTheDrag) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  const glm::vec2 a = screen_of(editor, v, 2);
  editor.touch(touch_event(1, began, a), v);
  editor.touch(touch_event(1, moved, a + glm::vec2(30.0f, 0.0f)), v);
  const scene::Pose dragged = editor.pose();
  editor.select(3);
  EXPECT_FALSE(editor.dragging());
  editor.touch(touch_event(1, moved, a + glm::vec2(60.0f, 0.0f)), v);
  EXPECT_TRUE(bits_equal(editor.pose(), dragged));
  editor.touch(touch_event(1, ended, a + glm::vec2(60.0f, 0.0f)), v);
  EXPECT_EQ(editor.selected(), 3);
  EXPECT_EQ(editor.history().undo_count(), 1u);
}

TEST(PoseEditor, TapOnNothingDeselects) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  const glm::vec2 handle = screen_of(editor, v, 3);
  editor.touch(touch_event(1, began, handle), v);
  editor.touch(touch_event(1, ended, handle), v);
  EXPECT_EQ(editor.selected(), 3);
  EXPECT_EQ(editor.history().undo_count(), 0u);  // selecting is no edit

  // A drag across empty space keeps the selection.
  const glm::vec2 empty(40.0f, 420.0f);
  editor.touch(touch_event(2, began, empty), v);
  editor.touch(touch_event(2, moved, empty + glm::vec2(60.0f, 0.0f)), v);
  editor.touch(touch_event(2, ended, empty + glm::vec2(60.0f, 0.0f)), v);
  EXPECT_EQ(editor.selected(), 3);

  // A tap that wobbles less than the slop (3 mm = 18 px) deselects.
  editor.touch(touch_event(3, began, empty), v);
  editor.touch(touch_event(3, moved, empty + glm::vec2(10.0f, 5.0f)), v);
  editor.touch(touch_event(3, ended, empty + glm::vec2(10.0f, 5.0f)), v);
  EXPECT_EQ(editor.selected(), -1);
  EXPECT_TRUE(bits_equal(editor.pose(), scene::rest_pose(editor.skeleton())));
}

TEST(PoseEditor, UndoRestoresBitForBitAndRedoReapplies) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}, Fit::Portrait), placement(1));
  const scene::Pose rest = editor.pose();

  const glm::vec2 a = screen_of(editor, v, 1);
  editor.touch(touch_event(1, began, a), v);
  editor.touch(touch_event(1, moved, a + glm::vec2(33.3f, 12.1f)), v);
  editor.touch(touch_event(1, moved, a + glm::vec2(51.7f, -20.9f)), v);
  editor.touch(touch_event(1, ended, a + glm::vec2(51.7f, -20.9f)), v);
  const scene::Pose first = editor.pose();

  editor.set_mode(DragMode::Rotate);
  sweep_rotate(editor, v, 2, radians(37.0f), 5);
  const scene::Pose second = editor.pose();
  EXPECT_FALSE(bits_equal(first, second));
  EXPECT_EQ(editor.history().undo_count(), 2u);

  ASSERT_TRUE(editor.undo());
  EXPECT_TRUE(bits_equal(editor.pose(), first));
  ASSERT_TRUE(editor.undo());
  EXPECT_TRUE(bits_equal(editor.pose(), rest));
  EXPECT_FALSE(editor.undo());
  ASSERT_TRUE(editor.redo());
  EXPECT_TRUE(bits_equal(editor.pose(), first));
  ASSERT_TRUE(editor.redo());
  EXPECT_TRUE(bits_equal(editor.pose(), second));
  EXPECT_FALSE(editor.redo());
  // The palette follows the pose.
  const auto palette = scene::skinning_palette(editor.skeleton(), editor.pose());
  EXPECT_EQ(editor.palette(), palette);

  // Reset is a step of its own.
  editor.reset_pose();
  EXPECT_TRUE(bits_equal(editor.pose(), rest));
  ASSERT_TRUE(editor.undo());
  EXPECT_TRUE(bits_equal(editor.pose(), second));

  // A new gesture after an undo drops the redo steps.
  ASSERT_TRUE(editor.undo());
  EXPECT_TRUE(editor.history().can_redo());
  sweep_rotate(editor, v, 2, radians(-20.0f), 4);
  EXPECT_FALSE(editor.history().can_redo());
}

TEST(PoseEditor, UndoDuringADragEndsItAsItsOwnStep) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  const glm::vec2 a = screen_of(editor, v, 2);
  editor.touch(touch_event(1, began, a), v);
  editor.touch(touch_event(1, moved, a + glm::vec2(30.0f, 0.0f)), v);
  ASSERT_TRUE(editor.undo());
  EXPECT_TRUE(bits_equal(editor.pose(), scene::rest_pose(editor.skeleton())));
  editor.touch(touch_event(1, moved, a + glm::vec2(60.0f, 0.0f)), v);
  editor.touch(touch_event(1, ended, a + glm::vec2(60.0f, 0.0f)), v);
  EXPECT_TRUE(bits_equal(editor.pose(), scene::rest_pose(editor.skeleton())));
  EXPECT_EQ(editor.history().undo_count(), 0u);
  EXPECT_EQ(editor.history().redo_count(), 1u);
}

TEST(PoseEditor, CancelPutsThePoseBack) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  const glm::vec2 a = screen_of(editor, v, 2);
  editor.touch(touch_event(1, began, a), v);
  editor.touch(touch_event(1, moved, a + glm::vec2(30.0f, 10.0f)), v);
  editor.touch(touch_event(1, TouchPhase::Cancelled, a + glm::vec2(30.0f, 10.0f)), v);
  EXPECT_TRUE(bits_equal(editor.pose(), scene::rest_pose(editor.skeleton())));
  EXPECT_FALSE(editor.gesture_active());
  EXPECT_EQ(editor.history().undo_count(), 0u);
}

TEST(PoseEditor, LimitedTrackingPausesTheDragAndResumesWithoutAJump) {
  PoseEditor editor = rest_editor();
  const GestureView good = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  const glm::vec2 a = screen_of(editor, good, 2);
  editor.touch(touch_event(1, began, a), good);
  editor.touch(touch_event(1, moved, a + glm::vec2(20.0f, 0.0f)), good);
  const scene::Pose held = editor.pose();
  EXPECT_TRUE(editor.status().empty());

  // The camera pose jumps while tracking is limited; the finger keeps moving.
  GestureView limited = view_of(camera_at({0.3f, 0.1f, 0.7f}), glm::mat4(1.0f), false);
  editor.frame(limited);
  editor.touch(touch_event(1, moved, a + glm::vec2(50.0f, 30.0f)), limited);
  EXPECT_TRUE(editor.paused());
  EXPECT_FALSE(editor.dragging());
  EXPECT_FALSE(editor.status().empty());
  EXPECT_TRUE(bits_equal(editor.pose(), held));

  // Tracking is back, with the camera somewhere new: the handle stays where it is...
  const GestureView back = view_of(camera_at({0.1f, 0.0f, 0.9f}));
  const glm::vec2 finger = a + glm::vec2(50.0f, 30.0f);
  editor.frame(back);
  EXPECT_FALSE(editor.paused());
  EXPECT_TRUE(editor.status().empty());
  EXPECT_TRUE(bits_equal(editor.pose(), held));
  // ...and from there follows the finger's further moves.
  const glm::vec2 grabbed = screen_of(editor, back, 2);
  editor.touch(touch_event(1, moved, finger + glm::vec2(-25.0f, 15.0f)), back);
  EXPECT_LE(glm::distance(screen_of(editor, back, 2), grabbed + glm::vec2(-25.0f, 15.0f)), 0.5f);
  editor.touch(touch_event(1, ended, finger + glm::vec2(-25.0f, 15.0f)), back);
  EXPECT_EQ(editor.history().undo_count(), 1u);

  // A drag that begins while tracking is limited waits for tracking too.
  editor.touch(touch_event(2, began, screen_of(editor, good, 1)),
               view_of(good.camera, glm::mat4(1.0f), false));
  EXPECT_TRUE(editor.paused());
  EXPECT_FALSE(editor.status().empty());
  editor.touch(touch_event(2, ended, screen_of(editor, good, 1)), good);
  EXPECT_TRUE(editor.status().empty());
}

TEST(PoseEditor, IgnoresStrayAndExtraTouches) {
  PoseEditor editor = rest_editor();
  const GestureView v = view_of(camera_at({0.0f, 0.0f, 1.0f}));
  editor.touch(touch_event(9, moved, {100.0f, 100.0f}), v);
  editor.touch(touch_event(9, ended, {100.0f, 100.0f}), v);
  editor.touch(touch_event(1, began, {NAN, 3.0f}), v);
  EXPECT_FALSE(editor.gesture_active());

  const glm::vec2 a = screen_of(editor, v, 2);
  editor.touch(touch_event(1, began, a), v);
  editor.touch(touch_event(2, began, a + glm::vec2(100.0f, 0.0f)), v);
  editor.touch(touch_event(3, began, a + glm::vec2(0.0f, 100.0f)), v);
  const scene::Pose before = editor.pose();
  editor.touch(touch_event(3, moved, a + glm::vec2(50.0f, 150.0f)), v);  // untracked
  EXPECT_TRUE(bits_equal(editor.pose(), before));
  editor.touch(touch_event(1, moved, {INFINITY, 0.0f}), v);
  EXPECT_TRUE(bits_equal(editor.pose(), before));
  for (const int id : {1, 2, 3}) editor.touch(touch_event(id, ended, a), v);
  EXPECT_FALSE(editor.gesture_active());
}

TEST(PoseEditor, RefusesRigsAndPosesThatDoNotFit) {
  PoseEditor editor = rest_editor();
  scene::Skeleton bad = chain_rig();
  bad.joints[1].parent = 2;
  EXPECT_NE(editor.set_rig(bad, scene::rest_pose(chain_rig())).find("parents must come before"),
            std::string::npos);
  const scene::Skeleton good = chain_rig();
  scene::Pose short_pose = scene::rest_pose(good);
  short_pose.local.pop_back();
  EXPECT_NE(editor.set_rig(good, short_pose).find("3 joint transforms"), std::string::npos);
  scene::Pose broken = scene::rest_pose(good);
  broken.local[2].translation.x = NAN;
  EXPECT_FALSE(editor.set_pose(broken).empty());
  EXPECT_EQ(editor.skeleton().joints.size(), 4u);
  EXPECT_TRUE(bits_equal(editor.pose(), scene::rest_pose(good)));
  EXPECT_EQ(editor.history().undo_count(), 0u);
}

}  // namespace
}  // namespace posable::posing
