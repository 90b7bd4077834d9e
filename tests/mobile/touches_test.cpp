// Fingers from Android's motion events and UIKit's touches become the core's touch events: one id
// per finger, the pointer an action is about, radius and clock, and an end for every beginning.
#include <gtest/gtest.h>
#include <mobile/android_touches.h>
#include <mobile/ios_touches.h>
#include <mobile/touch_tracker.h>

#include <vector>

using namespace posable;
using mobile::AndroidMotion;
using mobile::AndroidMotionAction;
using mobile::IosTouch;
using mobile::IosTouchPhase;
using posing::TouchEvent;
using posing::TouchPhase;

namespace {

std::int32_t action(AndroidMotionAction a, int pointer_index = 0) {
  return static_cast<std::int32_t>(a) | (pointer_index << 8);
}

AndroidMotion motion(std::int32_t a, std::vector<mobile::AndroidPointer> pointers,
                     std::int64_t ns = 0) {
  AndroidMotion m;
  m.action = a;
  m.event_time_ns = ns;
  m.pointers = std::move(pointers);
  return m;
}

// Every id that began ended or was cancelled exactly once, and nothing moved after its end.
void expect_paired(const std::vector<TouchEvent>& events) {
  std::vector<std::int64_t> down;
  for (const TouchEvent& e : events) {
    const auto it = std::find(down.begin(), down.end(), e.id);
    if (e.phase == TouchPhase::Began) {
      EXPECT_EQ(it, down.end()) << "id " << e.id << " began twice";
      down.push_back(e.id);
    } else {
      ASSERT_NE(it, down.end()) << "id " << e.id << " is not down";
      if (e.phase != TouchPhase::Moved) down.erase(it);
    }
  }
  EXPECT_TRUE(down.empty());
}

}  // namespace

TEST(TouchTracker, GivesEachFingerItsOwnIdEvenWhenTheKeyIsReused) {
  mobile::TouchTracker t;
  std::vector<TouchEvent> out;
  t.began(0, {1, 1}, 5, 0.0, out);
  t.ended(0, {2, 2}, 5, 0.1, out);
  t.began(0, {3, 3}, 5, 0.2, out);  // Android hands the next finger pointer id 0 again
  t.ended(0, {3, 3}, 5, 0.3, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_NE(out[0].id, out[2].id);
  EXPECT_EQ(out[0].id, out[1].id);
  expect_paired(out);
}

TEST(TouchTracker, EndsWhatTheSystemForgotAndBeginsWhatItMissed) {
  mobile::TouchTracker t;
  std::vector<TouchEvent> out;
  t.moved(4, {10, 10}, 0, 0.0, out);  // landed before the view had input: begins here
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, TouchPhase::Began);
  t.began(4, {20, 20}, 0, 0.1, out);  // a second Began for the same key: the first is cancelled
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].phase, TouchPhase::Cancelled);
  EXPECT_EQ(out[1].id, out[0].id);
  EXPECT_EQ(out[2].phase, TouchPhase::Began);
  t.moved(4, {20, 20}, 0, 0.2, out);  // nothing changed: nothing said
  EXPECT_EQ(out.size(), 3u);
  t.ended(9, {0, 0}, 0, 0.3, out);  // never seen: nothing
  t.cancelled(9, 0.3, out);
  EXPECT_EQ(out.size(), 3u);
  t.cancel_all(0.4, out);
  EXPECT_EQ(t.down(), 0u);
  expect_paired(out);
}

TEST(AndroidTouches, SplitsActionsByPointerIndex) {
  EXPECT_EQ(mobile::masked_action(action(AndroidMotionAction::PointerUp, 2)),
            AndroidMotionAction::PointerUp);
  EXPECT_EQ(mobile::action_pointer_index(action(AndroidMotionAction::PointerUp, 2)), 2);
}

