// Import of the sample models, checked against counts read independently: OBJ text parsed here,
// glTF through tinygltf directly.

#include <scene/import.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "test_files.h"

namespace posable::scene {
namespace {

using testing::read_text;
using testing::ScratchDir;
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
    for (const tinygltf::Primitive& p :
         m.meshes.at(static_cast<std::size_t>(node.mesh)).primitives) {
      if (p.mode != TINYGLTF_MODE_TRIANGLES) continue;
      const std::size_t verts =
          m.accessors.at(static_cast<std::size_t>(p.attributes.at("POSITION"))).count;
      c.vertices += verts;
      c.triangles +=
          (p.indices >= 0 ? m.accessors.at(static_cast<std::size_t>(p.indices)).count : verts) / 3;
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
    const Counts expected = path.ends_with(".obj") ? obj_counts(path) : gltf_counts(path);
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

// A unit cube's 8 corners and 6 quads, written in each polygon format; 12 triangles each.
const char* const cube_vertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
const char* const cube_faces = "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

std::string binary_ply_cube() {
  std::string s =
      "ply\r\nformat binary_little_endian 1.0\r\ncomment made in a test\r\nelement vertex 8\r\n"
      "property float x\r\nproperty float y\r\nproperty float z\r\nelement face 6\r\n"
      "property list uchar int vertex_indices\r\nend_header\r\n";
  std::istringstream v(cube_vertices);
  float x = 0;
  while (v >> x) s.append(reinterpret_cast<const char*>(&x), 4);
  std::istringstream f(cube_faces);
  int n = 0;
  while (f >> n) {
    s.push_back(static_cast<char>(n));
    for (int k = 0; k < n; ++k) {
      int i = 0;
      f >> i;
      s.append(reinterpret_cast<const char*>(&i), 4);
    }
  }
  return s;
}

std::string stl_triangles(bool binary) {
  // A tetrahedron: 4 triangles over 4 corners.
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int t[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  std::string s;
  if (binary) {
    s = std::string(80, ' ');
    const std::uint32_t n = 4;
    s.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& tri : t) {
      const float zero[3] = {0, 0, 0};
      s.append(reinterpret_cast<const char*>(zero), 12);
      for (int k = 0; k < 3; ++k) s.append(reinterpret_cast<const char*>(p[tri[k]]), 12);
      s.append(2, '\0');
    }
  } else {
    s = "solid tetra\n";
    for (const auto& tri : t) {
      s += "facet normal 0 0 0\nouter loop\n";
      for (int k = 0; k < 3; ++k) {
        s += "vertex " + std::to_string(p[tri[k]][0]) + " " + std::to_string(p[tri[k]][1]) + " " +
             std::to_string(p[tri[k]][2]) + "\n";
      }
      s += "endloop\nendfacet\n";
    }
    s += "endsolid tetra\n";
  }
  return s;
}

TEST(Import, PolygonFormatsTriangulatePolygons) {
  ScratchDir dir("import_formats");
  const std::string ascii_ply = std::string("ply\nformat ascii 1.0\nelement vertex 8\n") +
                                "property float x\nproperty float y\nproperty float z\n" +
                                "element face 6\nproperty list uchar int vertex_indices\n" +
                                "end_header\n" + cube_vertices + cube_faces;
  write_file(dir.file("ascii.ply"), ascii_ply);
  write_file(dir.file("binary.ply"), binary_ply_cube());
  write_file(dir.file("cube.off"),
             std::string("OFF\n# a comment\n8 6 12\n") + cube_vertices + cube_faces);
  write_file(dir.file("same_line.off"), std::string("OFF 8 6 12\n") + cube_vertices + cube_faces);
  write_file(dir.file("ascii.stl"), stl_triangles(false));
  write_file(dir.file("binary.stl"), stl_triangles(true));
  write_file(dir.file("quads.obj"), std::string("mtllib ../../nowhere.mtl\n") +
                                        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n" +
                                        "f 1 2 3 4\nf -4 -1 -3\n");
  const std::vector<std::pair<std::string, std::size_t>> cases = {
      {"ascii.ply", 12}, {"binary.ply", 12}, {"cube.off", 12}, {"same_line.off", 12},
      {"ascii.stl", 4},  {"binary.stl", 4},  {"quads.obj", 3}};
  for (const auto& [name, triangles] : cases) {
    SCOPED_TRACE(name);
    const LoadResult r = load_model(dir.file(name));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.model.triangle_count(), triangles);
    glm::vec3 hi(-1e9f);
    for (const glm::vec3& p : r.model.meshes.at(0).positions) hi = glm::max(hi, p);
    EXPECT_GE(hi.x, 1.0f);
  }
  // The cube keeps its 8 corners; STL's 12 separate corners become the tetrahedron's 4.
  EXPECT_EQ(load_model(dir.file("binary.ply")).model.vertex_count(), 8u);
  EXPECT_EQ(load_model(dir.file("cube.off")).model.vertex_count(), 8u);
  EXPECT_EQ(load_model(dir.file("binary.stl")).model.vertex_count(), 4u);
  EXPECT_EQ(load_model(dir.file("ascii.stl")).model.vertex_count(), 4u);
}

glm::vec3 face_normal(const Mesh& m, std::size_t t) {
  const glm::vec3 a = m.positions[m.indices[3 * t]];
  return glm::cross(m.positions[m.indices[3 * t + 1]] - a, m.positions[m.indices[3 * t + 2]] - a);
}

// The odd but legal files of tests/data/bad/ (see its README), checked for what they hold.
TEST(Import, PlyTriangleStripsRestartAndAlternateWinding) {
  const LoadResult r = load_model(POSABLE_TEST_DATA "/bad/tristrips.ply");
  ASSERT_TRUE(r.ok()) << r.error;
  const Mesh& m = r.model.meshes.at(0);
  ASSERT_EQ(m.indices.size(), 36u);  // 2 rows of 3 quads; the padding degenerate is dropped
  EXPECT_EQ(m.positions.size(), 12u);
  for (std::size_t t = 0; t < 12; ++t) {
    const glm::vec3 n = face_normal(m, t);
    EXPECT_NEAR(n.z, 1.0f, 1e-6f) << "triangle " << t;  // half a unit square: |n| = 1
  }
}

TEST(Import, PlyBigEndianDoublesAndUnusedElements) {
  const LoadResult r = load_model(POSABLE_TEST_DATA "/bad/big_endian_doubles.ply");
  ASSERT_TRUE(r.ok()) << r.error;
  const Mesh& m = r.model.meshes.at(0);
  EXPECT_EQ(m.indices.size(), 36u);
  ASSERT_EQ(m.colors.size(), m.positions.size());
  const auto [lo, hi] = r.model.bounds();
  EXPECT_EQ(lo, glm::vec3(0.0f));
  EXPECT_EQ(hi, glm::vec3(1.0f));
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    // red is 65535 x, blue 65535, green 0 (16-bit colours scaled to 0-1).
    EXPECT_FLOAT_EQ(m.colors[v].x, m.positions[v].x);
    EXPECT_FLOAT_EQ(m.colors[v].y, 0.0f);
    EXPECT_FLOAT_EQ(m.colors[v].z, 1.0f);
  }
  // Every face points out of the cube, as the file winds it.
  for (std::size_t t = 0; t < 12; ++t) {
    const glm::vec3 centre = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                              m.positions[m.indices[3 * t + 2]]) /
                             3.0f;
    EXPECT_GT(glm::dot(face_normal(m, t), centre - glm::vec3(0.5f)), 0.0f);
  }
  const LoadResult off = load_model(POSABLE_TEST_DATA "/bad/colour_cube.off");
  ASSERT_TRUE(off.ok()) << off.error;
  for (std::size_t v = 0; v < off.model.meshes[0].positions.size(); ++v) {
    EXPECT_FLOAT_EQ(off.model.meshes[0].colors[v].x, off.model.meshes[0].positions[v].x);
    EXPECT_FLOAT_EQ(off.model.meshes[0].colors[v].w, 1.0f);
  }
}

