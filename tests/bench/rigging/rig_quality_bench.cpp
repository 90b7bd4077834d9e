// Rig quality per model and handle count: which limb tips have a bone of their own, how many
// vertices see no bone from inside and fall back to their nearest one, how much weight mass the
// influence limit drops, and how many handles move when the count grows by one.
//
//   rig_quality_bench [--tips] [--weights] [--stability] [--influences [--step K]]
//       [--regions [--step K]] [--deformation] [--reach R] [--find-tips] [--explain MODEL N]
//       [--explain-regions MODEL N] [--history MODEL K] [MESH...]
//
// --reach sets HeatOptions::reach for --influences and for the bounded solve of --deformation
// (0: unbounded). --regions sweeps every count to 100 (every --step) for stray islands and what
// the skin drops; --explain-regions lists the pieces of each joint's region that is in pieces
// along the surface at one model and count. --explain lists one model's joints at N handles, its
// spheres with the prominence of the tip each holds, the tips found with theirs, and the joint
// dominating each named tip. --history lists the last K collapses of one model's history: the
// two spheres each joins (area, tips found and named, centre, radius), what they make and the cost.
//
// Models: the creatures the rigging tests build, the bundled T-rex and tests/data/meshes (with
// their named tips), and every mesh file given (real scans: read where they lie; their tips are
// found from the shape, as the vertices farthest along the surface from the middle, and listed).

#include <rigging/heat_weights.h>
#include <rigging/prepare.h>
#include <rigging/rig.h>
#include <rigging/skeleton.h>
#include <rigging/skin.h>
#include <rigging/sphere_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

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
      " uncovered at 2 x tips | counts from tips + 1 to 40 short of all (covered) |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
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
    std::printf(" %s |", missing.empty() ? "-" : missing.c_str());
    std::string short_counts;
    for (int n = c.limbs() + 1; n <= 40; ++n) {
      const std::vector<char> own = posable::rigging::test::own_bones(rig_at(*rigger, n), c);
      const auto covered = std::count(own.begin(), own.end(), 1);
      if (covered < c.limbs()) {
        short_counts += (short_counts.empty() ? "" : ", ") + std::to_string(n) + " (" +
                        std::to_string(covered) + ")";
      }
    }
    std::printf(" %s |\n", short_counts.empty() ? "-" : short_counts.c_str());
    std::fflush(stdout);
  }
}

void weights_table(const std::vector<Creature>& models) {
  const std::vector<int> counts = {10, 20, 40, 60, 100};
  std::printf(
      "\nFallback share (vertices that see no bone from inside nor reach one that does along the"
      " surface, of the welded ones) and"
      " weight mass dropped by the influence limit (mean / worst vertex), in %%\n");
  std::printf("| model | welded |");
  for (int n : counts) std::printf(" N = %d |", n);
  std::printf(
      " rig ms at 100 | joints whose region is in pieces, per N | cut as stray islands, mean /"
      " worst vertex, worst of these N |\n|---|---|");
  for (std::size_t k = 0; k < counts.size(); ++k) std::printf("---|");
  std::printf("---|---|---|\n");
  for (const Creature& c : models) {
    const auto rigger = make_rigger(c);
    if (!rigger) continue;
    const int welded = rigger->preparation().welded_vertices;
    std::printf("| %s | %d |", c.name.c_str(), welded);
    double ms = 0.0, cut_mean = 0.0, cut_max = 0.0;
    std::string split;
    for (int n : counts) {
      const auto start = std::chrono::steady_clock::now();
      const Rig rig = rig_at(*rigger, n);
      ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto& w = rig.report.weights;
      std::printf(" %.2f ; %.2f / %.1f |", 100.0 * w.unseen_vertices / welded,
                  100.0 * w.mean_dropped, 100.0 * w.max_dropped);
      split += (split.empty() ? "" : " / ") +
               std::to_string(posable::rigging::test::split_regions(rig, c.shape));
      cut_mean = std::max(cut_mean, w.mean_cut_as_islands);
      cut_max = std::max(cut_max, w.max_cut_as_islands);
    }
    std::printf(" %.0f | %s | %.2f / %.1f |\n", ms, split.c_str(), 100.0 * cut_mean,
                100.0 * cut_max);
    std::fflush(stdout);
  }
}

