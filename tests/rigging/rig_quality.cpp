#include "rig_quality.h"

#include <rigging/prepare.h>
#include <scene/import.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <numeric>
#include <set>

namespace posable::rigging::test {

std::vector<int> dominant_joints(const Rig& rig, const Creature& model) {
  std::vector<int> out;
  for (const Eigen::Vector3d& tip : model.tips) {
    const int v = nearest_vertex(model.shape, tip);
    out.push_back(rig.joints[static_cast<std::size_t>(v)][0]);  // largest weight first
  }
  return out;
}

std::vector<char> own_bones(const Rig& rig, const Creature& model) {
  const std::vector<int> dominant = dominant_joints(rig, model);
  std::vector<char> own(dominant.size(), 0);
  for (std::size_t t = 0; t < dominant.size(); ++t) {
    const int j = dominant[t];
    own[t] = rig.parent[static_cast<std::size_t>(j)] >= 0 &&
             std::count(dominant.begin(), dominant.end(), j) == 1;
  }
  return own;
}

int moved_joints(const Rig& a, const Rig& b, double tolerance) {
  double extent = 0.0;
  for (const Eigen::Vector3d& p : a.position) {
    for (const Eigen::Vector3d& q : a.position) extent = std::max(extent, (p - q).norm());
  }
  const double tol = tolerance * std::max(extent, 1e-12);
  int moved = 0;
  for (const Eigen::Vector3d& q : b.position) {
    const bool kept = std::any_of(a.position.begin(), a.position.end(),
                                  [&](const Eigen::Vector3d& p) { return (p - q).norm() <= tol; });
    moved += kept ? 0 : 1;
  }
  return moved;
}

int split_regions(const Rig& rig, const Shape& shape, bool join_own) {
  const int n = shape.vertex_count();
  const PrepareResult prepared = prepare_mesh(shape.positions, shape.triangles);
  if (!prepared.ok()) return 0;
  const std::vector<int>& welded_of = prepared.mesh.welded_of;
  std::vector<int> root(static_cast<std::size_t>(n));
  const auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  const auto unite = [&](int a, int b) { root[find(a)] = find(b); };
  // Joins the vertices in `in` along edges and welds.
  const auto join = [&](const std::function<bool(int)>& in) {
    std::iota(root.begin(), root.end(), 0);
    std::vector<int> first(prepared.mesh.positions.rows(), -1);
    for (int i = 0; i < n; ++i) {
      if (!in(i)) continue;
      int& f = first[static_cast<std::size_t>(welded_of[i])];
      if (f < 0)
        f = i;
      else
        unite(i, f);
    }
    for (std::size_t t = 0; t + 2 < shape.triangles.size(); t += 3) {
      for (int e = 0; e < 3; ++e) {
        const auto a = static_cast<int>(shape.triangles[t + e]);
        const auto b = static_cast<int>(shape.triangles[t + (e + 1) % 3]);
        if (in(a) && in(b)) unite(a, b);
      }
    }
  };
  join([](int) { return true; });
  std::vector<int> part(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) part[i] = find(i);
  int split = 0;
  for (int joint = 0; joint < static_cast<int>(rig.parent.size()); ++joint) {
    const auto has = [&](int v) {
      for (std::size_t k = 0; k < rig.weights[v].size(); ++k) {
        if (rig.joints[v][k] == joint && rig.weights[v][k] > 0.0f) return true;
      }
      return false;
    };
    join(has);
    std::set<int> owned;  // pieces where the joint is the largest weight somewhere
    for (int i = 0; i < n; ++i) {
      if (join_own && rig.joints[i][0] == joint && rig.weights[i][0] > 0.0f) owned.insert(find(i));
    }
    std::set<std::pair<int, int>> pieces;  // (part, piece), the owned pieces of a part as one
    std::set<int> parts;
    for (int i = 0; i < n; ++i) {
      if (!has(i)) continue;
      const int r = find(i);
      pieces.emplace(part[i], owned.count(r) ? -1 : r);
      parts.insert(part[i]);
    }
    split += pieces.size() > parts.size() ? 1 : 0;
  }
  return split;
}

namespace {

Shape flatten(const scene::Model& model) {
  Shape s;
  for (const scene::Mesh& mesh : model.meshes) {
    const auto offset = static_cast<std::uint32_t>(s.vertex_count());
    for (const auto& p : mesh.positions) s.positions.insert(s.positions.end(), {p.x, p.y, p.z});
    for (std::uint32_t i : mesh.indices) s.triangles.push_back(i + offset);
  }
  return s;
}

struct NamedTip {
  const char* name;
  Eigen::Vector3d at;  // in the file's coordinates (after its node transforms)
};

// Limb tips of the sample models, read off each model by hand.
const std::map<std::string, std::vector<NamedTip>>& known_tips() {
  static const std::map<std::string, std::vector<NamedTip>> tips = {
      {"trex.glb",  // where the file's pose holds them (the importer applies its skin)
       {{"head", {-0.7261, 11.44, 14.11}},
        {"tail", {1.519, 4.529, -16.44}},
        {"left foot", {2.909, 0.091, 2.963}},
        {"right foot", {-2.909, 0.091, 0.3106}},
        {"left hand", {2.04, 5.56, 4.96}},
        {"right hand", {-2.05, 5.5, 4.6}}}},
      {"fox.glb",
       {{"snout", {0, 53.72, 66.62}},
        {"tail", {0, 20.145, -88.095}},
        {"left ear", {12.59, 78.91, 50.62}},
        {"right ear", {-12.59, 78.91, 50.62}},
        {"left fore foot", {4.908, -0.06, 17.18}},
        {"right fore foot", {-4.908, -0.06, 17.18}},
        {"left hind foot", {4.477, -0.122, -31.96}},
        {"right hind foot", {-4.477, -0.122, -31.96}}}},
      {"cesium_man.glb",
       {{"head", {0, 1.5065, 0.1226}},
        {"left hand", {0.5691, 0.7771, 0.1721}},
        {"right hand", {-0.5691, 0.7771, 0.1721}},
        {"left foot", {0.0914, 0, 0.1463}},
        {"right foot", {-0.0914, 0, 0.1463}}}},
      {"rigged_figure.glb",
       {{"head", {0, 1.45, 0}},
        {"left hand", {0.5895, 0.7799, 0.1524}},
        {"right hand", {-0.5895, 0.7799, 0.1524}},
        {"left foot", {0.1322, 0, 0.1779}},
        {"right foot", {-0.1322, 0, 0.1779}}}},
      {"robot_expressive.glb",
       {{"head", {-0.0765, 4.4409, -0.0983}},
        // Where the file's pose holds them: the importer applies the skin's bind matrices.
        {"left hand", {1.524, 0.7957, 0.9904}},
        {"right hand", {-1.443, 0.6303, 1.057}},
        {"left foot", {0.5, -0.02, 0.07}},
        {"right foot", {-0.886, -0.02, 0.16}}}},
      {"stool.glb",
       {{"foot 1", {0.1465, 0, 0.159}},
        {"foot 2", {0.1465, 0, -0.136}},
        {"foot 3", {-0.137, 0, -0.138}},
        {"foot 4", {-0.137, 0, 0.158}}}},
      {"table.glb",
       {{"foot 1", {0.465, 0, 0.25}},
        {"foot 2", {0.465, 0, -0.25}},
        {"foot 3", {-0.465, 0, -0.25}},
        {"foot 4", {-0.465, 0, 0.25}}}},
      {"kenney_chair.glb",
       {{"foot 1", {0.287, 0, 0.344}},
        {"foot 2", {0.287, 0, -0.236}},
        {"foot 3", {-0.293, 0, -0.236}},
        {"foot 4", {-0.293, 0, 0.344}},
        {"top of the back", {0, 1.363, -0.18}}}},
  };
  return tips;
}

}  // namespace

Creature load_model_file(const std::string& path) {
  const scene::LoadResult loaded = scene::load_model(path);
  Creature c;
  c.name = std::filesystem::path(path).filename().string();
  if (!loaded.ok()) return c;
  c.shape = flatten(loaded.model);
  return c;
}

std::vector<Creature> sample_models() {
  std::vector<std::string> paths = {std::string(POSABLE_SOURCE_DIR) + "/assets/models/trex.glb"};
  std::vector<std::string> meshes;
  for (const auto& e : std::filesystem::directory_iterator(std::string(POSABLE_SOURCE_DIR) +
                                                           "/tests/data/meshes")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".glb" || ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl") {
      meshes.push_back(e.path().string());
    }
  }
  std::sort(meshes.begin(), meshes.end());
  paths.insert(paths.end(), meshes.begin(), meshes.end());
  std::vector<Creature> out;
  for (const std::string& path : paths) {
    Creature c = load_model_file(path);
    const auto it = known_tips().find(c.name);
    if (it != known_tips().end()) {
      for (const NamedTip& t : it->second) {
        c.tips.push_back(t.at);
        c.tip_names.emplace_back(t.name);
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace posable::rigging::test
