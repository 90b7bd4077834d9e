// GLB export: a round trip read back with tinygltf directly, and every sample model, static and
// with a synthetic skin, passed through the Khronos glTF-Validator.

#include <scene/export.h>
#include <scene/import.h>
#include <scene/pose.h>
#include <scene/skinning.h>

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/gtc/quaternion.hpp>

#include "gltf_joints.h"
#include "test_files.h"

namespace posable::scene {
namespace {

using testing::ScratchDir;

// Gives a model `joint_count` joints spread along the longest axis of its bounds, in `roots`
// chains, and weights from inverse squared distance to the `influences` nearest joints (3: the
// 4th slot unused; up to 8, the rest in joints_1/weights_1).
void add_synthetic_skin(Model& model, int joint_count, int roots = 1, int influences = 3) {
  const auto [lo, hi] = model.bounds();
  const glm::vec3 size = hi - lo;
  const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
  model.skeleton.joints.clear();
  const int per_chain = (joint_count + roots - 1) / roots;
  for (int j = 0; j < joint_count; ++j) {
    Joint joint;
    joint.name = std::string("joint_").append(std::to_string(j));
    joint.parent = j % per_chain == 0 ? -1 : j - 1;
    joint.rest_position = (lo + hi) * 0.5f;
    joint.rest_position[axis] =
        lo[axis] + size[axis] * (static_cast<float>(j) + 0.5f) / static_cast<float>(joint_count);
    joint.radius = size[axis] / static_cast<float>(joint_count);
    model.skeleton.joints.push_back(joint);
  }
  const float scale2 = glm::dot(size, size) + 1e-12f;
  for (Mesh& m : model.meshes) {
    m.joints.assign(m.positions.size(), glm::u16vec4(0));
    m.weights.assign(m.positions.size(), glm::vec4(0.0f));
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      std::vector<std::pair<float, int>> by_distance;
      for (int j = 0; j < joint_count; ++j) {
        const glm::vec3 d =
            m.positions[v] - model.skeleton.joints[static_cast<std::size_t>(j)].rest_position;
        by_distance.emplace_back(glm::dot(d, d) / scale2, j);
      }
      const int used = std::min(influences, joint_count);
      std::partial_sort(by_distance.begin(), by_distance.begin() + used, by_distance.end());
      if (influences > 4 && m.joints_1.size() != m.positions.size()) {
        m.joints_1.assign(m.positions.size(), glm::u16vec4(0));
        m.weights_1.assign(m.positions.size(), glm::vec4(0.0f));
      }
      float total = 0.0f;
      for (int k = 0; k < used; ++k) {
        const float w = 1.0f / (by_distance[static_cast<std::size_t>(k)].first + 1e-4f);
        const auto j = static_cast<std::uint16_t>(by_distance[static_cast<std::size_t>(k)].second);
        if (k < 4) {
          m.joints[v][k] = j;
          m.weights[v][k] = w;
        } else {
          m.joints_1[v][k - 4] = j;
          m.weights_1[v][k - 4] = w;
        }
        total += w;
      }
      m.weights[v] /= total;
      if (influences > 4) m.weights_1[v] /= total;
    }
  }
}

template <typename T>
std::vector<T> read_all(const tinygltf::Model& m, int accessor, int components) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
  const tinygltf::BufferView& view = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const int stride = a.ByteStride(view);
  EXPECT_EQ(stride, static_cast<int>(sizeof(T)) * components);
  std::vector<T> out(a.count * static_cast<std::size_t>(components));
  std::memcpy(out.data(), m.buffers.at(0).data.data() + view.byteOffset + a.byteOffset,
              out.size() * sizeof(T));
  return out;
}

tinygltf::Model load_with_tinygltf(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err;
  std::string warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  return m;
}