// Every count from 2 to 100 (every `step`-th): the joints whose region keeps a stray island
// (posable::rigging::test::split_regions) and the worst count, those whose region is in pieces
// along the surface alone (both faces of a thin slab: the bone joins them), the weight mass the
// influence limit drops and what the skin cuts as stray islands (mean / worst vertex, in %, each
// the worst over the counts), and the counts where the limit's bars (1% mean, 10% at a vertex)
// fail.
void regions_table(const std::vector<Creature>& models, int step) {
  std::printf(
      "\nOver N = 2..100 (every %d): joints whose region is in pieces (most, at N; counts with"
      " any), weight mass dropped by the influence limit and cut as stray islands (mean / worst"
      " vertex in %%, worst over N), counts over the limit's bars\n",
      step);
  std::printf(
      "| model | joints in pieces, most (N) | counts with any | joints in pieces along the"
      " surface alone, most (N) | dropped by the limit | cut as islands | counts over 1%% mean or"
      " 10%% at a vertex |\n|---|---|---|---|---|---|---|\n");
  for (const Creature& c : models) {
    const auto rigger = make_rigger(c);
    if (!rigger) continue;
    int most = 0, most_at = 0, with_any = 0, over = 0, surface = 0, surface_at = 0;
    double dropped_mean = 0.0, dropped_max = 0.0, cut_mean = 0.0, cut_max = 0.0;
    const int last = std::min(100, rigger->max_handles());
    for (int n = std::max(2, rigger->min_handles()); n <= last; n += step) {
      const Rig rig = rig_at(*rigger, n);
      const int split = posable::rigging::test::split_regions(rig, c.shape);
      if (split > most) {
        most = split;
        most_at = n;
      }
      with_any += split > 0 ? 1 : 0;
      const int apart = posable::rigging::test::split_regions(rig, c.shape, false);
      if (apart > surface) {
        surface = apart;
        surface_at = n;
      }
      const auto& w = rig.report.weights;
      dropped_mean = std::max(dropped_mean, w.mean_dropped);
      dropped_max = std::max(dropped_max, w.max_dropped);
      cut_mean = std::max(cut_mean, w.mean_cut_as_islands);
      cut_max = std::max(cut_max, w.max_cut_as_islands);
      over += w.mean_dropped > 0.01 || w.max_dropped > 0.10 ? 1 : 0;
    }
    std::printf("| %s | %d (%d) | %d | %d (%d) | %.2f / %.1f | %.2f / %.1f | %d |\n",
                c.name.c_str(), most, most_at, with_any, surface, surface_at, 100.0 * dropped_mean,
                100.0 * dropped_max, 100.0 * cut_mean, 100.0 * cut_max, over);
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

// The weight mass dropped when each welded vertex keeps its k largest weights (mean and worst
// vertex), as a pair.
std::pair<double, double> dropped_keeping(const posable::rigging::WeightMatrix& w, int keep) {
  const auto n = static_cast<int>(w.rows());
  const auto bones = static_cast<int>(w.cols());
  const int k = std::min(keep, bones);
  double sum = 0.0, worst = 0.0;
  std::vector<float> row(static_cast<std::size_t>(bones));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < bones; ++j) row[j] = w(i, j);
    std::nth_element(row.begin(), row.begin() + k - 1, row.end(), std::greater<>{});
    double kept = 0.0, total = 0.0;
    for (int j = 0; j < bones; ++j) total += row[j];
    for (int j = 0; j < k; ++j) kept += row[j];
    const double dropped = total > 0.0 ? 1.0 - kept / total : 0.0;
    sum += dropped;
    worst = std::max(worst, dropped);
  }
  return {n > 0 ? sum / n : 0.0, worst};
}

