// Placing the model by hand: one finger drags, two pinch and twist, relative to where each stretch
// began; a change of finger count starts a new stretch; a cancel asks for the start back.
#include <gtest/gtest.h>
#include <posing/placement_gesture.h>

#include <cmath>

using posable::posing::PlacementChange;
using posable::posing::PlacementGesture;
using posable::posing::TouchEvent;
using posable::posing::TouchPhase;
using Kind = PlacementChange::Kind;

namespace {

TouchEvent at(std::int64_t id, TouchPhase phase, float x, float y) {
  return {id, phase, {x, y}, 0.0};
}

}  // namespace

TEST(PlacementGesture, OneFingerDragsFromWhereItLanded) {
  PlacementGesture g;
  EXPECT_EQ(g.touch(at(1, TouchPhase::Began, 100, 200)).kind, Kind::Start);
  EXPECT_TRUE(g.active());
  const PlacementChange c = g.touch(at(1, TouchPhase::Moved, 130, 180));
  ASSERT_EQ(c.kind, Kind::Drag);
  EXPECT_EQ(c.from, glm::vec2(100, 200));
  EXPECT_EQ(c.to, glm::vec2(130, 180));
  EXPECT_EQ(g.touch(at(1, TouchPhase::Ended, 130, 180)).kind, Kind::End);
  EXPECT_FALSE(g.active());
}

TEST(PlacementGesture, TwoFingersPinchAndTwistAgainstTheirStart) {
  PlacementGesture g;
  g.touch(at(1, TouchPhase::Began, 100, 100));
  EXPECT_EQ(g.touch(at(2, TouchPhase::Began, 200, 100)).kind, Kind::Start);
  // The second finger swings 30 degrees counter-clockwise on screen (up is -y) and moves out to
  // twice the distance.
  const float a = 30.0f * 3.14159265f / 180.0f;
  const PlacementChange c =
      g.touch(at(2, TouchPhase::Moved, 100 + 200 * std::cos(a), 100 - 200 * std::sin(a)));
  ASSERT_EQ(c.kind, Kind::Pinch);
  EXPECT_NEAR(c.scale, 2.0f, 1e-5f);
  EXPECT_NEAR(c.turn, a, 1e-5f);
  // Many small moves add up to the same as one: every change is against the stretch's start.
  for (int i = 0; i <= 10; ++i) {
    const float b = a * static_cast<float>(i) / 10.0f;
    g.touch(at(2, TouchPhase::Moved, 100 + 150 * std::cos(b), 100 - 150 * std::sin(b)));
  }
  const PlacementChange d = g.touch(at(1, TouchPhase::Moved, 100, 100));
  EXPECT_NEAR(d.scale, 1.5f, 1e-5f);
  EXPECT_NEAR(d.turn, a, 1e-5f);
  // Lifting one finger starts a new stretch: the other drags from where it is.
  EXPECT_EQ(g.touch(at(1, TouchPhase::Ended, 100, 100)).kind, Kind::Start);
  const PlacementChange e = g.touch(at(2, TouchPhase::Moved, 10, 10));
  ASSERT_EQ(e.kind, Kind::Drag);
  EXPECT_NEAR(e.from.x, 100 + 150 * std::cos(a), 1e-3f);
}

TEST(PlacementGesture, ACancelAsksOnceForTheStartAndAThirdFingerIsIgnored) {
  PlacementGesture g;
  g.touch(at(1, TouchPhase::Began, 0, 0));
  g.touch(at(2, TouchPhase::Began, 50, 0));
  EXPECT_EQ(g.touch(at(3, TouchPhase::Began, 90, 90)).kind, Kind::None);
  EXPECT_EQ(g.touch(at(3, TouchPhase::Moved, 95, 90)).kind, Kind::None);
  EXPECT_EQ(g.touch(at(1, TouchPhase::Cancelled, 0, 0)).kind, Kind::Cancel);
  EXPECT_EQ(g.touch(at(2, TouchPhase::Moved, 80, 0)).kind, Kind::None);
  EXPECT_EQ(g.touch(at(2, TouchPhase::Cancelled, 80, 0)).kind, Kind::None);
  EXPECT_FALSE(g.active());
  EXPECT_EQ(g.touch(at(4, TouchPhase::Began, 5, 5)).kind, Kind::Start);
}