TEST(Export, RoundTripKeepsVerticesWeightsAndJoints) {
  ScratchDir dir("export_round_trip");
  LoadResult r = load_model(POSABLE_TEST_DATA "/meshes/cesium_milk_truck.glb");
  ASSERT_TRUE(r.ok()) << r.error;
  Model& model = r.model;
  add_synthetic_skin(model, 3);
  const std::string path = dir.file("truck.glb");
  ASSERT_TRUE(save_glb(model, path).ok());

  const tinygltf::Model m = load_with_tinygltf(path);
  ASSERT_EQ(m.skins.size(), 1u);
  const tinygltf::Skin& skin = m.skins[0];
  ASSERT_EQ(skin.joints.size(), 3u);
  EXPECT_EQ(skin.skeleton, skin.joints[0]);
  // Each joint node stands at its rest position with its +Y along its bone (to the child; the
  // leaf carries on from its parent), and the inverse bind matrices undo exactly that frame.
  const std::vector<glm::mat4> globals = test::node_globals(m);
  const std::vector<glm::mat4> ibm = test::inverse_binds(m, skin);
  ASSERT_EQ(ibm.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    const tinygltf::Node& node = m.nodes.at(static_cast<std::size_t>(skin.joints[j]));
    EXPECT_EQ(node.name, model.skeleton.joints[j].name);
    const glm::mat4& g = globals.at(static_cast<std::size_t>(skin.joints[j]));
    const glm::vec3 rest = model.skeleton.joints[j].rest_position;
    EXPECT_LT(glm::length(glm::vec3(g[3]) - rest), 1e-5f * (1.0f + glm::length(rest)));
    const glm::vec3 bone = j < 2 ? model.skeleton.joints[j + 1].rest_position - rest
                                 : rest - model.skeleton.joints[j - 1].rest_position;
    EXPECT_GT(glm::dot(glm::normalize(glm::vec3(g[1])), glm::normalize(bone)), 1.0f - 1e-4f)
        << "joint " << j << "'s +Y is not along its bone";
    EXPECT_LT(test::max_difference(g * ibm[j], glm::mat4(1.0f)), 1e-5f) << "joint " << j;
    if (j > 0) {
      const auto& parent = m.nodes.at(static_cast<std::size_t>(skin.joints[j - 1]));
      ASSERT_EQ(parent.children.size(), 1u);
      EXPECT_EQ(parent.children[0], skin.joints[j]);
    }
  }

  // Meshes come back in order, one primitive each, drawn by skinned root nodes.
  ASSERT_EQ(m.meshes.size(), model.meshes.size());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    const Mesh& mesh = model.meshes[i];
    const tinygltf::Primitive& p = m.meshes[i].primitives.at(0);
    const auto positions = read_all<float>(m, p.attributes.at("POSITION"), 3);
    const auto weights = read_all<float>(m, p.attributes.at("WEIGHTS_0"), 4);
    const auto joints = read_all<std::uint8_t>(m, p.attributes.at("JOINTS_0"), 4);
    ASSERT_EQ(positions.size(), mesh.positions.size() * 3);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      float sum = 0.0f;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(positions[3 * v + static_cast<std::size_t>(k)], mesh.positions[v][k], 1e-6f);
      }
      for (int k = 0; k < 4; ++k) {
        const std::size_t s = 4 * v + static_cast<std::size_t>(k);
        EXPECT_NEAR(weights[s], mesh.weights[v][k], 1e-5f);
        if (mesh.weights[v][k] > 0.0f) {
          EXPECT_EQ(joints[s], mesh.joints[v][k]);
        } else {
          EXPECT_EQ(joints[s], 0);
        }
        sum += weights[s];
      }
      EXPECT_NEAR(sum, 1.0f, 1e-6f);
      ++checked;
    }
    if (p.indices >= 0) {
      const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(p.indices));
      EXPECT_EQ(a.count, mesh.indices.size());
    }
  }
  EXPECT_EQ(checked, model.vertex_count());

  // Our own reader sees the same geometry (the skin is dropped, placement kept at rest).
  const LoadResult back = load_model(path);
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.model.vertex_count(), model.vertex_count());
  EXPECT_EQ(back.model.triangle_count(), model.triangle_count());
  EXPECT_EQ(back.model.images.size(), model.images.size());
  EXPECT_EQ(back.model.materials.size(), model.materials.size());
  ASSERT_FALSE(back.model.meshes.empty());
  for (std::size_t v = 0; v < model.meshes[0].positions.size(); ++v) {
    EXPECT_NEAR(glm::distance(back.model.meshes[0].positions[v], model.meshes[0].positions[v]),
                0.0f, 1e-5f);
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);  // no temporary file left behind
}

