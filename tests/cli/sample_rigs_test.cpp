// Rigging every sample model: the properties every rig must have, on real files.

#include <gtest/gtest.h>

#include <editor/model_rig.h>
#include <rigging/heat_weights.h>
#include <rigging/skeleton.h>
#include <scene/import.h>

#include "../scene/test_files.h"

namespace posable {
namespace {

class SampleRig : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleRig, FullWeightsArePartitionsOfUnity) {
  const scene::LoadResult loaded = scene::load_model(GetParam());
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const editor::FlatMesh flat = editor::flatten(loaded.model);
  const rigging::PrepareResult prepared = rigging::prepare_mesh(flat.positions, flat.triangles);
  ASSERT_TRUE(prepared.ok()) << prepared.error;
  const rigging::CollapseHistory history = rigging::build_collapse_history(prepared.mesh);
  rigging::HeatSolver solver(prepared.mesh);
  for (int handles : {6, 20}) {
    const rigging::Skeleton skeleton =
        rigging::build_skeleton(rigging::sphere_mesh_at(history, handles));
    const rigging::HeatWeights h = solver.solve(skeleton.joints);
    ASSERT_TRUE(h.ok()) << h.error;
    EXPECT_GE(h.weights.minCoeff(), 0.0f);
    const Eigen::VectorXd sums = h.weights.cast<double>().rowwise().sum();
    EXPECT_LE((sums.array() - 1.0).abs().maxCoeff(), 1e-6) << handles;
  }
}

TEST_P(SampleRig, SkinOnTheModelsOwnVerticesIsValid) {
  scene::LoadResult loaded = scene::load_model(GetParam());
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  scene::Model& model = loaded.model;
  auto created = editor::ModelRigger::create(model);
  ASSERT_TRUE(created.rigger) << created.error;
  const rigging::RigResult r = created.rigger->rig(model, 12);
  ASSERT_TRUE(r.ok()) << r.error;
  const auto joints = static_cast<int>(model.skeleton.joints.size());
  EXPECT_EQ(joints, r.rig.report.handles);
  EXPECT_GE(r.rig.report.roots, 1);
  for (int j = 0; j < joints; ++j) EXPECT_LT(model.skeleton.joints[j].parent, j);
  for (const scene::Mesh& mesh : model.meshes) {
    ASSERT_EQ(mesh.weights.size(), mesh.positions.size());
    const bool second = mesh.has_second_influences();
    EXPECT_TRUE(second || mesh.joints_1.empty());
    for (std::size_t v = 0; v < mesh.weights.size(); ++v) {
      const glm::vec4 w = mesh.weights[v];
      const glm::vec4 w1 = second ? mesh.weights_1[v] : glm::vec4(0.0f);
      EXPECT_NEAR(w.x + w.y + w.z + w.w + w1.x + w1.y + w1.z + w1.w, 1.0f, 1e-6f);
      for (int k = 0; k < 4; ++k) {
        EXPECT_GE(w[k], 0.0f);
        EXPECT_GE(w1[k], 0.0f);
        EXPECT_LE(w1[k], w[3]);  // the second set holds the smaller weights
        EXPECT_LT(mesh.joints[v][k], joints);
        if (second) {
          EXPECT_LT(mesh.joints_1[v][k], joints);
        }
      }
    }
  }
  // Joints sit where the model is: inside its bounding box, grown by the joint's radius and 1% of
  // the diagonal (spheres fitted to the open end of a leg may sit just past it).
  const auto [lo, hi] = model.bounds();
  const float slack = 0.01f * glm::length(hi - lo);
  for (const scene::Joint& j : model.skeleton.joints) {
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(j.rest_position, lo - j.radius - slack)));
    EXPECT_TRUE(glm::all(glm::lessThanEqual(j.rest_position, hi + j.radius + slack)));
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, SampleRig, ::testing::ValuesIn(scene::testing::sample_models()),
                         [](const auto& param_info) {
                           std::string name =
                               std::filesystem::path(param_info.param).stem().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace posable