TEST(Import, PlyCornerTexcoordsSplitVertices) {
  const LoadResult r = load_model(POSABLE_TEST_DATA "/bad/corner_texcoords.ply");
  ASSERT_TRUE(r.ok()) << r.error;
  const Mesh& m = r.model.meshes.at(0);
  ASSERT_EQ(m.indices.size(), 6u);
  // Corners 0 and 2 carry different (u, v) in the two faces: 4 + 2 vertices.
  EXPECT_EQ(m.positions.size(), 6u);
  ASSERT_EQ(m.uvs.size(), 6u);
  EXPECT_EQ(m.uvs[m.indices[1]], glm::vec2(0.5f, 0.0f));
  EXPECT_EQ(m.uvs[m.indices[5]], glm::vec2(0.5f, 1.0f));
}

TEST(Import, ObjNegativeIndicesContinuationsAndSpacedLibraryNames) {
  const LoadResult r = load_model(POSABLE_TEST_DATA "/bad/negative_indices.obj");
  ASSERT_TRUE(r.ok()) << r.error;
  const Mesh& m = r.model.meshes.at(0);
  ASSERT_EQ(m.indices.size(), 12u);  // the continued quad (2) and the second object's 2
  // The quad is the unit square at x < 2; the second object's triangles lie at x >= 5.
  for (std::size_t t = 0; t < 4; ++t) {
    for (int k = 0; k < 3; ++k) {
      const float x = m.positions[m.indices[3 * t + static_cast<std::size_t>(k)]].x;
      EXPECT_TRUE(t < 2 ? x <= 1.0f : x >= 5.0f) << "triangle " << t;
    }
  }
  ASSERT_EQ(m.normals.size(), m.positions.size());
  EXPECT_EQ(m.normals[m.indices[0]], glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(m.uvs[m.indices[1]], glm::vec2(1.0f, 0.0f));
}

TEST(Import, ObjColoursFromAVertexOnAndCornersWithoutUvsOrNormals) {
  ScratchDir dir("import_obj_late_colour");
  write_file(dir.file("late.obj"),
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
             "v 2 0 0 1 0 0\nvt 0.5 0.25\nvn 0 2 0\nf 2/1/1 4 3\n");
  const LoadResult r = load_model(dir.file("late.obj"));
  ASSERT_TRUE(r.ok()) << r.error;
  const Mesh& m = r.model.meshes.at(0);
  // File vertex 2 twice (bare, then with its uv and normal), then vertex 4 (red).
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 2}));
  ASSERT_EQ(m.positions.size(), 5u);
  ASSERT_EQ(m.colors.size(), 5u);
  ASSERT_EQ(m.uvs.size(), 5u);
  ASSERT_EQ(m.normals.size(), 5u);
  for (std::uint32_t v = 0; v < 5; ++v) {
    EXPECT_EQ(m.colors[v], v == 4 ? glm::vec4(1, 0, 0, 1) : glm::vec4(1.0f)) << v;
    EXPECT_EQ(m.uvs[v], v == 3 ? glm::vec2(0.5f, 0.25f) : glm::vec2(0.0f)) << v;
    EXPECT_EQ(m.normals[v], v == 3 ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1)) << v;
  }
}

