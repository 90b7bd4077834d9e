// The broken-file corpus in tests/data/bad/ (see its README.md): every file either loads, where
// it is legal, or gets an error naming the file and the problem. None crashes or hangs. Mutated
// copies of a good GLB and OBJ are thrown at the readers as well.

#include <scene/import.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "test_files.h"

namespace posable::scene {
namespace {

namespace fs = std::filesystem;

// File name -> a word the error must contain, or "" where the file is legal and must load.
const std::map<std::string, std::string>& expected() {
  static const std::map<std::string, std::string> table = {
      {"empty.glb", "empty"},
      {"empty.gltf", "empty"},
      {"empty.obj", "empty"},
      {"empty.ply", "empty"},
      {"empty.off", "empty"},
      {"empty.stl", "empty"},
      {"truncated.glb", "truncated"},
      {"bad_json_chunk.glb", "JSON"},
      {"not_a_glb.glb", "magic"},
      {"bad_json.gltf", "JSON"},
      {"huge_count.gltf", "1000000000"},
      {"huge_buffer.gltf", "claims"},
      {"index_out_of_range.gltf", "out of range"},
      {"points_only.gltf", "no triangles"},
      {"node_cycle.gltf", "cycle"},
      {"nan_position.gltf", "NaN"},
      {"deep_nesting.gltf", "nested"},
      {"sparse_out_of_range.gltf", "sparse"},
      {"uri_traversal.gltf", "folder"},
      {"uri_absolute.gltf", "absolute"},
      {"uri_percent_encoded.gltf", "folder"},
      {"uri_file_scheme.gltf", "relative"},
      {"buffer_traversal.gltf", "folder"},
      {"undecodable_image.gltf", ""},
      {"nan.obj", "NaN"},
      {"inf.off", "NaN or infinite"},
      {"index_out_of_range.obj", "out of range"},
      {"texcoord_out_of_range.obj", "out of range"},
      {"no_faces.obj", "no triangles"},
      {"truncated.off", "truncated"},
      {"non_manifold.obj", ""},
      {"islands.obj", ""},
      {"truncated.stl", "1000"},
      {"truncated.ply", "truncated"},
      {"face_index_out_of_range.ply", "out of range"},
      {"control_cube.ply", ""},
      {"control_cube_ascii.ply", ""},
      {"control_cube.off", ""},
      {"control_tetra.stl", ""},
      {"control_triangle.gltf", ""},
      {"tristrips.ply", ""},
      {"big_endian_doubles.ply", ""},
      {"corner_texcoords.ply", ""},
      {"negative_indices.obj", ""},
      {"binary_says_solid.stl", ""},
      {"ascii_two_solids.stl", ""},
      {"colour_cube.off", ""},
      {"strip_index_out_of_range.ply", "out of range"},
      {"list_past_end.ply", "truncated"},
      {"unknown_type.ply", "float128"},
      {"vertex_count_past_end.ply", "truncated"},
      {"zero_index.obj", "out of range"},
      {"bad_vertex.stl", "3 numbers"},
      {"spot_mutated_weld_overflow.stl", ""},
      {"draco_required.gltf", "KHR_draco_mesh_compression"},
      {"draco_without_fallback.gltf", "KHR_draco_mesh_compression"},
      {"meshopt_fallback_only.gltf", "EXT_meshopt_compression"},
      {"quantized.gltf", ""},
      {"texture_png16.gltf", ""},
      {"texture_palette.gltf", ""},
      {"texture_basisu.gltf", ""},
      {"texture_corrupt_pixels.gltf", ""},
  };
  return table;
}

TEST(BadFiles, EachGetsItsErrorOrLoads) {
  const fs::path dir = POSABLE_TEST_DATA "/bad";
  std::size_t seen = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;  // subfolders hold other modules' corpora
    const std::string name = entry.path().filename().string();
    if (name == "README.md" || name == "make_bad_files.py") continue;
    SCOPED_TRACE(name);
    const auto it = expected().find(name);
    ASSERT_NE(it, expected().end()) << "add " << name << " to the table and the README";
    ++seen;
    const auto start = std::chrono::steady_clock::now();
    const LoadResult r = load_model(entry.path().string());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.0);
    if (it->second.empty()) {
      EXPECT_TRUE(r.ok()) << r.error;
      EXPECT_GT(r.model.triangle_count(), 0u);
    } else {
      ASSERT_FALSE(r.ok());
      EXPECT_NE(r.error.find(entry.path().string()), std::string::npos) << r.error;
      EXPECT_NE(r.error.find(it->second), std::string::npos) << r.error;
      EXPECT_TRUE(r.model.meshes.empty());
    }
    std::cout << "  " << name << ": "
              << (r.ok() ? "loads" : r.error.substr(dir.string().size() + 1)) << "\n";
  }
  EXPECT_EQ(seen, expected().size());
}

