// Rig quality per model and handle count: which limb tips have a bone of their own, how many
// vertices see no bone from inside and fall back to their nearest one, how much weight mass the
// influence limit drops, and how many handles move when the count grows by one.
//
//   rig_quality_bench [--tips] [--weights] [--stability] [--influences] [--find-tips] [MESH...]
//
// Models: the creatures the rigging tests build, the bundled T-rex and tests/data/meshes (with
// their named tips), and every mesh file given (real scans: read where they lie; their tips are
// found from the shape, as the vertices farthest along the surface from the middle, and listed).

#include <rigging/heat_weights.h>
#include <rigging/prepare.h>
#include <rigging/rig.h>
#include <rigging/skeleton.h>
#include <rigging/sphere_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "creatures.h"
#include "rig_quality.h"

namespace {

using posable::rigging::Rig;
using posable::rigging::Rigger;
using posable::rigging::test::Creature;

std::unique_ptr<Rigger> make_rigger(const Creature& c) {
  auto made = Rigger::create({c.shape.positions, c.shape.triangles});
  if (!made.ok()) {
    std::fprintf(stderr, "%s: %s\n", c.name.c_str(), made.error.c_str());
    return nullptr;
  }
  return std::move(made.rigger);
}

Rig rig_at(const Rigger& rigger, int handles) {
  auto r = rigger.rig(handles);
  if (!r.ok()) {
    std::fprintf(stderr, "rig failed: %s\n", r.error.c_str());
    std::exit(1);
  }
  return std::move(r.rig);
}

void tips_table(const std::vector<Creature>& models) {
  std::printf(
      "\nTips with a bone of their own (dominant joint unique among the tips and not a"
      " root), covered / tips\n");
  std::printf(
      "| model | vertices | tips | N = tips + 1 | N = 2 x tips | N = 10 | N = 20 | N = 40 |"
      " uncovered at 2 x tips |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Creature& c : models) {
    if (c.tips.empty()) continue;
    const auto rigger = make_rigger(c);
    if (!rigger) continue;
    std::printf("| %s | %d | %d |", c.name.c_str(), c.shape.vertex_count(), c.limbs());
    std::string missing;
    const std::vector<int> counts = {c.limbs() + 1, 2 * c.limbs(), 10, 20, 40};
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const Rig rig = rig_at(*rigger, counts[k]);
      const std::vector<char> own = posable::rigging::test::own_bones(rig, c);
      const auto covered = std::count(own.begin(), own.end(), 1);
      std::printf(" %d/%d |", static_cast<int>(covered), c.limbs());
      if (k == 1) {
        for (std::size_t t = 0; t < own.size(); ++t) {
          if (!own[t]) missing += (missing.empty() ? "" : ", ") + c.tip_names[t];
        }
      }
    }
    std::printf(" %s |\n", missing.empty() ? "-" : missing.c_str());
    std::fflush(stdout);
  }
}

void weights_table(const std::vector<Creature>& models) {
  const std::vector<int> counts = {10, 20, 40, 60, 100};
  std::printf(
      "\nFallback share (vertices that see no bone from inside, of the welded ones) and"
      " weight mass dropped by the influence limit (mean / worst vertex), in %%\n");
  std::printf("| model | welded |");
  for (int n : counts) std::printf(" N = %d |", n);
  std::printf(" rig ms at 100 |\n|---|---|");
  for (std::size_t k = 0; k < counts.size(); ++k) std::printf("---|");
  std::printf("---|\n");
  for (const Creature& c : models) {
    const auto rigger = make_rigger(c);
    if (!rigger) continue;
    const int welded = rigger->preparation().welded_vertices;
    std::printf("| %s | %d |", c.name.c_str(), welded);
    double ms = 0.0;
    for (int n : counts) {
      const auto start = std::chrono::steady_clock::now();
      const Rig rig = rig_at(*rigger, n);
      ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto& w = rig.report.weights;
      std::printf(" %.2f ; %.2f / %.1f |", 100.0 * w.unseen_vertices / welded,
                  100.0 * w.mean_dropped, 100.0 * w.max_dropped);
    }
    std::printf(" %.0f |\n", ms);
    std::fflush(stdout);
  }
}

void stability_table(const std::vector<Creature>& models) {
  std::printf(
      "\nStability from N to N + 1 for N = 2..40: joints of the rig at N + 1 that are not"
      " where a joint of the rig at N is (2 is a split of one sphere into two)\n");
  std::printf(
      "| model | most moved | at N | counts where more than 2 moved |\n|---|---|---|---|\n");
  for (const Creature& c : models) {
    const auto rigger = make_rigger(c);
    if (!rigger) continue;
    Rig previous = rig_at(*rigger, 2);
    int worst = 0, worst_at = 2, over = 0;
    for (int n = 2; n < 40 && n < rigger->max_handles(); ++n) {
      Rig next = rig_at(*rigger, n + 1);
      const int moved = posable::rigging::test::moved_joints(previous, next);
      if (moved > worst) {
        worst = moved;
        worst_at = n;
      }
      over += moved > 2 ? 1 : 0;
      previous = std::move(next);
    }
    std::printf("| %s | %d | %d | %d |\n", c.name.c_str(), worst, worst_at, over);
    std::fflush(stdout);
  }
}