// What the influence limit costs as it grows: the weight mass dropped when each welded vertex
// keeps its k largest weights of the solve (mean / worst vertex), for k = 4 and k = 8 (glTF's
// JOINTS_1/WEIGHTS_1), at a few counts and as the worst over every count from 2 to 100 (every
// `step`-th), with the heat's reach `reach` (HeatOptions::reach; 0 unbounded).
void influences_table(const std::vector<Creature>& models, double reach, int step) {
  using namespace posable::rigging;
  const std::vector<int> counts = {10, 20, 40, 100};
  std::printf(
      "\nWeight mass dropped by keeping the k largest weights per vertex, mean / worst in"
      " %%, k = 4 ; k = 8 (heat reach %g)\n",
      reach);
  std::printf("| model | welded |");
  for (int n : counts) std::printf(" N = %d |", n);
  std::printf(" worst over N = 2..100, k = 4 | k = 8 |\n|---|---|");
  for (std::size_t k = 0; k < counts.size(); ++k) std::printf("---|");
  std::printf("---|---|\n");
  HeatOptions options;
  options.reach = reach;
  for (const Creature& c : models) {
    const PrepareResult prepared = prepare_mesh(c.shape.positions, c.shape.triangles);
    if (!prepared.ok()) continue;
    const CollapseHistory history = build_collapse_history(prepared.mesh);
    const HeatSolver solver(prepared.mesh, options);
    const auto n = static_cast<int>(prepared.mesh.positions.rows());
    std::printf("| %s | %d |", c.name.c_str(), n);
    struct Worst {
      double mean = 0.0, vertex = 0.0;
      int mean_at = 0, vertex_at = 0;
    };
    std::array<Worst, 2> worst;  // k = 4, k = 8
    std::string cells;
    const int most = std::min(100, static_cast<int>(n));
    for (int count = 2; count <= most; ++count) {
      const bool listed = std::find(counts.begin(), counts.end(), count) != counts.end();
      if (!listed && (count - 2) % step != 0) continue;
      const Skeleton skeleton = build_skeleton(sphere_mesh_at(history, count));
      const HeatWeights h = solver.solve(skeleton.joints, skeleton.parent);
      if (!h.ok()) {
        if (listed) cells += " failed |";
        continue;
      }
      std::string cell;
      for (int k = 0; k < 2; ++k) {
        const auto [mean, vertex] = dropped_keeping(h.weights, k == 0 ? 4 : 8);
        Worst& w = worst[static_cast<std::size_t>(k)];
        if (mean > w.mean) w = {mean, w.vertex, count, w.vertex_at};
        if (vertex > w.vertex) w = {w.mean, vertex, w.mean_at, count};
        char text[64];
        std::snprintf(text, sizeof text, "%s%.2f / %.1f", k == 0 ? " " : " ; ", 100.0 * mean,
                      100.0 * vertex);
        cell += text;
      }
      if (listed) cells += cell + " |";
    }
    std::printf("%s", cells.c_str());
    for (const Worst& w : worst) {
      std::printf(" %.2f (N %d) / %.1f (N %d) |", 100.0 * w.mean, w.mean_at, 100.0 * w.vertex,
                  w.vertex_at);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

// A rigid transform as rotation and translation (x -> r x + t).
struct Motion {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

// Poses of the skeleton: each joint turned about its own rest centre by a random axis and an
// angle up to `degrees`, composed down the forest. Deterministic (fixed seed).
std::vector<std::vector<Motion>> random_poses(const posable::rigging::Skeleton& s, int count,
                                              double degrees) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::vector<Motion>> poses;
  for (int p = 0; p < count; ++p) {
    std::vector<Motion> global(s.joints.size());
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
      Eigen::Vector3d axis(unit(random), unit(random), unit(random));
      if (axis.norm() < 1e-6) axis = Eigen::Vector3d::UnitX();
      const double angle = unit(random) * degrees * 3.14159265358979 / 180.0;
      Motion local;
      local.r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
      local.t = s.joints[j].center - local.r * s.joints[j].center;
      const int parent = s.parent[j];
      if (parent < 0) {
        global[j] = local;
      } else {
        const Motion& g = global[static_cast<std::size_t>(parent)];
        global[j] = {g.r * local.r, g.r * local.t + g.t};
      }
    }
    poses.push_back(std::move(global));
  }
  return poses;
}

// Sparse weights of one vertex: (bone, weight), at most `keep` of the largest, renormalized
// (keep 0: all of them).
using Influences = std::vector<std::pair<int, double>>;
std::vector<Influences> skin_of(const posable::rigging::WeightMatrix& w, int keep) {
  std::vector<Influences> out(static_cast<std::size_t>(w.rows()));
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    Influences& row = out[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      if (w(i, j) > 0.0f) row.emplace_back(static_cast<int>(j), w(i, j));
    }
    if (keep > 0 && static_cast<int>(row.size()) > keep) {
      std::partial_sort(row.begin(), row.begin() + keep, row.end(),
                        [](const auto& a, const auto& b) {
                          return a.second > b.second || (a.second == b.second && a.first < b.first);
                        });
      row.resize(static_cast<std::size_t>(keep));
    }
    double total = 0.0;
    for (const auto& [j, x] : row) total += x;
    for (auto& [j, x] : row) x /= total;
  }
  return out;
}

// The influences limited_skin() keeps of each welded vertex.
std::vector<Influences> shipped_skin(const posable::rigging::WeightMatrix& w,
                                     const posable::rigging::PreparedMesh& mesh) {
  std::vector<int> itself(static_cast<std::size_t>(w.rows()));
  std::iota(itself.begin(), itself.end(), 0);
  posable::rigging::WeightStats stats;
  const posable::rigging::Skin skin =
      posable::rigging::limited_skin(w, mesh.triangles, mesh.part_of, itself, stats);
  std::vector<Influences> out(itself.size());
  for (std::size_t i = 0; i < itself.size(); ++i) {
    for (int k = 0; k < posable::rigging::max_influences; ++k) {
      if (skin.weights[i][k] > 0.0f) out[i].emplace_back(skin.joints[i][k], skin.weights[i][k]);
    }
  }
  return out;
}

// Linear blend skinning of every welded vertex.
std::vector<Eigen::Vector3d> blend(const Eigen::MatrixX3d& v, const std::vector<Influences>& skin,
                                   const std::vector<Motion>& pose) {
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    const Eigen::Vector3d p = v.row(i).transpose();
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (const auto& [j, x] : skin[static_cast<std::size_t>(i)]) {
      const Motion& m = pose[static_cast<std::size_t>(j)];
      q += x * (m.r * p + m.t);
    }
    out[static_cast<std::size_t>(i)] = q;
  }
  return out;
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x.empty() ? 0.0 : x[x.size() / 2];
}

