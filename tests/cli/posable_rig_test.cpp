// posable-rig as a person runs it: real files in, validated GLB and report out, clear errors and
// distinct exit codes for everything else.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../scene/test_files.h"

namespace posable {
namespace {

using scene::testing::ScratchDir;

struct CliRun {
  int code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line with a time limit, so a hang fails the test instead of stalling it.
CliRun command(const std::string& line) {
  CliRun run;
  const std::string limited = "timeout 120 " + line + " 2>&1";
  FILE* pipe = popen(limited.c_str(), "r");
  if (!pipe) return run;
  char chunk[4096];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0) run.output.append(chunk, n);
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// Runs posable-rig with arguments (already quoted where needed), through the build's emulator in
// a cross build.
CliRun rig(const std::string& arguments) {
  return command(POSABLE_RIG_EMULATOR " '" POSABLE_RIG "' " + arguments);
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

TEST(PosableRig, HelpAndArgumentErrors) {
  const CliRun help = rig("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("usage: posable-rig IN -n N -o OUT.glb"), std::string::npos);
  const std::string model = quoted(POSABLE_ASSETS "/models/trex.glb");
  for (const std::string& args :
       {std::string(""), model, model + " -n", model + " -n 0 -o x.glb", model + " -n abc -o x.glb",
        model + " -n 5 -o", model + " --frobnicate -o x.glb", model + " " + model + " -o x.glb"}) {
    const CliRun r = rig(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("posable-rig: "), std::string::npos) << args;
  }
}

TEST(PosableRig, EverySampleRigsToAValidGlbWithAReport) {
  const std::string missing = scene::testing::validator_missing();
  ScratchDir dir("cli_samples");
  std::vector<std::string> outputs;
  for (const std::string& model : scene::testing::sample_models()) {
    const std::string stem = std::filesystem::path(model).stem().string();
    const std::string out = dir.file(stem + ".glb");
    const std::string report = dir.file(stem + ".json");
    const CliRun r =
        rig(quoted(model) + " -n 10 -q -o " + quoted(out) + " --report " + quoted(report));
    ASSERT_EQ(r.code, 0) << model << "\n" << r.output;
    outputs.push_back(out);

    const nlohmann::json j = nlohmann::json::parse(scene::testing::read_text(report));
    EXPECT_EQ(j["counts"]["handles"].get<int>(), j["joints"].size()) << model;
    EXPECT_GE(j["counts"]["roots"].get<int>(), 1);
    for (const char* phase : {"preprocessing", "rig_generation", "skinning", "post_processing"}) {
      EXPECT_GE(j["seconds"][phase].get<double>(), 0.0) << phase;
    }
    EXPECT_LE(j["weights"]["max_sum_error_before_normalizing"].get<double>(), 1e-6) << model;
    for (const auto& joint : j["joints"]) {
      EXPECT_EQ(joint["position"].size(), 3u);
      EXPECT_GE(joint["radius"].get<double>(), 0.0);
    }
  }
  if (!missing.empty()) GTEST_SKIP() << missing;
  std::string report;
  EXPECT_EQ(scene::testing::run_validator(outputs, report), 0) << report;

  // three.js loads each file as a web viewer would and poses it.
  if (!std::filesystem::exists(POSABLE_SOURCE_DIR "/tests/tools/node_modules/three/package.json")) {
    GTEST_SKIP() << "three is not installed (run .ci/setup or npm ci in tests/tools)";
  }
  for (const std::string& out : outputs) {
    const CliRun three =
        command("node '" POSABLE_SOURCE_DIR "/tests/tools/pose_with_three.mjs' " + quoted(out));
    EXPECT_EQ(three.code, 0) << three.output;
  }
}

TEST(PosableRig, BrokenFilesGetAnErrorNamingTheFile) {
  ScratchDir dir("cli_bad");
  int broken = 0;
  for (const auto& entry : std::filesystem::directory_iterator(POSABLE_TEST_DATA "/bad")) {
    if (!entry.is_regular_file()) continue;
    const std::string path = entry.path().string();
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    if (ext == ".md" || ext == ".py" || ext == ".bin" || ext == ".png" || ext == ".jpg") continue;
    const CliRun r = rig(quoted(path) + " -n 4 -q -o " + quoted(dir.file(name + ".glb")));
    // Legal but awkward meshes rig; everything else is refused with code 3 and the file's name.
    static const std::set<std::string> odd_but_legal = {"islands.obj",
                                                        "non_manifold.obj",
                                                        "texcoord_out_of_range.obj",
                                                        "undecodable_image.gltf",
                                                        "uri_percent_encoded.gltf",
                                                        "tristrips.ply",
                                                        "big_endian_doubles.ply",
                                                        "corner_texcoords.ply",
                                                        "negative_indices.obj",
                                                        "binary_says_solid.stl",
                                                        "ascii_two_solids.stl",
                                                        "colour_cube.off",
                                                        "spot_mutated_weld_overflow.stl",
                                                        "quantized.gltf",
                                                        "texture_png16.gltf",
                                                        "texture_palette.gltf",
                                                        "texture_basisu.gltf",
                                                        "texture_corrupt_pixels.gltf"};
    const bool legal = name.starts_with("control_") || odd_but_legal.count(name) > 0;
    if (legal) continue;
    ++broken;
    EXPECT_EQ(r.code, 3) << name << "\n" << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file(name + ".glb"))) << name;
  }
  EXPECT_GT(broken, 20);
}

TEST(PosableRig, AwkwardButLegalMeshesRig) {
  ScratchDir dir("cli_legal");
  for (const char* name :
       {"islands.obj", "non_manifold.obj", "tristrips.ply", "big_endian_doubles.ply",
        "negative_indices.obj", "binary_says_solid.stl", "ascii_two_solids.stl", "colour_cube.off",
        "spot_mutated_weld_overflow.stl"}) {
    const CliRun r = rig(quoted(std::string(POSABLE_TEST_DATA "/bad/") + name) + " -n 4 -q -o " +
                         quoted(dir.file("out.glb")));
    EXPECT_EQ(r.code, 0) << name << "\n" << r.output;
  }
}

TEST(PosableRig, UnwritableOutputIsAnErrorAndLeavesNothingBehind) {
  const CliRun r =
      rig(quoted(POSABLE_ASSETS "/models/trex.glb") + " -n 5 -q -o /nonexistent-folder/out.glb");
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("/nonexistent-folder/out.glb"), std::string::npos) << r.output;
}

TEST(PosableRig, ClampedHandleCountIsReported) {
  ScratchDir dir("cli_clamp");
  const CliRun r = rig(quoted(POSABLE_TEST_DATA "/bad/control_tetra.stl") + " -n 50 -o " +
                       quoted(dir.file("t.glb")));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("asked for 50 handles"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace posable