TEST(Export, PoseIsWrittenAsJointTransforms) {
  ScratchDir dir("export_pose");
  LoadResult r = load_model(POSABLE_TEST_DATA "/meshes/torus.obj");
  ASSERT_TRUE(r.ok()) << r.error;
  add_synthetic_skin(r.model, 3);
  Pose pose = rest_pose(r.model.skeleton);
  pose.local[1].rotation = glm::angleAxis(0.5f, glm::vec3(0.0f, 0.0f, 1.0f));
  pose.local[2].translation += glm::vec3(0.0f, 0.25f, 0.0f);
  ExportOptions options;
  options.pose = &pose;
  const std::string path = dir.file("posed.glb");
  ASSERT_TRUE(save_glb(r.model, path, options).ok());
  // Any viewer's joint world transform times its inverse bind matrix is Posable's palette.
  const tinygltf::Model m = load_with_tinygltf(path);
  const std::vector<glm::mat4> globals = test::node_globals(m);
  const std::vector<glm::mat4> ibm = test::inverse_binds(m, m.skins.at(0));
  const std::vector<glm::mat4> palette = skinning_palette(r.model.skeleton, pose);
  ASSERT_EQ(ibm.size(), palette.size());
  for (std::size_t j = 0; j < palette.size(); ++j) {
    const glm::mat4 g = globals.at(static_cast<std::size_t>(m.skins.at(0).joints.at(j)));
    EXPECT_LT(test::max_difference(g * ibm[j], palette[j]), 1e-5f) << "joint " << j;
  }
  // Opened again, the file is the model as posed (what a viewer shows), not at rest.
  const LoadResult back = load_model(path);
  ASSERT_TRUE(back.ok()) << back.error;
  const SkinnedVertices posed = skin_mesh(r.model.meshes.at(0), palette, SkinningMethod::Linear);
  ASSERT_EQ(back.model.meshes.at(0).positions.size(), posed.positions.size());
  float worst = 0.0f;
  for (std::size_t v = 0; v < posed.positions.size(); ++v) {
    worst = std::max(worst, glm::distance(back.model.meshes[0].positions[v], posed.positions[v]));
  }
  EXPECT_LT(worst, 1e-4f);

  Pose wrong = pose;
  wrong.local.pop_back();
  options.pose = &wrong;
  const std::string error = save_glb(r.model, dir.file("wrong.glb"), options).message();
  EXPECT_NE(error.find("pose"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(dir.file("wrong.glb")));
}

TEST(Export, EightInfluencesAreWrittenAsTwoSets) {
  ScratchDir dir("export_eight");
  LoadResult r = load_model(POSABLE_TEST_DATA "/meshes/spot.obj");
  ASSERT_TRUE(r.ok()) << r.error;
  add_synthetic_skin(r.model, 12, 1, 7);
  const Mesh& mesh = r.model.meshes.at(0);
  ASSERT_TRUE(mesh.has_second_influences());
  Pose pose = rest_pose(r.model.skeleton);
  for (std::size_t j = 1; j < pose.local.size(); ++j) {
    pose.local[j].rotation = glm::angleAxis(0.2f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f)));
  }
  const std::string rest_path = dir.file("eight.glb");
  ASSERT_TRUE(save_glb(r.model, rest_path).ok());
  ExportOptions options;
  options.pose = &pose;
  const std::string posed_path = dir.file("eight_posed.glb");
  ASSERT_TRUE(save_glb(r.model, posed_path, options).ok());

  // JOINTS_0/WEIGHTS_0 hold the first 4, JOINTS_1/WEIGHTS_1 the other 4; all 8 sum to 1.
  const tinygltf::Model m = load_with_tinygltf(rest_path);
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  ASSERT_EQ(p.attributes.count("JOINTS_1"), 1u);
  ASSERT_EQ(p.attributes.count("WEIGHTS_1"), 1u);
  EXPECT_EQ(p.attributes.count("JOINTS_2"), 0u);
  const auto w0 = read_all<float>(m, p.attributes.at("WEIGHTS_0"), 4);
  const auto w1 = read_all<float>(m, p.attributes.at("WEIGHTS_1"), 4);
  const auto j1 = read_all<std::uint8_t>(m, p.attributes.at("JOINTS_1"), 4);
  ASSERT_EQ(w1.size(), 4 * mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < 4; ++k) {
      sum += w0[4 * v + k] + w1[4 * v + k];
      EXPECT_NEAR(w1[4 * v + k], mesh.weights_1[v][static_cast<int>(k)], 1e-5f);
      if (w1[4 * v + k] > 0.0f) {
        EXPECT_EQ(j1[4 * v + k], mesh.joints_1[v][static_cast<int>(k)]);
      }
    }
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }

  // A viewer's joint world transforms times the inverse bind matrices are the pose's palette, so
  // it skins the 8 influences as the CPU reference does.
  const tinygltf::Model posed = load_with_tinygltf(posed_path);
  const std::vector<glm::mat4> globals = test::node_globals(posed);
  const std::vector<glm::mat4> ibm = test::inverse_binds(posed, posed.skins.at(0));
  const std::vector<glm::mat4> palette = skinning_palette(r.model.skeleton, pose);
  ASSERT_EQ(ibm.size(), palette.size());
  for (std::size_t j = 0; j < palette.size(); ++j) {
    const glm::mat4 g = globals.at(static_cast<std::size_t>(posed.skins.at(0).joints.at(j)));
    EXPECT_LT(test::max_difference(g * ibm[j], palette[j]), 1e-5f) << "joint " << j;
  }

  const std::string missing = testing::validator_missing();
  if (!missing.empty()) GTEST_SKIP() << "glTF-Validator not available: " << missing;
  std::string report;
  EXPECT_EQ(testing::run_validator({rest_path, posed_path}, report), 0) << report;
  EXPECT_EQ(report.find("  warning"), std::string::npos) << report;
}