TEST(Import, StlBinaryOrAsciiByContentNotHeader) {
  const LoadResult binary = load_model(POSABLE_TEST_DATA "/bad/binary_says_solid.stl");
  ASSERT_TRUE(binary.ok()) << binary.error;
  EXPECT_EQ(binary.model.triangle_count(), 4u);
  EXPECT_EQ(binary.model.vertex_count(), 4u);
  const LoadResult ascii = load_model(POSABLE_TEST_DATA "/bad/ascii_two_solids.stl");
  ASSERT_TRUE(ascii.ok()) << ascii.error;
  EXPECT_EQ(ascii.model.triangle_count(), 8u);
  EXPECT_EQ(ascii.model.vertex_count(), 8u);
  EXPECT_EQ(ascii.model.bounds().second, glm::vec3(6.0f, 1.0f, 1.0f));
}

// Textures as real files hold them, in data URIs: 16-bit and palette PNGs decode to RGBA8.
TEST(Import, SixteenBitAndPalettePngTextures) {
  const LoadResult wide = load_model(POSABLE_TEST_DATA "/bad/texture_png16.gltf");
  ASSERT_TRUE(wide.ok()) << wide.error;
  ASSERT_EQ(wide.model.images.size(), 1u);
  const Image& w = wide.model.images[0];
  ASSERT_EQ(w.width, 2);
  ASSERT_EQ(w.height, 1);
  EXPECT_EQ(w.mime_type, "image/png");
  // 16-bit (0x1234, 0x8000, 0xffff) and (0, 0x00ff, 0x0100) keep their high bytes.
  EXPECT_EQ(w.rgba, (std::vector<std::uint8_t>{0x12, 0x80, 0xff, 255, 0, 0, 1, 255}));
  EXPECT_EQ(wide.model.materials.at(0).base_color_texture.texture, 0);

  const LoadResult indexed = load_model(POSABLE_TEST_DATA "/bad/texture_palette.gltf");
  ASSERT_TRUE(indexed.ok()) << indexed.error;
  ASSERT_EQ(indexed.model.images.size(), 1u);
  // Indices 0 1 / 2 0 into red, green, half-transparent blue.
  EXPECT_EQ(indexed.model.images[0].rgba,
            (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255,  //
                                       0, 0, 255, 128, 255, 0, 0, 255}));
}

