#include <posing/pose_history.h>

#include <gtest/gtest.h>

namespace posable::posing {
namespace {

scene::Pose pose_with(float x) {
  scene::Pose p;
  p.local.resize(2);
  p.local[1].translation.x = x;
  return p;
}

TEST(PoseHistory, UndoesAndRedoesInOrder) {
  PoseHistory history;
  scene::Pose current = pose_with(0.0f);
  for (const float x : {1.0f, 2.0f, 3.0f}) {
    history.record(current);
    current = pose_with(x);
  }
  ASSERT_EQ(history.undo_count(), 3u);
  for (const float x : {2.0f, 1.0f, 0.0f}) {
    ASSERT_TRUE(history.undo(current));
    EXPECT_EQ(current.local[1].translation.x, x);
  }
  EXPECT_FALSE(history.undo(current));
  EXPECT_EQ(current.local[1].translation.x, 0.0f);
  ASSERT_TRUE(history.redo(current));
  EXPECT_EQ(current.local[1].translation.x, 1.0f);
  history.record(current);  // a new edit drops what was undone
  EXPECT_FALSE(history.can_redo());
}

TEST(PoseHistory, DropsTheOldestStepsBeyondItsCapacity) {
  PoseHistory history(2);
  scene::Pose current = pose_with(0.0f);
  for (const float x : {1.0f, 2.0f, 3.0f}) {
    history.record(current);
    current = pose_with(x);
  }
  EXPECT_EQ(history.undo_count(), 2u);
  ASSERT_TRUE(history.undo(current));
  ASSERT_TRUE(history.undo(current));
  EXPECT_EQ(current.local[1].translation.x, 1.0f);
  EXPECT_FALSE(history.undo(current));
  history.clear();
  EXPECT_FALSE(history.can_undo());
  EXPECT_FALSE(history.can_redo());
}

}  // namespace
}  // namespace posable::posing
