// Rigging benchmark. Tables of medians over repeated runs:
//  1. the phases of the thesis's Table 5.1 (pre-processing, rig generation, skinning,
//     post-processing) for every sample model at 6, 10, 20, 50 and 100 handles;
//  2. scaling: a sample model subdivided to about 10k, 50k, 100k and 250k vertices, rigged at 20
//     and 100 handles, with the peak resident memory of a process doing only that;
//  3. the slider: a ~10k-vertex model (and every scan given) re-rigged at a new handle count,
//     from the stored history, one count on from the last rig (a step) or from far away (a jump);
//  4. end to end, for every mesh file given on the command line (real scans: they are read where
//     they lie, never copied here): `posable-rig IN -n N -o OUT.glb` on 1 thread and on all, its
//     phases, peak memory, whether both thread counts give the same GLB byte for byte, and, where
//     `blender` is on the PATH, Blender's automatic weights alone on the same mesh and joints
//     (blender_weights.py) and the ratio.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <base/huge_page_heap.h>
#include <editor/model_rig.h>
#include <rigging/rig.h>
#include <scene/import.h>

namespace {

using posable::editor::FlatMesh;
using posable::rigging::Rigger;
using posable::rigging::RiggerOptions;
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
    const float* a = &in.positions[3 * std::size_t{p}];
    const float* b = &in.positions[3 * std::size_t{q}];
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
        if (i == 0 && j == 0)
          id = a;
        else if (i == k)
          id = b;
        else if (j == k)
          id = c;
        else if (j == 0)
          id = on_edge(a, b, i);
        else if (i == 0)
          id = on_edge(a, c, j);
        else if (i + j == k)
          id = on_edge(b, c, j);
        else
          id = add(&in.positions[3 * std::size_t{a}], &in.positions[3 * std::size_t{b}],
                   &in.positions[3 * std::size_t{c}], static_cast<double>(i) / k,
                   static_cast<double>(j) / k);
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

// Threads the in-process tables rig with (--threads; 0: one per hardware thread).
int bench_threads = 0;
// Handle counts of the slider table (--counts 2,10,100).
std::vector<int> slider_counts = {2, 5, 8, 10, 15, 20, 30, 40, 60, 100};

std::unique_ptr<Rigger> make_rigger(const FlatMesh& mesh, double* seconds) {
  const auto start = Clock::now();
  RiggerOptions options;
  options.threads = bench_threads;
  auto made = Rigger::create(mesh.input(), {}, options);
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
  std::printf(
      "| model | vertices | welded | pre-processing s | handles | rig ms | skinning ms |"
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
  std::printf(
      "| vertices | welded | pre-processing s | skinning s @20 | rig s @20 | skinning s @100 |"
      " rig s @100 | peak MB |\n|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (int k : {2, 4, 6, 9}) scaling_row(base, k, repeats);
}

void slider_rows(const std::string& name, const FlatMesh& mesh, int repeats) {
  const auto rigger = make_rigger(mesh, nullptr);
  std::printf(
      "\nTable 3: re-rig at a new handle count, %s (%zu vertices, %d threads; rig = spheres"
      " from the history + skeleton + heat weights + skin; medians of %d runs). A slider moves"
      " one count at a time and the heat solver refactors only what that changes, so each"
      " timed rig at N follows an untimed one at N - 1 (a step); `jump` follows one at the far"
      " end of the range instead (100, or 2 for counts above 50).\n",
      name.c_str(), mesh.positions.size() / 3, rigger->preparation().threads, repeats);
  std::printf(
      "| handles | rig ms | nearest ms | factor ms | solve ms | post ms | step total ms |"
      " jump factor ms | jump total ms |\n|---|---|---|---|---|---|---|---|---|\n");
  double worst = 0.0, worst_jump = 0.0;
  const auto timed = [&](int from, int handles) {
    if (!rigger->rig(from).ok()) std::exit(1);
    auto result = rigger->rig(handles);
    if (!result.ok()) {
      std::fprintf(stderr, "rig failed: %s\n", result.error.c_str());
      std::exit(1);
    }
    return result;
  };
  for (int handles : slider_counts) {
    std::vector<double> rig, nearest, factor, solve, post, total, jump_factor, jump_total;
    int got = 0;
    for (int r = 0; r < repeats; ++r) {
      const auto step = timed(std::max(handles - 1, 1), handles);
      const auto& rep = step.rig.report;
      rig.push_back(rep.rig_seconds);
      nearest.push_back(rep.nearest_seconds);
      factor.push_back(rep.factor_seconds);
      solve.push_back(rep.solve_seconds);
      post.push_back(rep.post_seconds);
      total.push_back(rep.rig_seconds + rep.skin_seconds + rep.post_seconds);
      got = rep.handles;
      const auto jump = timed(handles > 50 ? 2 : 100, handles);
      const auto& j = jump.rig.report;
      jump_factor.push_back(j.factor_seconds);
      jump_total.push_back(j.rig_seconds + j.skin_seconds + j.post_seconds);
    }
    worst = std::max(worst, median(total));
    worst_jump = std::max(worst_jump, median(jump_total));
    std::printf("| %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", got,
                1e3 * median(rig), 1e3 * median(nearest), 1e3 * median(factor), 1e3 * median(solve),
                1e3 * median(post), 1e3 * median(total), 1e3 * median(jump_factor),
                1e3 * median(jump_total));
  }
  std::printf("slowest count: %.2f ms a step, %.2f ms a jump\n", 1e3 * worst, 1e3 * worst_jump);
  // The refactored rigs are exact: the same, bit for bit, as a fresh rigger's first rig.
  int same = 0;
  for (int handles : slider_counts) {
    const auto a = timed(std::max(handles - 1, 1), handles);
    const auto b = make_rigger(mesh, nullptr)->rig(handles);
    same += b.ok() && a.rig.joints == b.rig.joints && a.rig.weights == b.rig.weights &&
            a.rig.parent == b.rig.parent && a.rig.position == b.rig.position;
  }
  std::printf("rigs the same as a fresh rigger's, bit for bit: %d of %zu counts\n", same,
              slider_counts.size());
  std::fflush(stdout);
}

void slider_table(int repeats, const std::vector<std::string>& scans) {
  slider_rows("spot.obj split 2 ways",
              subdivide(load(std::string(POSABLE_SOURCE_DIR) + "/tests/data/meshes/spot.obj"), 2),
              repeats);
  for (const std::string& path : scans) {
    slider_rows(std::filesystem::path(path).filename().string(), load(path), repeats);
  }
}

// One run of a child process: wall seconds (start to exit), peak resident MB, exit status.
struct Run {
  double seconds = 0.0;
  double peak_mb = 0.0;
  int status = -1;
  std::string output;  // stdout and stderr
};

Run run(const std::vector<std::string>& argv) {
  Run r;
  const std::string log = "/tmp/posable_rigging_bench_" + std::to_string(getpid()) + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto start = Clock::now();
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
    posix_spawn_file_actions_destroy(&actions);
    return r;
  }
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.seconds = seconds_since(start);
  r.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(log);
  return r;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs = path;
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    if (std::filesystem::exists(std::filesystem::path(dirs.substr(start, end - start)) / program)) {
      return true;
    }
    start = end + 1;
  }
  return false;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct EndToEnd {
  double seconds = 0.0, peak_mb = 0.0;
  std::map<std::string, double> phases;  // medians
  int threads = 0;
  int vertices = 0;
};

// `posable-rig path -n handles -j threads`, `repeats` times; the GLB and report of the last run
// stay at `out` and `report`.
EndToEnd posable_rig(const std::string& path, int handles, int threads, int repeats,
                     const std::string& out, const std::string& report) {
  std::vector<double> seconds, peak;
  std::map<std::string, std::vector<double>> phases;
  EndToEnd e;
  for (int r = 0; r < repeats; ++r) {
    const Run result = run({POSABLE_RIG, path, "-n", std::to_string(handles), "-j",
                            std::to_string(threads), "-o", out, "--report", report, "-q"});
    if (result.status != 0) {
      std::fprintf(stderr, "posable-rig failed on %s:\n%s\n", path.c_str(), result.output.c_str());
      std::exit(1);
    }
    seconds.push_back(result.seconds);
    peak.push_back(result.peak_mb);
    const nlohmann::json j = nlohmann::json::parse(slurp(report));
    for (const auto& [key, value] : j["phases"].items()) phases[key].push_back(value.get<double>());
    e.vertices = j["counts"]["vertices"].get<int>();
  }
  e.seconds = median(seconds);
  e.peak_mb = median(peak);
  for (auto& [key, values] : phases) e.phases[key] = median(values);
  e.threads = static_cast<int>(e.phases["threads"]);
  return e;
}

double blender_weights(const std::string& mesh, const std::string& report, int repeats) {
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const std::string script = std::string(POSABLE_BENCH_DIR) + "/blender_weights.py";
    const Run b = run({"blender", "-b", "--factory-startup", "-noaudio", "--python-exit-code", "1",
                       "-P", script, "--", mesh, report});
    const std::size_t at = b.output.find("blender_weights_seconds ");
    if (b.status != 0 || at == std::string::npos) {
      std::fprintf(stderr, "blender failed on %s:\n%s\n", mesh.c_str(), b.output.c_str());
      return -1.0;
    }
    seconds.push_back(std::atof(b.output.c_str() + at + 24));
  }
  return median(seconds);
}

void end_to_end_table(const std::vector<std::string>& scans, int repeats) {
  const bool blender = on_path("blender");
  const std::string tmp = std::filesystem::temp_directory_path().string() + "/posable_bench_" +
                          std::to_string(getpid());
  std::printf(
      "\nTable 4: end to end, posable-rig IN -n N -o OUT.glb (wall clock from process start"
      " to exit; medians of %d runs; phases in ms, from --report; the heat analysis runs"
      " beside the widths and collapses when there are 2 threads or more)%s\n",
      repeats, blender ? "" : " [blender not on PATH: no comparison]");
  std::printf(
      "| mesh | vertices | N | threads | total s | load | prepare | BVH | widths |"
      " collapses | heat analysis | nearest | factor | solve | top-4 + save |"
      " peak MB | 1 = N threads | Blender weights s | ratio |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : scans) {
    const std::string name = std::filesystem::path(path).filename().string();
    for (int handles : {20, 100}) {
      const std::string one = tmp + "_1.glb", all = tmp + "_n.glb", report = tmp + ".json";
      const EndToEnd single = posable_rig(path, handles, 1, repeats, one, report);
      const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      const EndToEnd multi = posable_rig(path, handles, threads, repeats, all, report);
      const bool same = slurp(one) == slurp(all);
      const double b = blender ? blender_weights(path, report, std::min(repeats, 3)) : -1.0;
      for (const EndToEnd* e : {&single, &multi}) {
        auto ms = [&](const char* key) { return 1e3 * e->phases.at(key); };
        std::printf(
            "| %s | %d | %d | %d | %.3f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |"
            " %.0f | %.0f | %.0f | %.0f | %s |",
            name.c_str(), e->vertices, handles, e->threads, e->seconds, ms("load"), ms("prepare"),
            ms("ray_scene"), ms("inner_widths"), ms("collapse_history"), ms("heat_analysis"),
            ms("nearest_bones"), ms("heat_factor"), ms("heat_solve"), ms("skin") + ms("save"),
            e->peak_mb, same ? "same" : "DIFFERENT");
        if (b > 0)
          std::printf(" %.3f | %.1fx |\n", b, b / e->seconds);
        else
          std::printf(" - | - |\n");
      }
      std::fflush(stdout);
      for (const std::string& f : {one, all, report}) std::filesystem::remove(f);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape): a tool may end on one
  // As posable-rig and the simulator do, so that the in-process tables measure the same heap.
  posable::restart_with_huge_page_heap(argv);
  bool models = false, scaling = false, slider = false, end_to_end = false;
  int repeats = 5;
  std::vector<std::string> scans;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--models"))
      models = true;
    else if (!std::strcmp(argv[i], "--scaling"))
      scaling = true;
    else if (!std::strcmp(argv[i], "--slider"))
      slider = true;
    else if (!std::strcmp(argv[i], "--end-to-end"))
      end_to_end = true;
    else if (!std::strcmp(argv[i], "--counts") && i + 1 < argc) {
      slider_counts.clear();
      for (const char* c = argv[++i]; *c != '\0';) {
        char* next = nullptr;
        const long count = std::strtol(c, &next, 10);
        if (next == c) break;
        if (count > 0) slider_counts.push_back(static_cast<int>(count));
        c = *next == ',' ? next + 1 : next;
      }
    } else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      bench_threads = std::max(0, std::atoi(argv[++i]));
    else if (argv[i][0] != '-')
      scans.emplace_back(argv[i]);
    else {
      std::fprintf(stderr,
                   "usage: rigging_bench [--models] [--scaling] [--slider [--counts N,N,...]]"
                   " [--end-to-end] [--repeats N] [--threads N] [MESH...]\n");
      return 2;
    }
  }
  if (!models && !scaling && !slider && scans.empty()) models = scaling = slider = true;
  repeats = std::max(1, repeats);
  if (slider) slider_table(repeats, scans);
  if (models) models_table(repeats);
  if (scaling) scaling_table(std::max(1, repeats / 2));
  // Scans given alone are run end to end; with --slider they get a slider table of their own (and
  // the end-to-end table only with --end-to-end).
  if (!scans.empty() && (end_to_end || (!models && !scaling && !slider))) {
    end_to_end_table(scans, repeats);
  }
  return 0;
}