TEST(Import, GltfExtensionsNamedWhenUnreadable) {
  for (const char* name : {"draco_required.gltf", "draco_without_fallback.gltf"}) {
    const LoadResult r = load_model(std::string(POSABLE_TEST_DATA "/bad/") + name);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.find("KHR_draco_mesh_compression (Draco mesh compression)"),
              std::string::npos)
        << r.error;
    EXPECT_NE(r.error.find("export it again without Draco"), std::string::npos) << r.error;
  }
  const LoadResult meshopt = load_model(POSABLE_TEST_DATA "/bad/meshopt_fallback_only.gltf");
  EXPECT_NE(meshopt.error.find("EXT_meshopt_compression (meshoptimizer"), std::string::npos)
      << meshopt.error;
  // Quantized attributes are read.
  const LoadResult quantized = load_model(POSABLE_TEST_DATA "/bad/quantized.gltf");
  ASSERT_TRUE(quantized.ok()) << quantized.error;
  EXPECT_EQ(quantized.model.bounds().second, glm::vec3(2.0f, 2.0f, 0.0f));
  // Textures in a format Posable can't decode: the model loads without them, and says why.
  const LoadResult basisu = load_model(POSABLE_TEST_DATA "/bad/texture_basisu.gltf");
  ASSERT_TRUE(basisu.ok()) << basisu.error;
  EXPECT_TRUE(basisu.model.images.empty());
  bool named = false;
  for (const std::string& w : basisu.warnings)
    named |= w.find("KHR_texture_basisu") == 0 ||
             w.find("KHR_texture_basisu (KTX2") != std::string::npos;
  EXPECT_TRUE(named);
}

