// Rigging benchmark. Three tables, each a median over repeated runs on one core:
//  1. the phases of the thesis's Table 5.1 (pre-processing, rig generation, skinning,
//     post-processing) for every sample model at 6, 10, 20, 50 and 100 handles;
//  2. scaling: a sample model subdivided to about 10k, 50k, 100k and 250k vertices, rigged at 20
//     and 100 handles, with the peak resident memory of a process doing only that;
//  3. the slider: a ~10k-vertex model re-rigged at a new handle count, from the stored history.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <editor/model_rig.h>
#include <rigging/rig.h>
#include <scene/import.h>

namespace {

using posable::editor::FlatMesh;
using posable::rigging::Rigger;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

FlatMesh load(const std::string& path) {
  const posable::scene::LoadResult r = posable::scene::load_model(path);
  if (!r.ok()) {
    std::fprintf(stderr, "cannot load %s: %s\n", path.c_str(), r.error.c_str());
    std::exit(1);
  }
  return posable::editor::flatten(r.model);
}

// Splits every edge into k segments (each triangle into k² triangles), sharing the new vertices
// between neighbouring triangles.
FlatMesh subdivide(const FlatMesh& in, int k) {
  FlatMesh out = in;
  out.triangles.clear();
  std::map<std::tuple<std::uint32_t, std::uint32_t, int>, std::uint32_t> edge_points;
  const auto add = [&](const float* a, const float* b, const float* c, double u, double v) {
    for (int d = 0; d < 3; ++d) {
      out.positions.push_back(static_cast<float>(a[d] + (b[d] - a[d]) * u + (c[d] - a[d]) * v));
    }
    return static_cast<std::uint32_t>(out.positions.size() / 3 - 1);
  };
  const auto on_edge = [&](std::uint32_t p, std::uint32_t q, int step) {
    if (p > q) {
      std::swap(p, q);
      step = k - step;
    }
    const auto key = std::make_tuple(p, q, step);
    auto it = edge_points.find(key);
    if (it != edge_points.end()) return it->second;
    const float* a = &in.positions[3 * p];
    const float* b = &in.positions[3 * q];
    const std::uint32_t id = add(a, b, a, static_cast<double>(step) / k, 0.0);
    edge_points.emplace(key, id);
    return id;
  };
  for (std::size_t t = 0; t < in.triangles.size(); t += 3) {
    const std::uint32_t a = in.triangles[t], b = in.triangles[t + 1], c = in.triangles[t + 2];
    std::vector<std::uint32_t> grid(static_cast<std::size_t>((k + 1) * (k + 1)));
    const auto at = [&](int i, int j) -> std::uint32_t& { return grid[i * (k + 1) + j]; };
    for (int i = 0; i <= k; ++i) {
      for (int j = 0; i + j <= k; ++j) {
        std::uint32_t id;
        if (i == 0 && j == 0) id = a;
        else if (i == k) id = b;
        else if (j == k) id = c;
        else if (j == 0) id = on_edge(a, b, i);
        else if (i == 0) id = on_edge(a, c, j);
        else if (i + j == k) id = on_edge(b, c, j);
        else id = add(&in.positions[3 * a], &in.positions[3 * b], &in.positions[3 * c],
                      static_cast<double>(i) / k, static_cast<double>(j) / k);
        at(i, j) = id;
      }
    }
    for (int i = 0; i < k; ++i) {
      for (int j = 0; i + j < k; ++j) {
        out.triangles.insert(out.triangles.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < k) {
          out.triangles.insert(out.triangles.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    }
  }
  return out;
}

struct RigTimes {
  double rig = 0, skin = 0, post = 0;
  int handles = 0;
  [[nodiscard]] double total() const { return rig + skin + post; }
};

RigTimes time_rig(const Rigger& rigger, int handles, int repeats) {
  std::vector<double> rig, skin, post;
  RigTimes t;
  for (int r = 0; r < repeats; ++r) {
    const auto result = rigger.rig(handles);
    if (!result.ok()) {
      std::fprintf(stderr, "rig failed: %s\n", result.error.c_str());
      std::exit(1);
    }
    rig.push_back(result.rig.report.rig_seconds);
    skin.push_back(result.rig.report.skin_seconds);
    post.push_back(result.rig.report.post_seconds);
    t.handles = result.rig.report.handles;
  }
  t.rig = median(rig);
  t.skin = median(skin);
  t.post = median(post);
  return t;
}

std::unique_ptr<Rigger> make_rigger(const FlatMesh& mesh, double* seconds) {
  const auto start = Clock::now();
  auto made = Rigger::create(mesh.input());
  if (!made.ok()) {
    std::fprintf(stderr, "rigger failed: %s\n", made.error.c_str());
    std::exit(1);
  }
  if (seconds) *seconds = seconds_since(start);
  return std::move(made.rigger);
}

std::vector<std::string> sample_models() {
  const std::string root = POSABLE_SOURCE_DIR;
  std::vector<std::string> paths = {root + "/assets/models/trex.glb"};
  std::vector<std::string> tests;
  for (const auto& e : std::filesystem::directory_iterator(root + "/tests/data/meshes")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".glb" || ext == ".gltf" || ext == ".obj" || ext == ".ply" || ext == ".off" ||
        ext == ".stl") {
      tests.push_back(e.path().string());
    }
  }
  std::sort(tests.begin(), tests.end());
  paths.insert(paths.end(), tests.begin(), tests.end());
  return paths;
}

void models_table(int repeats) {
  std::printf("\nTable 1: phases per model (medians of %d runs; pre-processing median of 3)\n",
              repeats);
  std::printf("| model | vertices | welded | pre-processing s | handles | rig ms | skinning ms |"
              " post ms | total s |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : sample_models()) {
    const FlatMesh mesh = load(path);
    std::vector<double> pre(3);
    std::unique_ptr<Rigger> rigger;
    for (double& p : pre) rigger = make_rigger(mesh, &p);
    const double pre_s = median(pre);
    const std::string name = std::filesystem::path(path).filename().string();
    for (int handles : {6, 10, 20, 50, 100}) {
      const RigTimes t = time_rig(*rigger, handles, repeats);
      std::printf("| %s | %zu | %d | %.3f | %d | %.1f | %.1f | %.1f | %.3f |\n", name.c_str(),
                  mesh.positions.size() / 3, rigger->preparation().welded_vertices, pre_s,
                  t.handles, 1e3 * t.rig, 1e3 * t.skin, 1e3 * t.post, pre_s + t.total());
    }
  }
}

// Runs one size in a child process so its peak memory is its own.
void scaling_row(const FlatMesh& base, int k, int repeats) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const FlatMesh mesh = subdivide(base, k);
    double pre = 0;
    const auto rigger = make_rigger(mesh, &pre);
    const RigTimes t20 = time_rig(*rigger, 20, repeats);
    const RigTimes t100 = time_rig(*rigger, 100, repeats);
    char line[512];
    const int n = std::snprintf(line, sizeof line, "%zu %d %.6f %.6f %.6f %.6f %.6f\n",
                                mesh.positions.size() / 3, rigger->preparation().welded_vertices,
                                pre, t20.skin, t20.total(), t100.skin, t100.total());
    if (write(fds[1], line, static_cast<std::size_t>(n)) != n) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  char buffer[512] = {};
  const ssize_t got = read(fds[0], buffer, sizeof buffer - 1);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (got <= 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::printf("| k=%d | failed |\n", k);
    return;
  }
  std::size_t vertices = 0;
  int welded = 0;
  double pre, s20, t20, s100, t100;
  std::sscanf(buffer, "%zu %d %lf %lf %lf %lf %lf", &vertices, &welded, &pre, &s20, &t20, &s100,
              &t100);
  std::printf("| %zu | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f |\n", vertices, welded, pre,
              s20, t20, s100, t100, static_cast<double>(usage.ru_maxrss) / 1024.0);
  std::fflush(stdout);
}

void scaling_table(int repeats) {
  const FlatMesh base = load(std::string(POSABLE_SOURCE_DIR) + "/tests/data/meshes/spot.obj");
  std::printf("\nTable 2: scaling (spot.obj, each edge split k ways; medians of %d runs)\n",
              repeats);
  std::printf("| vertices | welded | pre-processing s | skinning s @20 | rig s @20 | skinning s @100 |"
              " rig s @100 | peak MB |\n|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (int k : {2, 4, 6, 9}) scaling_row(base, k, repeats);
}

void slider_table(int repeats) {
  const FlatMesh mesh =
      subdivide(load(std::string(POSABLE_SOURCE_DIR) + "/tests/data/meshes/spot.obj"), 2);
  const auto rigger = make_rigger(mesh, nullptr);
  std::printf("\nTable 3: re-rig at a new handle count (%zu vertices; rig = spheres from the"
              " history + skeleton + heat weights + top-4 skin; medians of %d runs)\n",
              mesh.positions.size() / 3, repeats);
  std::printf("| handles | rig ms | skinning ms | post ms | total ms |\n|---|---|---|---|---|\n");
  std::vector<double> totals;
  for (int handles : {5, 8, 10, 15, 20, 30, 40, 60, 100}) {
    const RigTimes t = time_rig(*rigger, handles, repeats);
    totals.push_back(t.total());
    std::printf("| %d | %.2f | %.2f | %.2f | %.2f |\n", t.handles, 1e3 * t.rig, 1e3 * t.skin,
                1e3 * t.post, 1e3 * t.total());
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool models = false, scaling = false, slider = false;
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--models")) models = true;
    else if (!std::strcmp(argv[i], "--scaling")) scaling = true;
    else if (!std::strcmp(argv[i], "--slider")) slider = true;
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: rigging_bench [--models] [--scaling] [--slider] [--repeats N]\n");
      return 2;
    }
  }
  if (!models && !scaling && !slider) models = scaling = slider = true;
  if (slider) slider_table(repeats);
  if (models) models_table(repeats);
  if (scaling) scaling_table(std::max(1, repeats / 2));
  return 0;
}
