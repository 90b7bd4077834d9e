#include <rigging/rig.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <new>
#include <string>
#include <utility>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <rigging/heat_weights.h>
#include <rigging/prepare.h>
#include <rigging/skeleton.h>
#include <rigging/skin.h>
#include <rigging/sphere_mesh.h>

#include "inside_centres.h"
#include "parallel.h"
#include "ray_scene.h"
#include "sphere_mesh_internal.h"

namespace posable::rigging {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Maps a phase's progress into its share [from, to] of the whole.
Progress sub_progress(const Progress& progress, double from, double to) {
  if (!progress) return {};
  return [progress, from, to](double f) { return progress(from + (to - from) * f); };
}

// Runs a public entry point's body; anything it throws (std::bad_alloc above all: a large mesh
// on a phone) becomes the result's error, so that no exception leaves the module or the worker
// thread it runs on.
template <class Result, class Body>
Result guarded(const char* what, Body&& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    Result r;
    r.error = std::string("ran out of memory while ") + what;
    return r;
  } catch (const std::exception& e) {
    Result r;
    r.error = std::string(what) + " failed: " + e.what();
    return r;
  } catch (...) {
    Result r;
    r.error = std::string(what) + " failed with an unknown error";
    return r;
  }
}

}  // namespace

// Declared in this order so that the solver (which refers to the mesh) goes before the mesh.
struct Rigger::State {
  PreparedMesh mesh;
  CollapseHistory history;
  std::unique_ptr<const HeatSolver> heat;
  std::shared_ptr<const RayScene> rays;  // the solver's too
  SkinEdges edges;                       // of the welded mesh, for the skin
  int threads = 1;
};

Rigger::Rigger(std::unique_ptr<State> state) : state_(std::move(state)) {}
Rigger::~Rigger() = default;

RiggerResult Rigger::create(const RigInput& input, const Progress& progress,
                            const RiggerOptions& options) {
  return guarded<RiggerResult>("preparing the mesh for rigging",
                               [&] { return create_unguarded(input, progress, options); });
}

RiggerResult Rigger::create_unguarded(const RigInput& input, const Progress& progress,
                                      const RiggerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RiggerResult result;
  PrepareResult prepared = prepare_mesh(input.positions, input.triangles);
  if (!prepared.ok()) {
    result.error = prepared.error;
    return result;
  }
  auto state = std::make_unique<State>();
  state->threads = resolve_threads(options.threads);
  state->mesh = std::move(prepared.mesh);
  PreparationReport& report = state->mesh.report;
  report.threads = state->threads;
  report.prepare_seconds = seconds_since(start);
  if (progress && !progress(0.05)) {
    result.cancelled = true;
    return result;
  }

  // The collapse history (on this thread, which reports progress) and the heat solver's
  // analysis (METIS on the Laplacian's pattern) need nothing from each other: with two threads
  // or more they run side by side. The BVH (one serves the inner widths and the heat solver's
  // visibility rays) and the skin's edge list go with the history, which would finish first
  // without them.
  std::shared_ptr<const RayScene> rays;
  std::unique_ptr<HeatSolver> heat;
  SphereMeshOptions history_options;
  history_options.threads = state->threads;
  HeatOptions heat_options;
  heat_options.threads = state->threads;
  run_both(
      state->threads,
      [&] {
        const auto phase = std::chrono::steady_clock::now();
        // The analysis beside it keeps one of the rig's threads busy; Embree's workers on that
        // one too would only take turns with it (on 2 cores the build takes 45 ms rather than 35
        // at 50k vertices).
        rays = std::make_shared<const RayScene>(state->mesh.positions, state->mesh.triangles,
                                                std::max(state->threads - 1, 1));
        report.scene_seconds = seconds_since(phase);
        if (!rays->ok()) return;
        state->history = build_collapse_history(state->mesh, *rays, history_options,
                                                sub_progress(progress, 0.05, 0.9));
        state->edges =
            skin_edges(state->mesh.edges, static_cast<int>(state->mesh.positions.rows()));
      },
      [&] {
        const auto solver_start = std::chrono::steady_clock::now();
        heat = std::make_unique<HeatSolver>(state->mesh, nullptr, heat_options);
        report.solver_seconds = seconds_since(solver_start);
      });
  // What the analysis and the collapses freed (METIS's graphs, the collapse queue) stays
  // resident in glibc's heaps, scattered or in another thread's arena, where the rig's large
  // arrays cannot reuse it; glibc gives it back to the system only when asked. Asking takes
  // 3 ms and lowers the peak of a first rig at 100k vertices from 224 MB to 195 MB.
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  if (!rays->ok()) {
    result.error = rays->error();
    return result;
  }
  heat->share_rays(rays);
  state->heat = std::move(heat);
  if (state->history.cancelled) {
    result.cancelled = true;
    return result;
  }
  if (!state->history.error.empty()) {
    result.error = state->history.error;
    return result;
  }
  report.width_seconds = state->history.width_seconds;
  report.collapse_seconds = state->history.collapse_seconds;
  report.bridges = state->history.bridges;
  report.groups = state->history.min_count();
  state->rays = std::move(rays);
  report.preprocess_seconds = seconds_since(start);
  if (progress) progress(1.0);
  result.rigger.reset(new Rigger(std::move(state)));
  return result;
}