// Files beyond the limits are refused with the limit in the message, before their data is read.
TEST(Import, LimitsRefuseLargeModelsWithAMessage) {
  ImportLimits small;
  small.max_vertices = 7;
  const LoadResult ply = load_model(POSABLE_TEST_DATA "/bad/control_cube.ply", small);
  ASSERT_FALSE(ply.ok());
  EXPECT_NE(ply.error.find("more than the 7"), std::string::npos) << ply.error;
  const LoadResult off = load_model(POSABLE_TEST_DATA "/bad/control_cube.off", small);
  EXPECT_NE(off.error.find("more than the 7"), std::string::npos) << off.error;
  small = {};
  small.max_triangles = 100;
  for (const char* name : {"/meshes/torus.obj", "/bad/control_cube.ply"}) {
    SCOPED_TRACE(name);
    small.max_triangles = std::string(name).ends_with(".ply") ? 5 : 100;
    const LoadResult r = load_model(std::string(POSABLE_TEST_DATA) + name, small);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.find("triangles"), std::string::npos) << r.error;
  }
  small.max_triangles = 3;
  const LoadResult stl = load_model(POSABLE_TEST_DATA "/bad/control_tetra.stl", small);
  ASSERT_FALSE(stl.ok());
  EXPECT_NE(stl.error.find("more than the 3"), std::string::npos) << stl.error;
  // glTF: counted from the accessors before they are read; the JSON by its size; textures past
  // their budget are left out with a warning, the model still loads.
  small = {};
  small.max_triangles = 100;
  const LoadResult fox = load_model(POSABLE_TEST_DATA "/meshes/fox.glb", small);
  ASSERT_FALSE(fox.ok());
  EXPECT_NE(fox.error.find("past 100"), std::string::npos) << fox.error;
  small = {};
  small.max_json_bytes = 1000;
  const LoadResult json = load_model(POSABLE_TEST_DATA "/meshes/fox.glb", small);
  ASSERT_FALSE(json.ok());
  EXPECT_NE(json.error.find("more than the 1000"), std::string::npos) << json.error;
  small = {};
  small.max_texture_pixels = 1;
  const LoadResult truck = load_model(POSABLE_TEST_DATA "/meshes/cesium_milk_truck.glb", small);
  ASSERT_TRUE(truck.ok()) << truck.error;
  EXPECT_TRUE(truck.model.images.empty());
  bool said = false;
  for (const std::string& w : truck.warnings)
    said |= w.find("1 pixels in all") != std::string::npos;
  EXPECT_TRUE(said);
  small = {};
  small.max_file_bytes = 100;
  const LoadResult big = load_model(POSABLE_TEST_DATA "/meshes/torus.obj", small);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error.find("more than the 100"), std::string::npos) << big.error;
}

std::string external_gltf(const std::string& image_uri) {
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],
    "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
    "textures":[{"source":0,"sampler":0}],"samplers":[{"magFilter":9728,"wrapS":33071}],
    "images":[{"uri":")" +
         image_uri + R"("}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                 {"bufferView":0,"byteOffset":36,"componentType":5126,"count":3,"type":"VEC2"}],
    "bufferViews":[{"buffer":0,"byteLength":60}],
    "buffers":[{"byteLength":60,"uri":"data.bin"}]})";
}

