// Times scene::load_model (every image decoded, the base colours only, none) and scene::save_glb
// (static, and with a 20-joint skin) on every sample model in assets/models and tests/data/meshes.
// Prints a table of medians over 7 runs, in milliseconds.
// Run: build/<dir>/tests/bench/scene/scene_io_bench

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <scene/export.h>
#include <scene/import.h>

namespace {

using namespace posable;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <typename F>
double median_ms(F&& f, int runs = 7) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return median(t);
}

// A chain of joints along x through the model's bounds; each vertex bound to its nearest joint.
void add_chain_skin(scene::Model& model, int joints) {
  const auto [lo, hi] = model.bounds();
  for (int j = 0; j < joints; ++j) {
    scene::Joint joint;
    joint.parent = j - 1;
    joint.rest_position =
        glm::mix(lo, hi, (static_cast<float>(j) + 0.5f) / static_cast<float>(joints));
    model.skeleton.joints.push_back(joint);
  }
  for (scene::Mesh& m : model.meshes) {
    m.joints.assign(m.positions.size(), glm::u16vec4(0));
    m.weights.assign(m.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      const float t =
          glm::clamp((m.positions[v].x - lo.x) / std::max(hi.x - lo.x, 1e-12f), 0.0f, 1.0f);
      m.joints[v][0] = static_cast<std::uint16_t>(
          std::min(joints - 1, static_cast<int>(t * static_cast<float>(joints))));
    }
  }
}

}  // namespace

int main() {
  std::vector<std::string> files;
  for (const char* dir : {POSABLE_ASSETS "/models", POSABLE_TEST_DATA "/meshes"}) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".glb" || ext == ".obj") files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("posable_scene_bench_" + std::to_string(::getpid()) + ".glb"))
                              .string();
  // load: every image decoded; drawn: only the base colours (what the app's renderer draws);
  // encoded: none (what posable-rig reads).
  std::printf("%-24s %9s %9s %8s %10s %10s %10s %10s %10s\n", "model", "vertices", "triangles",
              "images", "load ms", "drawn ms", "encoded ms", "export ms", "skinned ms");
  for (const std::string& path : files) {
    scene::LoadResult r;
    const double drawn =
        median_ms([&] { r = scene::load_model(path, {}, scene::Images::base_color); });
    const double encoded =
        median_ms([&] { r = scene::load_model(path, {}, scene::Images::encoded); });
    const double load = median_ms([&] { r = scene::load_model(path); });
    if (!r.ok()) {
      std::printf("%s: %s\n", path.c_str(), r.error.c_str());
      continue;
    }
    const double save = median_ms([&] { (void)scene::save_glb(r.model, out); });
    add_chain_skin(r.model, 20);
    const double skinned = median_ms([&] { (void)scene::save_glb(r.model, out); });
    std::printf("%-24s %9zu %9zu %8zu %10.2f %10.2f %10.2f %10.2f %10.2f\n",
                std::filesystem::path(path).filename().string().c_str(), r.model.vertex_count(),
                r.model.triangle_count(), r.model.images.size(), load, drawn, encoded, save,
                skinned);
  }
  std::filesystem::remove(out);
  return 0;
}