TEST(BadFiles, LegalOddGeometryKeepsEveryTriangle) {
  const LoadResult non_manifold = load_model(POSABLE_TEST_DATA "/bad/non_manifold.obj");
  ASSERT_TRUE(non_manifold.ok()) << non_manifold.error;
  EXPECT_EQ(non_manifold.model.triangle_count(), 4u);
  const LoadResult islands = load_model(POSABLE_TEST_DATA "/bad/islands.obj");
  ASSERT_TRUE(islands.ok()) << islands.error;
  EXPECT_EQ(islands.model.triangle_count(), 8u);
  EXPECT_EQ(islands.model.vertex_count(), 8u);
  const LoadResult image = load_model(POSABLE_TEST_DATA "/bad/undecodable_image.gltf");
  ASSERT_TRUE(image.ok()) << image.error;
  EXPECT_TRUE(image.model.images.empty());
  EXPECT_EQ(image.model.materials.at(0).base_color_texture.texture, -1);
  EXPECT_FALSE(image.warnings.empty());
}

// Deterministic mutations: truncation at many lengths, and random byte overwrites.
// POSABLE_MUTATION_ROUNDS scales the rounds up for a longer local run.
void mutate_and_load(const std::string& source, const std::string& ext, int rounds) {
  if (const char* scale = std::getenv("POSABLE_MUTATION_ROUNDS")) rounds = std::atoi(scale);
  const std::string original = testing::read_text(source);
  ASSERT_FALSE(original.empty());
  testing::ScratchDir dir("mutations" + ext);
  std::mt19937 rng(12345);
  for (int round = 0; round < rounds; ++round) {
    std::string bytes = original;
    if (round % 2 == 0) {
      bytes.resize(std::uniform_int_distribution<std::size_t>(0, original.size() - 1)(rng));
    } else {
      const int flips = std::uniform_int_distribution<int>(1, 16)(rng);
      for (int f = 0; f < flips; ++f) {
        bytes[std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng)] =
            static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
      }
    }
    const std::string path = dir.file(std::string("m").append(std::to_string(round)).append(ext));
    testing::write_file(path, bytes);
    const LoadResult r = load_model(path);
    if (!r.ok()) {
      EXPECT_NE(r.error.find(path), std::string::npos);
    } else {
      EXPECT_GT(r.model.triangle_count(), 0u);
    }
  }
}

TEST(BadFiles, MutatedGlbNeverCrashes) {
  mutate_and_load(POSABLE_TEST_DATA "/meshes/kenney_chair.glb", ".glb", 400);
}

TEST(BadFiles, MutatedObjNeverCrashes) {
  mutate_and_load(POSABLE_TEST_DATA "/bad/islands.obj", ".obj", 300);
}

TEST(BadFiles, MutatedGltfNeverCrashes) {
  mutate_and_load(POSABLE_TEST_DATA "/bad/control_triangle.gltf", ".gltf", 300);
}

TEST(BadFiles, MutatedOffNeverCrashes) {
  mutate_and_load(POSABLE_TEST_DATA "/bad/control_cube.off", ".off", 200);
}

TEST(BadFiles, MutatedStlNeverCrashes) {
  mutate_and_load(POSABLE_TEST_DATA "/bad/control_tetra.stl", ".stl", 200);
}

TEST(BadFiles, MutatedPlyNeverCrashes) {
  mutate_and_load(POSABLE_TEST_DATA "/bad/control_cube.ply", ".ply", 300);
  mutate_and_load(POSABLE_TEST_DATA "/bad/control_cube_ascii.ply", ".ply", 300);
}

}  // namespace
}  // namespace posable::scene