TEST(Import, ExternalFilesAreReadOnlyFromInsideTheModelsFolder) {
  const LoadResult truck = load_model(POSABLE_TEST_DATA "/meshes/cesium_milk_truck.glb");
  ASSERT_TRUE(truck.ok() && !truck.model.images.empty());
  const Image& source = truck.model.images[0];
  const std::string bytes(source.encoded.begin(), source.encoded.end());
  ScratchDir dir("import_external");
  ScratchDir outside("import_outside");
  std::filesystem::create_directories(dir.path() / "tex");
  write_file((dir.path() / "tex" / "my image.img").string(), bytes);
  write_file(outside.file("secret.img"), bytes);
  std::filesystem::create_symlink(outside.file("secret.img"), dir.path() / "tex" / "link.img");
  std::string bin;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f}) {
    bin.append(reinterpret_cast<const char*>(&f), 4);
  }
  write_file(dir.file("data.bin"), bin);

  write_file(dir.file("inside.gltf"), external_gltf("tex/my%20image.img"));
  const LoadResult inside = load_model(dir.file("inside.gltf"));
  ASSERT_TRUE(inside.ok()) << inside.error;
  ASSERT_EQ(inside.model.images.size(), 1u);
  EXPECT_EQ(inside.model.images[0].encoded, source.encoded);
  EXPECT_EQ(inside.model.images[0].rgba, source.rgba);
  EXPECT_EQ(inside.model.images[0].mime_type, source.mime_type);
  ASSERT_EQ(inside.model.textures.size(), 1u);
  EXPECT_EQ(inside.model.samplers.at(0).mag_filter, 9728);
  EXPECT_EQ(inside.model.samplers.at(0).wrap_s, 33071);
  EXPECT_EQ(inside.model.materials.at(0).base_color_texture.texture, 0);
  EXPECT_FLOAT_EQ(inside.model.meshes.at(0).uvs.at(2).y, 1.0f);

  // A link inside the folder that leads out of it is refused like "../".
  write_file(dir.file("link.gltf"), external_gltf("tex/link.img"));
  const LoadResult link = load_model(dir.file("link.gltf"));
  EXPECT_FALSE(link.ok());
  EXPECT_NE(link.error.find("outside the model's folder"), std::string::npos) << link.error;
}

// Whether `a` and `b`, one file read two ways, have the same images but for their pixels (bytes,
// types and sizes), the same textures and the same warnings.
void expect_same_images_but_pixels(const LoadResult& a, const LoadResult& b, const char* name) {
  ASSERT_EQ(a.model.images.size(), b.model.images.size()) << name;
  for (std::size_t i = 0; i < a.model.images.size(); ++i) {
    const Image& x = a.model.images[i];
    const Image& y = b.model.images[i];
    EXPECT_EQ(x.encoded, y.encoded) << name << " image " << i;
    EXPECT_EQ(x.mime_type, y.mime_type) << name << " image " << i;
    EXPECT_EQ(x.width, y.width) << name << " image " << i;
    EXPECT_EQ(x.height, y.height) << name << " image " << i;
  }
  ASSERT_EQ(a.model.textures.size(), b.model.textures.size()) << name;
  for (std::size_t t = 0; t < a.model.textures.size(); ++t) {
    EXPECT_EQ(a.model.textures[t].image, b.model.textures[t].image) << name;
  }
  EXPECT_EQ(a.warnings, b.warnings) << name;
}

TEST(Import, ImagesKeptEncodedHaveTheirBytesAndSizeButNoPixels) {
  for (const char* name : {"cesium_milk_truck.glb", "fox.glb", "stool.glb"}) {
    const std::string path = std::string(POSABLE_TEST_DATA "/meshes/") + name;
    const LoadResult decoded = load_model(path);
    const LoadResult encoded = load_model(path, {}, Images::encoded);
    ASSERT_TRUE(decoded.ok() && encoded.ok()) << decoded.error << encoded.error;
    ASSERT_FALSE(decoded.model.images.empty()) << name;
    expect_same_images_but_pixels(encoded, decoded, name);
    ASSERT_EQ(encoded.model.images.size(), decoded.model.images.size()) << name;
    for (std::size_t i = 0; i < decoded.model.images.size(); ++i) {
      const Image& d = decoded.model.images[i];
      EXPECT_EQ(d.rgba.size(), static_cast<std::size_t>(d.width) * d.height * 4) << name;
      EXPECT_TRUE(encoded.model.images[i].rgba.empty()) << name;
    }
  }
  // The limits and a header that is no image's still leave a texture out, with a warning.
  ImportLimits small;
  small.max_texture_pixels = 1;
  const LoadResult over =
      load_model(POSABLE_TEST_DATA "/meshes/cesium_milk_truck.glb", small, Images::encoded);
  ASSERT_TRUE(over.ok()) << over.error;
  EXPECT_TRUE(over.model.images.empty());
  bool said = false;
  for (const std::string& w : over.warnings) said |= w.find("1 pixels in all") != std::string::npos;
  EXPECT_TRUE(said);
  const LoadResult junk =
      load_model(POSABLE_TEST_DATA "/bad/undecodable_image.gltf", {}, Images::encoded);
  ASSERT_TRUE(junk.ok()) << junk.error;
  EXPECT_TRUE(junk.model.images.empty());
  EXPECT_EQ(junk.model.materials.at(0).base_color_texture.texture, -1);
  EXPECT_FALSE(junk.warnings.empty());
}