TEST(Export, RiggedMeshWithoutSkinIsAnError) {
  ScratchDir dir("export_bad");
  LoadResult r = load_model(POSABLE_TEST_DATA "/meshes/torus.obj");
  ASSERT_TRUE(r.ok());
  add_synthetic_skin(r.model, 2);
  r.model.meshes[0].weights.clear();
  const std::string error = save_glb(r.model, dir.file("x.glb")).message();
  EXPECT_NE(error.find("x.glb"), std::string::npos);
  EXPECT_NE(error.find("skin"), std::string::npos);
  EXPECT_FALSE(save_glb(Model{}, dir.file("empty.glb")).ok());
  EXPECT_FALSE(save_glb(r.model, "/nonexistent/folder/x.glb").ok());
}

// A textured quad built in code, its image only decoded pixels (export encodes it as PNG).
Model code_built_quad() {
  Model model;
  model.name = "quad";
  Mesh mesh;
  mesh.name = "quad";
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.normals.assign(4, glm::vec3(0, 0, 2));  // not unit: export normalizes
  mesh.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  mesh.colors.assign(4, glm::vec4(1.5f, 0.5f, 0.25f, 1.0f));  // clamped to [0, 1]
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.material = 0;
  model.meshes.push_back(mesh);
  Image image;
  image.name = "checker";
  image.width = 2;
  image.height = 2;
  image.rgba =
      std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  model.images.push_back(image);
  model.samplers.push_back({});
  model.textures.push_back({0, 0});
  Material material;
  material.name = "checker";
  material.base_color_texture.texture = 0;
  material.normal_texture.texture = 0;
  material.alpha_mode = AlphaMode::Mask;
  material.double_sided = true;
  model.materials.push_back(material);
  return model;
}

