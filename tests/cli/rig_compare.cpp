// rig_compare: whether two posable-rig runs on the same model made the same rig, within stated
// tolerances. CI rigs the sample models natively and under qemu as arm64 and compares them, so
// no golden files need updating when rigging changes.
//
//   rig_compare [--position T] [--weight T] A.glb B.glb
//
// Each GLB's report is read from beside it (A.json, B.json, as written by --report). The rigs
// match when both have the same joints with the same parents, every joint position and radius
// agrees within T times the model's bounding-box diagonal (--position, default 1e-6), and every
// vertex's weight for every joint agrees within T (--weight, default 1e-5; the weights per
// vertex of the GLB, up to 8 in JOINTS_0/1, a joint missing from one side counting as weight 0).
// Prints one line of the largest differences; exit code 0 when they match, 1 when not, 2 on bad
// arguments or files.

#include <scene/import.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace {

using nlohmann::json;

// One vertex's skin: joint -> weight.
using Influences = std::map<int, double>;

// NOLINTNEXTLINE(bugprone-exception-escape): its implicit moves are json's, which may throw
struct Rig {
  posable::scene::Model model;   // for the bounds (Posable's import bakes the skin away)
  std::vector<Influences> skin;  // every primitive's vertices, in file order
  json report;
};

// Reads component c of element i of an accessor as a number (normalized integers scaled to 0..1).
double element(const tinygltf::Model& m, const tinygltf::Accessor& a, std::size_t i, int c) {
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const int count = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  const std::size_t stride =
      view.byteStride ? view.byteStride : static_cast<std::size_t>(size * count);
  const unsigned char* p = m.buffers[static_cast<std::size_t>(view.buffer)].data.data() +
                           view.byteOffset + a.byteOffset + i * stride +
                           static_cast<std::size_t>(c * size);
  double value = 0.0;
  double scale = 1.0;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      value = *p;
      scale = 255.0;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v = 0;
      std::memcpy(&v, p, sizeof v);
      value = v;
      scale = 65535.0;
      break;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v = 0.0f;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    default:
      return 0.0;
  }
  return a.normalized ? value / scale : value;
}

bool read_skin(const std::string& glb, std::vector<Influences>& skin, std::string& error) {
  tinygltf::TinyGLTF reader;
  tinygltf::Model m;
  std::string warning;
  if (!reader.LoadBinaryFromFile(&m, &error, &warning, glb)) return false;
  for (const tinygltf::Mesh& mesh : m.meshes) {
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      const auto ji = prim.attributes.find("JOINTS_0");
      const auto wi = prim.attributes.find("WEIGHTS_0");
      if (ji == prim.attributes.end() || wi == prim.attributes.end()) {
        error = glb + ": a primitive of mesh '" + mesh.name + "' has no skin";
        return false;
      }
      // Every set of 4 influences: JOINTS_0/WEIGHTS_0, then JOINTS_1/WEIGHTS_1 where written.
      std::vector<std::pair<const tinygltf::Accessor*, const tinygltf::Accessor*>> sets;
      for (int set = 0;; ++set) {
        const auto js = prim.attributes.find("JOINTS_" + std::to_string(set));
        const auto ws = prim.attributes.find("WEIGHTS_" + std::to_string(set));
        if (js == prim.attributes.end() || ws == prim.attributes.end()) break;
        sets.emplace_back(&m.accessors[static_cast<std::size_t>(js->second)],
                          &m.accessors[static_cast<std::size_t>(ws->second)]);
      }
      std::size_t count = m.accessors[static_cast<std::size_t>(wi->second)].count;
      for (const auto& [ja, wa] : sets) count = std::min({count, ja->count, wa->count});
      for (std::size_t v = 0; v < count; ++v) {
        Influences influences;
        for (const auto& [ja, wa] : sets) {
          for (int k = 0; k < 4; ++k) {
            const double w = element(m, *wa, v, k);
            if (w > 0.0) influences[static_cast<int>(element(m, *ja, v, k))] += w;
          }
        }
        skin.push_back(std::move(influences));
      }
    }
  }
  return true;
}