TEST(Import, OnlyTheImagesABaseColourShowsAreDecodedForDrawing) {
  // The stool and the table carry normal and metallic-roughness maps beside their base colour;
  // the renderer draws only the base colour.
  for (const char* name : {"stool.glb", "table.glb", "cesium_milk_truck.glb", "fox.glb"}) {
    const std::string path = std::string(POSABLE_TEST_DATA "/meshes/") + name;
    const LoadResult decoded = load_model(path);
    const LoadResult drawn = load_model(path, {}, Images::base_color);
    ASSERT_TRUE(decoded.ok() && drawn.ok()) << decoded.error << drawn.error;
    expect_same_images_but_pixels(drawn, decoded, name);
    ASSERT_EQ(drawn.model.images.size(), decoded.model.images.size()) << name;
    std::vector<bool> shown(decoded.model.images.size(), false);
    for (const Material& m : decoded.model.materials) {
      if (m.base_color_texture.texture >= 0) {
        shown.at(decoded.model.textures.at(m.base_color_texture.texture).image) = true;
      }
    }
    int decoded_here = 0;
    for (std::size_t i = 0; i < decoded.model.images.size(); ++i) {
      const Image& d = decoded.model.images[i];
      const Image& b = drawn.model.images[i];
      if (shown[i]) {
        EXPECT_EQ(b.rgba, d.rgba) << name << " image " << i;
        ++decoded_here;
      } else {
        EXPECT_TRUE(b.rgba.empty()) << name << " image " << i;
      }
    }
    EXPECT_GE(decoded_here, 1) << name;
  }
  // A base colour whose header reads but whose pixels do not is left out with a warning, as when
  // every image is decoded; kept encoded, it stays (its header is sound).
  const std::string corrupt = POSABLE_TEST_DATA "/bad/texture_corrupt_pixels.gltf";
  for (const Images images : {Images::decoded, Images::base_color}) {
    const LoadResult r = load_model(corrupt, {}, images);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.model.images.empty());
    EXPECT_EQ(r.model.materials.at(0).base_color_texture.texture, -1);
    bool said = false;
    for (const std::string& w : r.warnings)
      said |= w.find("can't be decoded (") != std::string::npos;
    EXPECT_TRUE(said);
  }
  const LoadResult kept = load_model(corrupt, {}, Images::encoded);
  ASSERT_TRUE(kept.ok()) << kept.error;
  ASSERT_EQ(kept.model.images.size(), 1u);
  EXPECT_EQ(kept.model.images[0].width, 4);
}