// The deformation each skin gives (4 or 8 largest weights, or the skin the rig ships from the
// bounded solve: 8 and stray islands cut), against the one the unbounded heat solve gives with
// every weight (Baran and Popović's, what the skin would draw with no influence limit): over random
// poses (every joint turned up to 20 degrees), the mean and worst vertex distance in 1/1000 of the
// bounding-box diagonal, and the 99th percentile over edges of |length / reference length - 1|
// in % (stretch and creases). Medians over the poses.
void deformation_table(const std::vector<Creature>& models, double reach) {
  using namespace posable::rigging;
  const std::vector<int> counts = {10, 20, 40, 100};
  struct Candidate {
    const char* name;
    bool bounded;
    int keep;
  };
  // keep -1: the skin the rig ships (limited_skin(): 8, and stray islands cut).
  const std::vector<Candidate> candidates = {
      {"unbounded, 4", false, 4}, {"unbounded, 8", false, 8},  {"bounded, 4", true, 4},
      {"bounded, 8", true, 8},    {"bounded, skin", true, -1}, {"bounded, all", true, 0}};
  std::printf(
      "\nDeformation against the unbounded heat solve with every weight, over 8 random poses"
      " (joints turned up to 20 degrees): mean / worst vertex distance in 1/1000 of the diagonal"
      " ; 99th percentile edge length change in %% (medians over the poses); heat reach %g\n",
      reach);
  std::printf("| model | N |");
  for (const Candidate& c : candidates) std::printf(" %s |", c.name);
  std::printf("\n|---|---|");
  for (std::size_t k = 0; k < candidates.size(); ++k) std::printf("---|");
  std::printf("\n");
  HeatOptions unbounded_options;
  unbounded_options.reach = 0.0;
  HeatOptions bounded_options;
  bounded_options.reach = reach;
  for (const Creature& c : models) {
    const PrepareResult prepared = prepare_mesh(c.shape.positions, c.shape.triangles);
    if (!prepared.ok()) continue;
    const PreparedMesh& mesh = prepared.mesh;
    const CollapseHistory history = build_collapse_history(mesh);
    const HeatSolver unbounded(mesh, unbounded_options);
    const HeatSolver bounded(mesh, bounded_options);
    for (int count : counts) {
      if (count > mesh.positions.rows()) continue;
      const Skeleton skeleton = build_skeleton(sphere_mesh_at(history, count));
      const HeatWeights a = unbounded.solve(skeleton.joints, skeleton.parent);
      const HeatWeights b = bounded.solve(skeleton.joints, skeleton.parent);
      if (!a.ok() || !b.ok()) continue;
      const std::vector<std::vector<Motion>> poses = random_poses(skeleton, 8, 20.0);
      const std::vector<Influences> reference_skin = skin_of(a.weights, 0);
      std::vector<std::vector<Eigen::Vector3d>> reference;
      reference.reserve(poses.size());
      for (const auto& pose : poses)
        reference.push_back(blend(mesh.positions, reference_skin, pose));
      std::printf("| %s | %d |", c.name.c_str(), count);
      for (const Candidate& candidate : candidates) {
        const std::vector<Influences> skin =
            candidate.keep < 0 ? shipped_skin(b.weights, mesh)
                               : skin_of(candidate.bounded ? b.weights : a.weights, candidate.keep);
        std::vector<double> means, worsts, creases;
        for (std::size_t p = 0; p < poses.size(); ++p) {
          const std::vector<Eigen::Vector3d> q = blend(mesh.positions, skin, poses[p]);
          double sum = 0.0, worst = 0.0;
          for (std::size_t i = 0; i < q.size(); ++i) {
            const double d = (q[i] - reference[p][i]).norm();
            sum += d;
            worst = std::max(worst, d);
          }
          means.push_back(sum / static_cast<double>(q.size()));
          worsts.push_back(worst);
          std::vector<double> change;
          for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
            for (int e = 0; e < 3; ++e) {
              const int i = mesh.triangles(t, e), j = mesh.triangles(t, (e + 1) % 3);
              const double ref = (reference[p][i] - reference[p][j]).norm();
              if (ref > 0.0) change.push_back(std::abs((q[i] - q[j]).norm() / ref - 1.0));
            }
          }
          const auto at = change.begin() + static_cast<std::ptrdiff_t>(change.size() * 99 / 100);
          std::nth_element(change.begin(), at, change.end());
          creases.push_back(change.empty() ? 0.0 : *at);
        }
        std::printf(" %.2f / %.1f ; %.1f |", 1e3 * median(means), 1e3 * median(worsts),
                    100.0 * median(creases));
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
}

// One model at one count: its joints (position, radius, parent) and the joint dominating each tip.
void explain(const std::vector<Creature>& models, const std::string& name, int handles) {
  for (const Creature& c : models) {
    if (c.name != name) continue;
    const auto rigger = make_rigger(c);
    if (!rigger) return;
    const Rig rig = rig_at(*rigger, handles);
    std::printf("\n%s at %d handles\n| joint | position | radius | parent |\n|---|---|---|---|\n",
                c.name.c_str(), handles);
    for (std::size_t j = 0; j < rig.parent.size(); ++j) {
      const Eigen::Vector3d& p = rig.position[j];
      std::printf("| %zu | %.4g %.4g %.4g | %.4g | %d |\n", j, p.x(), p.y(), p.z(), rig.radius[j],
                  rig.parent[j]);
    }
    const auto prepared = posable::rigging::prepare_mesh(c.shape.positions, c.shape.triangles);
    const auto history = posable::rigging::build_collapse_history(prepared.mesh);
    std::printf("tips found (and their prominence):");
    for (std::size_t t = 0; t < history.tips.size(); ++t) {
      const int v = history.tips[t];
      const Eigen::Vector3d p =
          prepared.mesh.positions.row(v).transpose() * prepared.mesh.scale + prepared.mesh.center;
      std::printf(" (%.3g %.3g %.3g; %.3g)", p.x(), p.y(), p.z(), history.tip_prominence[t]);
    }
    const auto level = posable::rigging::sphere_mesh_at(history, handles);
    std::printf("\nspheres (radius; prominence of the tip they hold):");
    for (std::size_t k = 0; k < level.spheres.size(); ++k) {
      const Eigen::Vector3d p =
          level.spheres[k].center * prepared.mesh.scale + prepared.mesh.center;
      std::printf(" (%.3g %.3g %.3g r %.3g; %.3g)", p.x(), p.y(), p.z(),
                  level.spheres[k].radius * prepared.mesh.scale, level.tip_prominence[k]);
    }
    std::printf("\ntips named (and how far their nearest vertex is):");
    for (const Eigen::Vector3d& p : c.tips) {
      const int v = posable::rigging::test::nearest_vertex(c.shape, p);
      const Eigen::Vector3d q(c.shape.positions[3 * v], c.shape.positions[3 * v + 1],
                              c.shape.positions[3 * v + 2]);
      std::printf(" (%.3g %.3g %.3g; %.2g)", p.x(), p.y(), p.z(), (q - p).norm());
    }
    std::printf("\n");
    const std::vector<int> dominant = posable::rigging::test::dominant_joints(rig, c);
    const std::vector<char> own = posable::rigging::test::own_bones(rig, c);
    for (std::size_t t = 0; t < dominant.size(); ++t) {
      std::printf("%s: joint %d%s\n", c.tip_names[t].c_str(), dominant[t],
                  own[t] ? "" : " (not its own)");
    }
    return;
  }
  std::fprintf(stderr, "no model named %s\n", name.c_str());
}

// Why a joint's region is in pieces: each joint of one model at N handles whose region is in more
// pieces along the surface (edges and welds) than the parts it touches, with its pieces: the part
// each lies in, its vertices (and welded ones), those where the joint is the largest weight, its
// largest and summed weight, and its bounding box. A piece the joint is nowhere the largest in is
// a stray island; pieces it is the largest in are its own (both faces of a thin slab).
void explain_regions(const std::vector<Creature>& models, const std::string& name, int handles) {
  for (const Creature& c : models) {
    if (c.name != name) continue;
    const auto rigger = make_rigger(c);
    if (!rigger) return;
    const Rig rig = rig_at(*rigger, handles);
    const auto prepared = posable::rigging::prepare_mesh(c.shape.positions, c.shape.triangles);
    const std::vector<int>& welded_of = prepared.mesh.welded_of;
    const posable::rigging::test::Shape& shape = c.shape;
    const int n = shape.vertex_count();
    std::vector<int> root(static_cast<std::size_t>(n));
    const auto find = [&](int i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    const auto join = [&](const std::function<bool(int)>& in) {
      std::iota(root.begin(), root.end(), 0);
      std::vector<int> first(static_cast<std::size_t>(prepared.mesh.positions.rows()), -1);
      for (int i = 0; i < n; ++i) {
        if (!in(i)) continue;
        int& f = first[static_cast<std::size_t>(welded_of[i])];
        if (f < 0) {
          f = i;
        } else {
          root[find(i)] = find(f);
        }
      }
      for (std::size_t t = 0; t + 2 < shape.triangles.size(); t += 3) {
        for (int e = 0; e < 3; ++e) {
          const auto a = static_cast<int>(shape.triangles[t + e]);
          const auto b = static_cast<int>(shape.triangles[t + (e + 1) % 3]);
          if (in(a) && in(b)) root[find(a)] = find(b);
        }
      }
    };
    join([](int) { return true; });
    std::vector<int> part(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) part[i] = find(i);
    std::printf("\n%s at %d: %d input vertices, %d welded, %d parts\n", c.name.c_str(), handles, n,
                static_cast<int>(prepared.mesh.positions.rows()), prepared.mesh.part_count);
    for (int joint = 0; joint < static_cast<int>(rig.parent.size()); ++joint) {
      const auto weight = [&](int v) {
        for (std::size_t k = 0; k < rig.weights[v].size(); ++k) {
          if (rig.joints[v][k] == joint && rig.weights[v][k] > 0.0f) return rig.weights[v][k];
        }
        return 0.0f;
      };
      join([&](int v) { return weight(v) > 0.0f; });
      struct Piece {
        int part = 0, vertices = 0, largest_at = 0;
        float max = 0.0f;
        double sum = 0.0;
        std::set<int> welded;
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
      };
      std::map<int, Piece> pieces;
      std::set<int> parts;
      for (int i = 0; i < n; ++i) {
        const float w = weight(i);
        if (!(w > 0.0f)) continue;
        Piece& p = pieces[find(i)];
        p.part = part[i];
        ++p.vertices;
        p.largest_at += rig.joints[i][0] == joint ? 1 : 0;
        p.max = std::max(p.max, w);
        p.sum += w;
        p.welded.insert(welded_of[i]);
        p.lo = p.lo.cwiseMin(shape.vertex(i));
        p.hi = p.hi.cwiseMax(shape.vertex(i));
        parts.insert(part[i]);
      }
      if (pieces.size() <= parts.size()) continue;
      std::printf("joint %d (parent %d): %zu pieces over %zu parts\n", joint, rig.parent[joint],
                  pieces.size(), parts.size());
      for (const auto& [r, p] : pieces) {
        std::printf(
            "  part %d: %d vertices (%zu welded), largest at %d, max %.4g, sum %.4g,"
            " box %.3g %.3g %.3g .. %.3g %.3g %.3g\n",
            p.part, p.vertices, p.welded.size(), p.largest_at, p.max, p.sum, p.lo.x(), p.lo.y(),
            p.lo.z(), p.hi.x(), p.hi.y(), p.hi.z());
      }
    }
    return;
  }
  std::fprintf(stderr, "no model named %s\n", name.c_str());
}

// The last `steps` collapses of one model's history: the count they leave, the two spheres (area,
// tips found, tips named, centre and radius before), the merged sphere and the step's cost.
void history_steps(const std::vector<Creature>& models, const std::string& name, int steps) {
  using namespace posable::rigging;
  for (const Creature& c : models) {
    if (c.name != name) continue;
    const PrepareResult prepared = prepare_mesh(c.shape.positions, c.shape.triangles);
    if (!prepared.ok()) return;
    const PreparedMesh& mesh = prepared.mesh;
    const CollapseHistory history = build_collapse_history(mesh);
    const auto n = static_cast<std::size_t>(mesh.positions.rows());
    Eigen::MatrixX3d normals;
    Eigen::VectorXd areas;
    vertex_normals_and_areas(mesh.positions, mesh.triangles, normals, areas);
    std::vector<double> area(n);
    for (std::size_t v = 0; v < n; ++v) area[v] = areas(static_cast<Eigen::Index>(v));
    std::vector<int> found(n, 0);
    for (int t : history.tips) found[static_cast<std::size_t>(t)] += 1;
    std::vector<std::string> named(n);
    for (std::size_t t = 0; t < c.tips.size(); ++t) {
      const int v = mesh.welded_of[static_cast<std::size_t>(
          posable::rigging::test::nearest_vertex(c.shape, c.tips[t]))];
      named[static_cast<std::size_t>(v)] += c.tip_names[t] + ";";
    }
    std::vector<Eigen::Vector3d> lo(static_cast<std::size_t>(mesh.part_count),
                                    Eigen::Vector3d::Constant(1e30));
    std::vector<Eigen::Vector3d> hi(lo.size(), Eigen::Vector3d::Constant(-1e30));
    std::vector<int> size(lo.size(), 0), held(lo.size(), 0);
    for (std::size_t v = 0; v < n; ++v) {
      const auto p = static_cast<std::size_t>(mesh.part_of[v]);
      const Eigen::Vector3d q =
          mesh.positions.row(static_cast<Eigen::Index>(v)).transpose() * mesh.scale + mesh.center;
      lo[p] = lo[p].cwiseMin(q);
      hi[p] = hi[p].cwiseMax(q);
      ++size[p];
      held[p] += found[v];
    }
    for (std::size_t p = 0; p < lo.size(); ++p) {
      std::printf("part %zu: %d vertices, %d tips, %.3g %.3g %.3g .. %.3g %.3g %.3g\n", p, size[p],
                  held[p], lo[p].x(), lo[p].y(), lo[p].z(), hi[p].x(), hi[p].y(), hi[p].z());
    }
    std::vector<Sphere> sphere = history.initial;
    const std::size_t first =
        history.steps.size() > static_cast<std::size_t>(steps) ? history.steps.size() - steps : 0;
    for (std::size_t s = 0; s < history.steps.size(); ++s) {
      const CollapseStep& step = history.steps[s];
      const auto k = static_cast<std::size_t>(step.kept);
      const auto r = static_cast<std::size_t>(step.removed);
      if (s >= first) {
        const auto side = [&](std::size_t i) {
          const Eigen::Vector3d p = sphere[i].center * mesh.scale + mesh.center;
          std::printf("[%zu a %.3g tips %d (%s) at %.3g %.3g %.3g r %.3g]", i, area[i], found[i],
                      named[i].c_str(), p.x(), p.y(), p.z(), sphere[i].radius * mesh.scale);
        };
        std::printf("-> %zu: ", n - s - 1);
        side(k);
        std::printf(" + ");
        side(r);
        const Eigen::Vector3d p = step.sphere.center * mesh.scale + mesh.center;
        std::printf(" = %.3g %.3g %.3g r %.3g cost %.4g\n", p.x(), p.y(), p.z(),
                    step.sphere.radius * mesh.scale, step.cost);
      }
      area[k] += area[r];
      found[k] += found[r];
      named[k] += named[r];
      sphere[k] = step.sphere;
    }
    return;
  }
  std::fprintf(stderr, "no model named %s\n", name.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  bool tips = false, weights = false, stability = false, find = false, influences = false;
  bool deformation = false, regions_sweep = false;
  std::string explained, regions, historied;
  int explained_at = 0, regions_at = 0, historied_steps = 0;
  double reach = posable::rigging::HeatOptions{}.reach;
  int step = 1;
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
    else if (!std::strcmp(argv[i], "--regions"))
      regions_sweep = true;
    else if (!std::strcmp(argv[i], "--deformation"))
      deformation = true;
    else if (!std::strcmp(argv[i], "--reach") && i + 1 < argc)
      reach = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--step") && i + 1 < argc)
      step = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--explain") && i + 2 < argc) {
      explained = argv[++i];
      explained_at = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--explain-regions") && i + 2 < argc) {
      regions = argv[++i];
      regions_at = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--history") && i + 2 < argc) {
      historied = argv[++i];
      historied_steps = std::atoi(argv[++i]);
    } else if (argv[i][0] != '-')
      files.emplace_back(argv[i]);
    else {
      std::fprintf(stderr,
                   "usage: rig_quality_bench [--tips] [--weights] [--stability]"
                   " [--influences [--step K]] [--regions [--step K]] [--deformation] [--reach R]"
                   " [--find-tips] [--explain MODEL N] [--explain-regions MODEL N]"
                   " [--history MODEL K] [MESH...]\n");
      return 2;
    }
  }
  if (!tips && !weights && !stability && !find && !influences && !deformation && !regions_sweep &&
      explained.empty() && regions.empty() && historied.empty())
    tips = weights = stability = true;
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
  if (!explained.empty()) explain(models, explained, explained_at);
  if (!regions.empty()) explain_regions(models, regions, regions_at);
  if (!historied.empty()) history_steps(models, historied, historied_steps);
  if (tips) tips_table(models);
  if (weights) weights_table(models);
  if (stability) stability_table(models);
  if (influences) influences_table(models, reach, step);
  if (regions_sweep) regions_table(models, step);
  if (deformation) deformation_table(models, reach);
  return 0;
}
