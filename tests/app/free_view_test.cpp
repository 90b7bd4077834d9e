// The part of the view the panel leaves free, where a new model is aimed.
#include <gtest/gtest.h>

#include "free_view.h"

using posable::app::free_view_rect;
using posable::app::SafeArea;

TEST(FreeView, IsTheSafeAreaWhenNothingCoversIt) {
  const SafeArea safe{40.0f, 10.0f, 30.0f, 20.0f};
  const glm::vec4 r = free_view_rect({1000.0f, 600.0f}, safe, {});
  EXPECT_EQ(r, glm::vec4(20.0f, 40.0f, 990.0f, 570.0f));
  // A window wholly outside the safe area changes nothing.
  EXPECT_EQ(free_view_rect({1000.0f, 600.0f}, safe, {{0.0f, 0.0f, 1000.0f, 30.0f}}), r);
}

TEST(FreeView, KeepsTheLargestSideOfAPanel) {
  // A landscape column on the left leaves the right; a portrait sheet at the bottom, the top.
  EXPECT_EQ(free_view_rect({1280.0f, 720.0f}, {}, {{10.0f, 10.0f, 310.0f, 710.0f}}),
            glm::vec4(310.0f, 0.0f, 1280.0f, 720.0f));
  EXPECT_EQ(free_view_rect({1170.0f, 2532.0f}, {141.0f, 0.0f, 102.0f, 0.0f},
                           {{30.0f, 1200.0f, 1140.0f, 2400.0f}}),
            glm::vec4(0.0f, 141.0f, 1170.0f, 1200.0f));
}

TEST(FreeView, CutsForEveryWindowAndGivesUpOnlyWhenCovered) {
  const glm::vec4 r = free_view_rect(
      {1000.0f, 1000.0f}, {}, {{0.0f, 0.0f, 300.0f, 1000.0f}, {300.0f, 800.0f, 1000.0f, 1000.0f}});
  EXPECT_EQ(r, glm::vec4(300.0f, 0.0f, 1000.0f, 800.0f));
  EXPECT_EQ(free_view_rect({500.0f, 500.0f}, {}, {{0.0f, 0.0f, 500.0f, 500.0f}}),
            glm::vec4(0.0f, 0.0f, 500.0f, 500.0f));
}

TEST(FreeView, AimsAtThePlaneWithinItsExtent) {
  posable::ar::Plane table;
  table.center_to_world = glm::mat4(1.0f);
  table.center_to_world[3] = glm::vec4(1.0f, 0.5f, 0.0f, 1.0f);
  table.extent = {2.0f, 1.0f};
  posable::camera::Ray ray;
  ray.origin = {1.2f, 1.5f, 0.1f};
  ray.direction = {0.0f, -1.0f, 0.0f};
  EXPECT_EQ(posable::app::nearest_on_plane(table, ray), glm::vec3(1.2f, 0.5f, 0.1f));
  // Past the far edge: the edge. Looking up, away from it: the centre.
  ray.direction = glm::normalize(glm::vec3(0.0f, -1.0f, -3.0f));
  const glm::vec3 edge = posable::app::nearest_on_plane(table, ray);
  EXPECT_NEAR(edge.x, 1.2f, 1e-6f);
  EXPECT_NEAR(edge.z, -0.5f, 1e-6f);
  ray.direction = {0.0f, 1.0f, 0.0f};
  EXPECT_EQ(posable::app::nearest_on_plane(table, ray), glm::vec3(1.0f, 0.5f, 0.0f));
}