bool load(const std::string& glb, Rig& rig, std::string& error) {
  posable::scene::LoadResult loaded = posable::scene::load_model(glb);
  if (!loaded.ok()) {
    error = loaded.error;
    return false;
  }
  rig.model = std::move(loaded.model);
  if (!read_skin(glb, rig.skin, error)) return false;
  const std::filesystem::path report = std::filesystem::path(glb).replace_extension(".json");
  std::ifstream in(report);
  if (!in) {
    error = report.string() + ": cannot open";
    return false;
  }
  rig.report = json::parse(in, nullptr, false);
  if (rig.report.is_discarded() || !rig.report.contains("joints")) {
    error = report.string() + ": not a posable-rig report";
    return false;
  }
  return true;
}

glm::dvec3 position(const json& joint) {
  const json& p = joint["position"];
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

int usage() {
  std::fprintf(stderr, "usage: rig_compare [--position T] [--weight T] A.glb B.glb\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape): a tool may end on one
  double position_tolerance = 1e-6;
  double weight_tolerance = 1e-5;
  std::string files[2];
  int file_count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--position" || arg == "--weight") && i + 1 < argc) {
      char* end = nullptr;
      const double value = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(value >= 0.0)) return usage();
      (arg == "--position" ? position_tolerance : weight_tolerance) = value;
    } else if (file_count < 2 && !arg.starts_with("--")) {
      files[file_count++] = arg;
    } else {
      return usage();
    }
  }
  if (file_count != 2) return usage();

  Rig a;
  Rig b;
  std::string error;
  if (!load(files[0], a, error) || !load(files[1], b, error)) {
    std::fprintf(stderr, "rig_compare: %s\n", error.c_str());
    return 2;
  }
  const std::string name = std::filesystem::path(files[0]).stem().string();

  const json& ja = a.report["joints"];
  const json& jb = b.report["joints"];
  if (ja.size() != jb.size()) {
    std::printf("%s: DIFFERENT: %zu joints against %zu\n", name.c_str(), ja.size(), jb.size());
    return 1;
  }
  const auto [lo, hi] = a.model.bounds();
  const double diagonal = glm::length(glm::dvec3(hi - lo));
  int parents_differ = 0;
  double position_error = 0.0;
  double radius_error = 0.0;
  for (std::size_t j = 0; j < ja.size(); ++j) {
    if (ja[j]["parent"] != jb[j]["parent"]) ++parents_differ;
    position_error = std::max(position_error, glm::length(position(ja[j]) - position(jb[j])));
    radius_error = std::max(
        radius_error, std::abs(ja[j]["radius"].get<double>() - jb[j]["radius"].get<double>()));
  }
  position_error /= diagonal;
  radius_error /= diagonal;

  // Weights, vertex by vertex, as the sparse maps joint -> weight that the influences are.
  if (a.skin.size() != b.skin.size()) {
    std::printf("%s: DIFFERENT: %zu skinned vertices against %zu\n", name.c_str(), a.skin.size(),
                b.skin.size());
    return 1;
  }
  const std::size_t vertices = a.skin.size();
  std::size_t sets_differ = 0;
  double weight_error = 0.0;
  double weight_error_sum = 0.0;
  for (std::size_t v = 0; v < vertices; ++v) {
    Influences diff = a.skin[v];
    for (const auto& [joint, w] : b.skin[v]) diff[joint] -= w;
    double worst = 0.0;
    for (const auto& [joint, d] : diff) worst = std::max(worst, std::abs(d));
    if (diff.size() != a.skin[v].size() || diff.size() != b.skin[v].size()) ++sets_differ;
    weight_error = std::max(weight_error, worst);
    weight_error_sum += worst;
  }

  const bool match = parents_differ == 0 && position_error <= position_tolerance &&
                     radius_error <= position_tolerance && weight_error <= weight_tolerance;
  std::printf(
      "%s: %s: %zu joints, %d parents differ, position %.2e and radius %.2e of the diagonal "
      "(tolerance %.0e); %zu vertices, weight max %.2e mean %.2e (tolerance %.0e), %zu with "
      "another joint among their influences\n",
      name.c_str(), match ? "same" : "DIFFERENT", ja.size(), parents_differ, position_error,
      radius_error, position_tolerance, vertices, weight_error,
      vertices ? weight_error_sum / static_cast<double>(vertices) : 0.0, weight_tolerance,
      sets_differ);
  return match ? 0 : 1;
}
