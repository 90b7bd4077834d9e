// Import of the sample models, checked against counts read independently: OBJ text parsed here,
// glTF through tinygltf directly.

#include <scene/import.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "test_files.h"

namespace posable::scene {
namespace {

using testing::ScratchDir;
using testing::read_text;
using testing::write_file;

struct Counts {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
};

// Triangles (polygons fanned) and distinct output vertices of an OBJ: one per referenced vertex,
// or per referenced (vertex, texture coordinate value) pair when faces carry texture coordinates.
Counts obj_counts(const std::string& path) {
  std::istringstream in(read_text(path));
  std::vector<std::pair<float, float>> uvs;
  std::set<std::tuple<long, float, float>> corners;
  Counts c;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "vt") {
      float u = 0;
      float v = 0;
      ls >> u >> v;
      uvs.emplace_back(u, v);
    } else if (tag == "f") {
      std::string corner;
      std::size_t k = 0;
      while (ls >> corner) {
        ++k;
        const long vi = std::stol(corner);
        const auto slash = corner.find('/');
        float u = 0;
        float v = 0;
        if (slash != std::string::npos && slash + 1 < corner.size() && corner[slash + 1] != '/') {
          const long ti = std::stol(corner.substr(slash + 1));
          std::tie(u, v) = uvs.at(static_cast<std::size_t>(ti - 1));
        }
        corners.emplace(vi, u, v);
      }
      c.triangles += k - 2;
    }
  }
  c.vertices = corners.size();
  return c;
}

void count_node(const tinygltf::Model& m, int n, Counts& c) {
  const tinygltf::Node& node = m.nodes.at(static_cast<std::size_t>(n));
  if (node.mesh >= 0) {
    for (const tinygltf::Primitive& p : m.meshes.at(static_cast<std::size_t>(node.mesh)).primitives) {
      if (p.mode != TINYGLTF_MODE_TRIANGLES) continue;
      const std::size_t verts = m.accessors.at(static_cast<std::size_t>(p.attributes.at("POSITION"))).count;
      c.vertices += verts;
      c.triangles += (p.indices >= 0 ? m.accessors.at(static_cast<std::size_t>(p.indices)).count : verts) / 3;
    }
  }
  for (int child : node.children) count_node(m, child, c);
}

Counts gltf_counts(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err;
  std::string warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  Counts c;
  const int scene = m.defaultScene >= 0 ? m.defaultScene : 0;
  for (int root : m.scenes.at(static_cast<std::size_t>(scene)).nodes) count_node(m, root, c);
  return c;
}

TEST(Import, EverySampleModelLoadsWithIndependentCounts) {
  const std::vector<std::string> files = testing::sample_models();
  ASSERT_GE(files.size(), 13u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const LoadResult r = load_model(path);
    ASSERT_TRUE(r.ok()) << r.error;
    const Counts expected =
        path.ends_with(".obj") ? obj_counts(path) : gltf_counts(path);
    EXPECT_EQ(r.model.triangle_count(), expected.triangles);
    EXPECT_EQ(r.model.vertex_count(), expected.vertices);
    EXPECT_EQ(r.model.source_path, path);
    EXPECT_FALSE(r.model.name.empty());
    EXPECT_TRUE(r.model.skeleton.empty());
    for (const Mesh& mesh : r.model.meshes) {
      EXPECT_FALSE(mesh.name.empty());
      for (const auto* attr : {&mesh.normals}) {
        EXPECT_TRUE(attr->empty() || attr->size() == mesh.positions.size());
      }
      EXPECT_TRUE(mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size());
      EXPECT_TRUE(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
      EXPECT_TRUE(mesh.joints.empty());
      for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
      EXPECT_TRUE(mesh.material < static_cast<int>(r.model.materials.size()));
    }
  }
}

TEST(Import, KnownObjCountsFromTheFileText) {
  // Face lines counted with grep: every sample OBJ is all triangles.
  const std::map<std::string, std::size_t> triangles = {
      {"two_spheres.obj", 2112}, {"torus.obj", 4608}, {"spot.obj", 5856}, {"blub.obj", 14208}};
  for (const auto& [name, count] : triangles) {
    const LoadResult r = load_model(POSABLE_TEST_DATA "/meshes/" + name);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.model.triangle_count(), count) << name;
  }
  // Without texture coordinates every vertex of the file is used once.
  EXPECT_EQ(load_model(POSABLE_TEST_DATA "/meshes/torus.obj").model.vertex_count(), 2304u);
  EXPECT_EQ(load_model(POSABLE_TEST_DATA "/meshes/two_spheres.obj").model.vertex_count(), 1060u);
  // With them, vertices split at UV seams: at least as many as the file's positions.
  const LoadResult spot = load_model(POSABLE_TEST_DATA "/meshes/spot.obj");
  EXPECT_GE(spot.model.vertex_count(), 2930u);
  EXPECT_EQ(spot.model.meshes.at(0).uvs.size(), spot.model.vertex_count());
}

TEST(Import, GltfKeepsMaterialsTexturesAndDropsSkins) {
  const LoadResult truck = load_model(POSABLE_TEST_DATA "/meshes/cesium_milk_truck.glb");
  ASSERT_TRUE(truck.ok()) << truck.error;
  EXPECT_FALSE(truck.model.materials.empty());
  ASSERT_FALSE(truck.model.images.empty());
  const Image& image = truck.model.images[0];
  EXPECT_GT(image.width, 0);
  EXPECT_EQ(image.rgba.size(), static_cast<std::size_t>(image.width * image.height * 4));
  EXPECT_FALSE(image.encoded.empty());
  EXPECT_TRUE(image.mime_type == "image/png" || image.mime_type == "image/jpeg");
  bool textured = false;
  for (const Material& m : truck.model.materials) textured |= m.base_color_texture.texture >= 0;
  EXPECT_TRUE(textured);

  const LoadResult fox = load_model(POSABLE_TEST_DATA "/meshes/fox.glb");
  ASSERT_TRUE(fox.ok()) << fox.error;
  EXPECT_TRUE(fox.model.skeleton.empty());
  bool said_skin = false;
  for (const std::string& w : fox.warnings) said_skin |= w.find("skin") != std::string::npos;
  EXPECT_TRUE(said_skin);
}

