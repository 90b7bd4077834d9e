// Pose transfer and baking against the CPU reference skinning.
#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include <editor/model_rig.h>
#include <editor/pose_transfer.h>
#include <scene/import.h>

using namespace posable;

namespace {

scene::Model rigged_trex(int handles) {
  scene::LoadResult loaded = scene::load_model(std::string(POSABLE_ASSETS) + "/models/trex.glb");
  EXPECT_TRUE(loaded.ok()) << loaded.error;
  editor::ModelRigger::Created made = editor::ModelRigger::create(loaded.model);
  EXPECT_TRUE(made.rigger) << made.error;
  EXPECT_TRUE(made.rigger->rig(loaded.model, handles).ok());
  return loaded.model;
}

}  // namespace

TEST(PoseTransfer, FittingARigToItsOwnPoseGivesThePoseBack) {
  const scene::Model model = rigged_trex(12);
  scene::Pose pose = scene::rest_pose(model.skeleton);
  for (std::size_t j = 0; j < pose.local.size(); j += 3) {
    pose.local[j].rotation = glm::angleAxis(0.2f + 0.05f * j, glm::vec3(0.0f, 0.0f, 1.0f));
  }
  const std::vector<glm::vec3> target = editor::posed_positions(model, pose);
  const scene::Pose fitted = editor::fit_pose(model, target);
  const std::vector<glm::vec3> back = editor::posed_positions(model, fitted);
  const auto bounds = std::make_pair(target.front(), target.front());
  double worst = 0.0;
  for (std::size_t i = 0; i < back.size(); ++i) {
    worst = std::max(worst, double(glm::length(back[i] - target[i])));
  }
  (void)bounds;
  // Joints whose vertices all follow them rigidly come back exactly; blended ones within a
  // little of the model's scale.
  float size = 0.0f;
  for (const glm::vec3& p : target) size = std::max(size, glm::length(p - target.front()));
  EXPECT_LT(worst, 0.03 * size);
}

TEST(PoseTransfer, BakingMatchesTheCpuSkinningAndDropsTheRig) {
  const scene::Model model = rigged_trex(10);
  scene::Pose pose = scene::rest_pose(model.skeleton);
  pose.local.back().rotation = glm::angleAxis(0.8f, glm::vec3(1.0f, 0.0f, 0.0f));
  const scene::Model baked = editor::bake_pose(model, pose);
  EXPECT_TRUE(baked.skeleton.empty());
  const std::vector<glm::vec3> posed = editor::posed_positions(model, pose);
  std::size_t v = 0;
  for (const scene::Mesh& mesh : baked.meshes) {
    EXPECT_TRUE(mesh.joints.empty());
    EXPECT_TRUE(mesh.weights.empty());
    for (const glm::vec3& p : mesh.positions) EXPECT_EQ(p, posed[v++]);
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
  }
}