TEST(Import, BaseColoursDecodedLaterAreThoseReadDecodedAtOnce) {
  for (const char* name : {"stool.glb", "cesium_milk_truck.glb"}) {
    const std::string path = std::string(POSABLE_TEST_DATA "/meshes/") + name;
    const LoadResult at_once = load_model(path, {}, Images::base_color);
    LoadResult later = load_model(path, {}, Images::encoded);
    ASSERT_TRUE(at_once.ok() && later.ok()) << at_once.error << later.error;
    EXPECT_TRUE(has_base_color_to_decode(later.model)) << name;
    EXPECT_TRUE(decode_base_color_images(later.model).empty()) << name;
    EXPECT_FALSE(has_base_color_to_decode(later.model)) << name;
    ASSERT_EQ(later.model.images.size(), at_once.model.images.size());
    for (std::size_t i = 0; i < later.model.images.size(); ++i) {
      EXPECT_EQ(later.model.images[i].rgba, at_once.model.images[i].rgba) << name << " " << i;
    }
    const SharedBytes pixels = later.model.images[0].rgba;
    EXPECT_TRUE(decode_base_color_images(later.model).empty());  // nothing left to decode
    EXPECT_TRUE(later.model.images[0].rgba.same_as(pixels));
  }
  // A header that reads over pixels that do not: a warning, and no pixels.
  LoadResult corrupt =
      load_model(POSABLE_TEST_DATA "/bad/texture_corrupt_pixels.gltf", {}, Images::encoded);
  ASSERT_TRUE(corrupt.ok()) << corrupt.error;
  const std::vector<std::string> warnings = decode_base_color_images(corrupt.model);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("can't be decoded"), std::string::npos) << warnings[0];
  EXPECT_TRUE(corrupt.model.images.at(0).rgba.empty());
}

TEST(Import, SparseAccessorOverridesValues) {
  // Three zero positions (no bufferView) of which sparse values set vertices 1 and 2.
  std::string bin;
  for (std::uint32_t i : {1u, 2u}) bin.append(reinterpret_cast<const char*>(&i), 4);
  for (float f : {2.f, 0.f, 0.f, 0.f, 3.f, 0.f}) bin.append(reinterpret_cast<const char*>(&f), 4);
  ScratchDir dir("import_sparse");
  write_file(dir.file("data.bin"), bin);
  write_file(dir.file("sparse.gltf"), R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":2,
      "indices":{"bufferView":0,"componentType":5125},"values":{"bufferView":1}}}],
    "bufferViews":[{"buffer":0,"byteLength":8},{"buffer":0,"byteOffset":8,"byteLength":24}],
    "buffers":[{"byteLength":32,"uri":"data.bin"}]})");
  const LoadResult r = load_model(dir.file("sparse.gltf"));
  ASSERT_TRUE(r.ok()) << r.error;
  const auto& p = r.model.meshes.at(0).positions;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], glm::vec3(0.0f));
  EXPECT_EQ(p[1], glm::vec3(2.0f, 0.0f, 0.0f));
  EXPECT_EQ(p[2], glm::vec3(0.0f, 3.0f, 0.0f));
}

TEST(Import, ConcurrentLoadsGiveTheSameModels) {
  const std::vector<std::string> files = {
      POSABLE_TEST_DATA "/meshes/torus.obj", POSABLE_TEST_DATA "/bad/control_cube.ply",
      POSABLE_TEST_DATA "/meshes/spot.obj",  POSABLE_TEST_DATA "/bad/control_cube_ascii.ply",
      POSABLE_TEST_DATA "/meshes/fox.glb",   POSABLE_TEST_DATA "/bad/control_cube.off"};
  std::vector<LoadResult> serial;
  serial.reserve(files.size());
  for (const std::string& f : files) serial.push_back(load_model(f));
  std::vector<LoadResult> parallel(files.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < files.size(); ++i) {
    threads.emplace_back([&, i] { parallel[i] = load_model(files[i]); });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < files.size(); ++i) {
    ASSERT_TRUE(parallel[i].ok()) << parallel[i].error;
    ASSERT_EQ(parallel[i].model.meshes.size(), serial[i].model.meshes.size());
    for (std::size_t m = 0; m < serial[i].model.meshes.size(); ++m) {
      EXPECT_EQ(parallel[i].model.meshes[m].positions, serial[i].model.meshes[m].positions);
      EXPECT_EQ(parallel[i].model.meshes[m].indices, serial[i].model.meshes[m].indices);
    }
  }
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