TEST(AndroidTouches, FollowsATwoFingerTwistWithRadiiAndSeconds) {
  mobile::AndroidTouches touches;
  std::vector<TouchEvent> out;
  using P = mobile::AndroidPointer;
  ASSERT_TRUE(touches.convert(
      motion(action(AndroidMotionAction::Down), {P{0, {100, 200}, 40}}, 1'000'000'000), out));
  touches.convert(motion(action(AndroidMotionAction::PointerDown, 1),
                         {P{0, {100, 200}, 40}, P{1, {300, 200}, 30}}, 1'010'000'000),
                  out);
  touches.convert(motion(action(AndroidMotionAction::Move),
                         {P{0, {100, 210}, 40}, P{1, {300, 190}, 30}}, 1'020'000'000),
                  out);
  // The first finger lifts (index 0); the second goes on and lifts last.
  touches.convert(motion(action(AndroidMotionAction::PointerUp, 0),
                         {P{0, {100, 210}, 40}, P{1, {300, 190}, 30}}, 1'030'000'000),
                  out);
  touches.convert(motion(action(AndroidMotionAction::Move), {P{1, {310, 180}, 30}}, 1'040'000'000),
                  out);
  touches.convert(motion(action(AndroidMotionAction::Up), {P{1, {310, 180}, 30}}, 1'050'000'000),
                  out);
  ASSERT_EQ(out.size(), 7u);
  const std::int64_t a = out[0].id;
  const std::int64_t b = out[1].id;
  EXPECT_NE(a, b);
  EXPECT_EQ(out[0].phase, TouchPhase::Began);
  EXPECT_FLOAT_EQ(out[0].radius, 20.0f);  // touch major is a diameter
  EXPECT_DOUBLE_EQ(out[0].time, 1.0);
  EXPECT_EQ(out[1].phase, TouchPhase::Began);
  EXPECT_EQ(out[1].position, glm::vec2(300, 200));
  EXPECT_EQ(out[2].id, a);
  EXPECT_EQ(out[2].phase, TouchPhase::Moved);
  EXPECT_EQ(out[3].id, b);
  EXPECT_EQ(out[4].id, a);
  EXPECT_EQ(out[4].phase, TouchPhase::Ended);
  EXPECT_EQ(out[5].id, b);
  EXPECT_EQ(out[5].position, glm::vec2(310, 180));
  EXPECT_EQ(out[6].id, b);
  EXPECT_EQ(out[6].phase, TouchPhase::Ended);
  EXPECT_DOUBLE_EQ(out[6].time, 1.05);
  expect_paired(out);
}

TEST(AndroidTouches, CancelEndsEveryFingerAndOtherInputIsNotFingers) {
  mobile::AndroidTouches touches(0.5f);
  std::vector<TouchEvent> out;
  using P = mobile::AndroidPointer;
  touches.convert(motion(action(AndroidMotionAction::Down), {P{3, {100, 100}, 10}}), out);
  touches.convert(motion(action(AndroidMotionAction::PointerDown, 1),
                         {P{3, {100, 100}, 10}, P{5, {50, 50}, 10}}),
                  out);
  EXPECT_EQ(out[0].position, glm::vec2(50, 50));  // view pixels at half the window's
  EXPECT_FLOAT_EQ(out[0].radius, 2.5f);
  EXPECT_FALSE(
      touches.convert(motion(action(AndroidMotionAction::HoverMove), {P{0, {1, 1}, 0}}), out));
  EXPECT_FALSE(touches.convert(motion(action(AndroidMotionAction::Scroll), {}), out));
  touches.convert(motion(action(AndroidMotionAction::Cancel), {P{3, {100, 100}, 10}}), out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[2].phase, TouchPhase::Cancelled);
  EXPECT_EQ(out[3].phase, TouchPhase::Cancelled);
  EXPECT_EQ(touches.down(), 0u);
  expect_paired(out);
}

TEST(AndroidTouches, ANewGestureEndsFingersWhoseUpWasLost) {
  mobile::AndroidTouches touches;
  std::vector<TouchEvent> out;
  using P = mobile::AndroidPointer;
  touches.convert(motion(action(AndroidMotionAction::Down), {P{0, {1, 1}, 0}}), out);
  touches.convert(motion(action(AndroidMotionAction::Down), {P{0, {2, 2}, 0}}), out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].phase, TouchPhase::Cancelled);
  touches.convert(motion(action(AndroidMotionAction::Up), {P{0, {2, 2}, 0}}), out);
  expect_paired(out);
}

TEST(IosTouches, TurnsPointsIntoViewPixelsAndPhasesIntoTheCores) {
  mobile::IosTouches touches;
  std::vector<TouchEvent> out;
  const std::uint64_t finger = 0x7f00'1234'5670;
  touches.convert({finger, IosTouchPhase::Began, {100, 50}, 12, 10.0}, 3.0f, out);
  touches.convert({finger, IosTouchPhase::Stationary, {100, 50}, 12, 10.01}, 3.0f, out);
  touches.convert({finger, IosTouchPhase::Moved, {101, 52}, 14, 10.02}, 3.0f, out);
  touches.convert({finger + 16, IosTouchPhase::RegionMoved, {5, 5}, 0, 10.02}, 3.0f, out);
  touches.convert({finger + 16, IosTouchPhase::Began, {10, 10}, 10, 10.03}, 3.0f, out);
  touches.convert({finger, IosTouchPhase::Ended, {101, 52}, 14, 10.04}, 3.0f, out);
  touches.convert({finger + 16, IosTouchPhase::Cancelled, {10, 10}, 10, 10.05}, 3.0f, out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].position, glm::vec2(300, 150));
  EXPECT_FLOAT_EQ(out[0].radius, 36.0f);
  EXPECT_DOUBLE_EQ(out[0].time, 10.0);
  EXPECT_EQ(out[1].phase, TouchPhase::Moved);
  EXPECT_EQ(out[1].position, glm::vec2(303, 156));
  EXPECT_EQ(out[2].phase, TouchPhase::Began);
  EXPECT_NE(out[2].id, out[0].id);
  EXPECT_EQ(out[3].phase, TouchPhase::Ended);
  EXPECT_EQ(out[4].phase, TouchPhase::Cancelled);
  expect_paired(out);
}
