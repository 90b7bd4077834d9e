// Mesh::area_weighted_normals against normals worked out by hand.

#include <gtest/gtest.h>
#include <scene/model.h>

#include "tube_model.h"

namespace posable::scene {
namespace {

TEST(MeshNormals, AreaWeightsTheFacesAroundAVertex) {
  // Two triangles sharing the edge 0-1: a unit one in z = 0 (normal +Z, area 0.5) and one twice
  // as large in x = 0 (normal +X, area 1). Vertices 0 and 1 get (1, 0, 0.5) normalized.
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 2}};
  mesh.indices = {0, 2, 1, 0, 1, 3};
  const std::vector<glm::vec3> n = mesh.area_weighted_normals();
  ASSERT_EQ(n.size(), 4u);
  const glm::vec3 shared = glm::normalize(glm::vec3(1.0f, 0.0f, 0.5f));
  EXPECT_NEAR(glm::length(n[0] - shared), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(n[1] - shared), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(n[2] - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(n[3] - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
}

TEST(MeshNormals, LooseVerticesAndBadIndicesAreSafe) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  mesh.indices = {0, 1, 2, 0, 1, 9};  // the second triangle points past the vertices
  const std::vector<glm::vec3> n = mesh.area_weighted_normals();
  ASSERT_EQ(n.size(), 4u);
  EXPECT_NEAR(glm::length(n[0] - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_EQ(n[3], glm::vec3(0, 1, 0));  // touches no triangle
}

TEST(MeshNormals, MatchTheTubesOutwardNormals) {
  // Away from the open ends the tube's faceted surface averages to the radial direction.
  const Model tube = testing::make_tube_model();
  const Mesh& mesh = tube.meshes[0];
  const std::vector<glm::vec3> n = mesh.area_weighted_normals();
  const std::size_t segments = 24;
  for (std::size_t v = segments; v + segments < mesh.positions.size(); ++v) {
    EXPECT_GT(glm::dot(n[v], mesh.normals[v]), 0.999f) << v;
  }
}

}  // namespace
}  // namespace posable::scene