// A two-node glTF with a strip, a fan, a mirrored node and normalized byte colours, built here.
std::string small_gltf() {
  // Buffer: 4 positions (48 bytes), 4 normals (48), 4 RGBA8 colours (16), 4 u16 indices (8).
  std::vector<unsigned char> bin;
  const auto put_f = [&](float f) {
    unsigned char b[4];
    std::memcpy(b, &f, 4);
    bin.insert(bin.end(), b, b + 4);
  };
  for (float p : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f}) put_f(p);
  for (int i = 0; i < 4; ++i) {
    put_f(0.f);
    put_f(0.f);
    put_f(1.f);
  }
  for (int i = 0; i < 4; ++i) bin.insert(bin.end(), {255, 0, 0, 255});
  for (unsigned short i : {0, 1, 2, 3}) bin.insert(bin.end(), {static_cast<unsigned char>(i), 0});
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < bin.size(); i += 3) {
    const unsigned v = static_cast<unsigned>(bin[i]) << 16 |
                       (i + 1 < bin.size() ? static_cast<unsigned>(bin[i + 1]) << 8 : 0u) |
                       (i + 2 < bin.size() ? bin[i + 2] : 0u);
    b64 += table[(v >> 18) & 63];
    b64 += table[(v >> 12) & 63];
    b64 += i + 1 < bin.size() ? table[(v >> 6) & 63] : '=';
    b64 += i + 2 < bin.size() ? table[v & 63] : '=';
  }
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
  "nodes":[{"mesh":0,"translation":[10,0,0]},{"mesh":1,"scale":[-1,1,1]}],
  "meshes":[{"name":"strip","primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"COLOR_0":2},
             "indices":3,"mode":5}]},
            {"name":"fan","primitives":[{"attributes":{"POSITION":0},"mode":6},
                                        {"attributes":{"POSITION":0},"mode":1}]}],
  "accessors":[
    {"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
    {"bufferView":0,"byteOffset":48,"componentType":5126,"count":4,"type":"VEC3"},
    {"bufferView":0,"byteOffset":96,"componentType":5121,"normalized":true,"count":4,"type":"VEC4"},
    {"bufferView":0,"byteOffset":112,"componentType":5123,"count":4,"type":"SCALAR"}],
  "bufferViews":[{"buffer":0,"byteLength":120}],
  "buffers":[{"byteLength":120,"uri":"data:application/octet-stream;base64,)" +
         b64 + R"("}]})";
}

TEST(Import, StripsFansTransformsAndNormalizedColours) {
  ScratchDir dir("import_small");
  write_file(dir.file("small.gltf"), small_gltf());
  const LoadResult r = load_model(dir.file("small.gltf"));
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.model.meshes.size(), 2u);
  const Mesh& strip = r.model.meshes[0];
  EXPECT_EQ(strip.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
  EXPECT_FLOAT_EQ(strip.positions[1].x, 11.0f);  // translated by the node
  ASSERT_EQ(strip.colors.size(), 4u);
  EXPECT_FLOAT_EQ(strip.colors[0].x, 1.0f);
  EXPECT_FLOAT_EQ(strip.colors[0].y, 0.0f);
  const Mesh& fan = r.model.meshes[1];
  EXPECT_FLOAT_EQ(fan.positions[1].x, -1.0f);  // mirrored
  ASSERT_EQ(fan.indices.size(), 6u);
  // The mirror flips winding back so the face still points where the file's did (+z here).
  const glm::vec3 n = glm::cross(fan.positions[fan.indices[1]] - fan.positions[fan.indices[0]],
                                 fan.positions[fan.indices[2]] - fan.positions[fan.indices[0]]);
  EXPECT_GT(n.z, 0.0f);
  bool said_lines = false;
  for (const std::string& w : r.warnings) said_lines |= w.find("lines") != std::string::npos;
  EXPECT_TRUE(said_lines);
}

TEST(Import, ExtensionIsCaseInsensitiveAndGlbFoundByContent) {
  ScratchDir dir("import_ext");
  std::filesystem::copy_file(POSABLE_TEST_DATA "/meshes/torus.obj", dir.file("TORUS.OBJ"));
  std::filesystem::copy_file(POSABLE_TEST_DATA "/meshes/kenney_chair.glb", dir.file("chair.bin"));
  const LoadResult obj = load_model(dir.file("TORUS.OBJ"));
  ASSERT_TRUE(obj.ok()) << obj.error;
  EXPECT_EQ(obj.model.triangle_count(), 4608u);
  const LoadResult glb = load_model(dir.file("chair.bin"));
  ASSERT_TRUE(glb.ok()) << glb.error;
  EXPECT_GT(glb.model.triangle_count(), 0u);
  EXPECT_EQ(glb.model.name, "chair");
}

TEST(Import, MissingFileAndFolderNameThePath) {
  const LoadResult missing = load_model("/nonexistent/model.glb");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.error.find("/nonexistent/model.glb"), std::string::npos);
  EXPECT_NE(missing.error.find("does not exist"), std::string::npos);
  const LoadResult folder = load_model(POSABLE_TEST_DATA);
  EXPECT_FALSE(folder.ok());
  EXPECT_NE(folder.error.find("folder"), std::string::npos);
}

}  // namespace
}  // namespace posable::scene