int Rigger::min_handles() const { return state_->history.min_count(); }
int Rigger::max_handles() const { return state_->history.max_count(); }
const PreparationReport& Rigger::preparation() const { return state_->mesh.report; }

RigResult Rigger::rig(int handles, const Progress& progress) const {
  return guarded<RigResult>("rigging", [&] { return rig_unguarded(handles, progress); });
}

RigResult Rigger::rig_unguarded(int handles, const Progress& progress) const {
  RigResult result;
  RigReport& report = result.rig.report;
  report.requested_handles = handles;
  const int count = std::clamp(handles, min_handles(), max_handles());
  if (count != handles) {
    report.notes.push_back("asked for " + std::to_string(handles) + " handles; this mesh allows " +
                           std::to_string(min_handles()) + " to " + std::to_string(max_handles()) +
                           ", so it has " + std::to_string(count));
  }

  auto start = std::chrono::steady_clock::now();
  SphereMesh spheres = sphere_mesh_at(state_->history, count);
  move_centres_inside(spheres, state_->history, state_->mesh.part_of, *state_->rays);
  const Skeleton skeleton = build_skeleton(spheres);
  report.handles = static_cast<int>(skeleton.joints.size());
  report.roots = skeleton.roots;
  report.rig_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  HeatWeights heat = state_->heat->solve(skeleton.joints, skeleton.parent, progress);
  report.skin_seconds = seconds_since(start);
  report.nearest_seconds = heat.times.nearest;
  report.factor_seconds = heat.times.factor;
  report.solve_seconds = heat.times.solve;
  report.threads = state_->threads;
  if (heat.cancelled) {
    result.cancelled = true;
    return result;
  }
  if (!heat.ok()) {
    result.error = heat.error;
    return result;
  }
  report.weights = heat.stats;
  if (heat.stats.unseen_vertices > 0) {
    report.notes.push_back(std::to_string(heat.stats.unseen_vertices) + " vertices (" +
                           std::to_string(heat.stats.unseen_parts) +
                           " whole parts) see no bone from inside the mesh and follow their "
                           "nearest bone");
  }

  start = std::chrono::steady_clock::now();
  const PreparedMesh& mesh = state_->mesh;
  Skin skin = limited_skin(std::move(heat.weights), state_->edges, mesh.part_of, mesh.welded_of,
                           report.weights, state_->threads);
  Rig& rig = result.rig;
  rig.joints = std::move(skin.joints);
  rig.weights = std::move(skin.weights);
  rig.parent = skeleton.parent;
  for (const Sphere& s : skeleton.joints) {
    rig.position.push_back(mesh.to_input(s.center));
    rig.radius.push_back(s.radius * mesh.scale);
  }
  report.post_seconds = seconds_since(start);
  return result;
}

}  // namespace posable::rigging
