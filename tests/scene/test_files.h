#pragma once
// Helpers shared by the scene tests (header-only, since the test build globs *_test.cpp): sample
// file lists, a scratch folder, running the Khronos validator.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace posable::scene::testing {

/// Every model file in assets/models and tests/data/meshes, sorted.
inline std::vector<std::string> sample_models() {
  std::vector<std::string> files;
  for (const char* dir : {POSABLE_ASSETS "/models", POSABLE_TEST_DATA "/meshes"}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".glb" || ext == ".gltf" || ext == ".obj" || ext == ".ply" || ext == ".off" ||
          ext == ".stl") {
        files.push_back(entry.path().string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// A fresh empty folder under the system temp folder, removed by the destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("posable_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Why the validator can't run here, or empty when node and the gltf-validator package exist.
inline std::string validator_missing() {
  const std::string package =
      POSABLE_SOURCE_DIR "/tests/tools/node_modules/gltf-validator/package.json";
  if (!std::filesystem::exists(package)) {
    return "gltf-validator is not installed (run .ci/setup or npm ci in tests/tools)";
  }
  if (std::system("node --version > /dev/null 2>&1") != 0) return "node is not installed";
  return {};
}

/// Runs the Khronos validator on files (paths without quotes or shell characters); returns its
/// exit status and its report.
inline int run_validator(const std::vector<std::string>& files, std::string& report) {
  std::string command = "node " POSABLE_SOURCE_DIR "/tests/tools/validate_gltf.mjs";
  for (const std::string& f : files) command += " '" + f + "'";
  command += " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> chunk{};
  std::size_t n = 0;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), pipe)) > 0) report.append(chunk.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace posable::scene::testing
