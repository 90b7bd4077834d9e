// Mesh::area_weighted_normals against normals worked out by hand; copies of a model share its
// images.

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
TEST(ModelImages, CopiesShareThePixelsAndTheFileBytes) {
  Model model = testing::make_tube_model();
  ASSERT_FALSE(model.images.empty());
  model.images[0].encoded = std::vector<std::uint8_t>{0x89, 'P', 'N', 'G'};
  const Model copy = model;  // as the rig worker takes one
  EXPECT_TRUE(copy.images[0].rgba.same_as(model.images[0].rgba));
  EXPECT_TRUE(copy.images[0].encoded.same_as(model.images[0].encoded));
  EXPECT_EQ(copy.images[0].rgba.data(), model.images[0].rgba.data());  // not copied
  EXPECT_EQ(copy.images[0].rgba.size(), 8u * 8u * 4u);

  // Equal bytes made apart are equal, but not the same; new bytes leave the copy as it was.
  const SharedBytes apart = copy.images[0].rgba.bytes();  // a copy of the vector
  EXPECT_EQ(apart, copy.images[0].rgba);
  EXPECT_FALSE(apart.same_as(copy.images[0].rgba));
  model.images[0].rgba = std::vector<std::uint8_t>(8 * 8 * 4, 7);
  EXPECT_EQ(copy.images[0].rgba, apart);
  EXPECT_EQ(model.images[0].rgba[5], 7);
}

TEST(ModelImages, EmptyBytesAreNothingAndAllAlike) {
  const SharedBytes none;
  const SharedBytes also_none = std::vector<std::uint8_t>();
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(none, also_none);
  EXPECT_EQ(none, std::vector<std::uint8_t>());
  SharedBytes some = std::vector<std::uint8_t>{1, 2, 3};
  EXPECT_FALSE(some == none);
  some.clear();
  EXPECT_TRUE(some.empty());
}

}  // namespace posable::scene