TEST(Export, CodeBuiltModelGetsPngImageTangentsAndHandleRadii) {
  ScratchDir dir("export_code");
  Model model = code_built_quad();
  add_synthetic_skin(model, 2);
  const std::string path = dir.file("quad.glb");
  ASSERT_TRUE(save_glb(model, path).ok());
  const tinygltf::Model m = load_with_tinygltf(path);
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  EXPECT_EQ(m.images[0].width, 2);
  EXPECT_EQ(m.images[0].image.at(4), 0);  // second pixel is green
  EXPECT_EQ(m.images[0].image.at(5), 255);
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  ASSERT_EQ(p.attributes.count("TANGENT"), 1u);
  const auto tangents = read_all<float>(m, p.attributes.at("TANGENT"), 4);
  EXPECT_NEAR(tangents[0], 1.0f, 1e-6f);  // u grows along +x
  EXPECT_NEAR(std::abs(tangents[3]), 1.0f, 1e-6f);
  const auto normals = read_all<float>(m, p.attributes.at("NORMAL"), 3);
  EXPECT_NEAR(normals[2], 1.0f, 1e-6f);
  const auto colors = read_all<float>(m, p.attributes.at("COLOR_0"), 4);
  EXPECT_FLOAT_EQ(colors[0], 1.0f);
  EXPECT_EQ(m.materials.at(0).alphaMode, "MASK");
  EXPECT_TRUE(m.materials.at(0).doubleSided);
  const tinygltf::Node& joint = m.nodes.at(static_cast<std::size_t>(m.skins.at(0).joints.at(0)));
  ASSERT_TRUE(joint.extras.Has("posable_radius"));
  EXPECT_NEAR(joint.extras.Get("posable_radius").GetNumberAsDouble(),
              model.skeleton.joints[0].radius, 1e-6);

  const std::string missing = testing::validator_missing();
  if (!missing.empty()) GTEST_SKIP() << "glTF-Validator not available: " << missing;
  std::string report;
  EXPECT_EQ(testing::run_validator({path}, report), 0) << report;
  EXPECT_EQ(report.find("  warning"), std::string::npos) << report;
}

TEST(Export, EverySampleModelPassesTheValidatorStaticAndSkinned) {
  const std::string missing = testing::validator_missing();
  if (!missing.empty()) GTEST_SKIP() << "glTF-Validator not available: " << missing;
  ScratchDir dir("export_validate");
  std::vector<std::string> written;
  for (const std::string& path : testing::sample_models()) {
    SCOPED_TRACE(path);
    LoadResult r = load_model(path);
    ASSERT_TRUE(r.ok()) << r.error;
    const std::string stem = std::filesystem::path(path).stem().string();
    written.push_back(dir.file(stem + "_static.glb"));
    ASSERT_TRUE(save_glb(r.model, written.back()).ok());
    add_synthetic_skin(r.model, 3);
    written.push_back(dir.file(stem + "_skinned.glb"));
    ASSERT_TRUE(save_glb(r.model, written.back()).ok());
  }
  // A forest of 300 joints in two chains: unsigned short joints and a common root node.
  LoadResult spot = load_model(POSABLE_TEST_DATA "/meshes/spot.obj");
  ASSERT_TRUE(spot.ok());
  add_synthetic_skin(spot.model, 300, 2);
  written.push_back(dir.file("spot_forest.glb"));
  ASSERT_TRUE(save_glb(spot.model, written.back()).ok());
  const tinygltf::Model forest = load_with_tinygltf(written.back());
  EXPECT_EQ(forest.skins.at(0).joints.size(), 300u);
  EXPECT_EQ(forest.nodes.at(static_cast<std::size_t>(forest.skins[0].skeleton)).name, "skeleton");
  EXPECT_EQ(forest.accessors
                .at(static_cast<std::size_t>(
                    forest.meshes.at(0).primitives.at(0).attributes.at("JOINTS_0")))
                .componentType,
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);

  std::string report;
  const int status = testing::run_validator(written, report);
  EXPECT_EQ(status, 0) << report;
  // Warnings are not failures for the validator, but Posable's files should have none.
  EXPECT_EQ(report.find("  warning"), std::string::npos) << report;
  std::cout << report;
}

}  // namespace
}  // namespace posable::scene