// What the influence limit costs as it grows: the weight mass dropped when each welded vertex
// keeps its k largest weights of the solve (mean / worst vertex), for k = 4 (the skin today) and
// k = 8 (glTF's JOINTS_1/WEIGHTS_1).
void influences_table(const std::vector<Creature>& models) {
  using namespace posable::rigging;
  const std::vector<int> counts = {10, 20, 40, 100};
  std::printf(
      "\nWeight mass dropped by keeping the k largest weights per vertex, mean / worst in"
      " %%, k = 4 ; k = 8\n");
  std::printf("| model | welded |");
  for (int n : counts) std::printf(" N = %d |", n);
  std::printf("\n|---|---|");
  for (std::size_t k = 0; k < counts.size(); ++k) std::printf("---|");
  std::printf("\n");
  for (const Creature& c : models) {
    const PrepareResult prepared = prepare_mesh(c.shape.positions, c.shape.triangles);
    if (!prepared.ok()) continue;
    const CollapseHistory history = build_collapse_history(prepared.mesh);
    const HeatSolver solver(prepared.mesh);
    const auto n = static_cast<int>(prepared.mesh.positions.rows());
    std::printf("| %s | %d |", c.name.c_str(), n);
    for (int count : counts) {
      const Skeleton skeleton = build_skeleton(sphere_mesh_at(history, count));
      const HeatWeights h = solver.solve(skeleton.joints, skeleton.parent);
      if (!h.ok()) {
        std::printf(" failed |");
        continue;
      }
      const auto bones = static_cast<int>(h.weights.cols());
      for (int keep : {4, 8}) {
        double sum = 0.0, worst = 0.0;
        std::vector<float> row(static_cast<std::size_t>(bones));
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < bones; ++j) row[j] = h.weights(i, j);
          const int k = std::min(keep, bones);
          std::nth_element(row.begin(), row.begin() + k - 1, row.end(), std::greater<>{});
          double kept = 0.0, total = 0.0;
          for (int j = 0; j < bones; ++j) total += row[j];
          for (int j = 0; j < k; ++j) kept += row[j];
          const double dropped = total > 0.0 ? 1.0 - kept / total : 0.0;
          sum += dropped;
          worst = std::max(worst, dropped);
        }
        std::printf("%s%.2f / %.1f", keep == 4 ? " " : " ; ", 100.0 * sum / n, 100.0 * worst);
      }
      std::printf(" |");
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool tips = false, weights = false, stability = false, find = false, influences = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--tips"))
      tips = true;
    else if (!std::strcmp(argv[i], "--weights"))
      weights = true;
    else if (!std::strcmp(argv[i], "--stability"))
      stability = true;
    else if (!std::strcmp(argv[i], "--find-tips"))
      find = true;
    else if (!std::strcmp(argv[i], "--influences"))
      influences = true;
    else if (argv[i][0] != '-')
      files.emplace_back(argv[i]);
    else {
      std::fprintf(stderr,
                   "usage: rig_quality_bench [--tips] [--weights] [--stability]"
                   " [--influences] [--find-tips] [MESH...]\n");
      return 2;
    }
  }
  if (!tips && !weights && !stability && !find && !influences) tips = weights = stability = true;
  std::vector<Creature> models = posable::rigging::test::all_creatures();
  for (Creature& c : posable::rigging::test::sample_models()) models.push_back(std::move(c));
  for (const std::string& f : files) {
    Creature c = posable::rigging::test::load_model_file(f);
    if (c.shape.vertex_count() == 0) {
      std::fprintf(stderr, "cannot load %s\n", f.c_str());
      return 1;
    }
    c.tips = posable::rigging::test::geodesic_tips(c.shape, 0.12, 0.15);
    for (std::size_t t = 0; t < c.tips.size(); ++t)
      c.tip_names.push_back("tip " + std::to_string(t + 1));
    models.push_back(std::move(c));
  }
  if (find) {
    for (const Creature& c : models) {
      const std::vector<Eigen::Vector3d> found =
          posable::rigging::test::geodesic_tips(c.shape, 0.12, 0.15);
      std::printf("%s (%d vertices):", c.name.c_str(), c.shape.vertex_count());
      for (const Eigen::Vector3d& p : found)
        std::printf(" (%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
      std::printf("\n");
    }
  }
  if (tips) tips_table(models);
  if (weights) weights_table(models);
  if (stability) stability_table(models);
  if (influences) influences_table(models);
  return 0;
}
