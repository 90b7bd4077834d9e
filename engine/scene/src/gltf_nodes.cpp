#include "gltf_nodes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf_accessors.h"
#include "gltf_checks.h"

namespace posable::scene::detail {
namespace {

glm::dmat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 t(1.0);
  if (node.translation.size() == 3) {
    t = glm::translate(t,
                       glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (len > 0.0 && std::isfinite(len)) t *= glm::mat4_cast(q / len);
  }
  if (node.scale.size() == 3) {
    t = glm::scale(t, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return t;
}

// Turns a primitive's index stream into a triangle list.
std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& idx, int mode) {
  std::vector<std::uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.assign(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(idx.size() / 3 * 3));
  } else if (idx.size() >= 3) {
    out.reserve((idx.size() - 2) * 3);
    for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
      std::uint32_t a = 0;
      std::uint32_t b = 0;
      std::uint32_t c = 0;
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        a = idx[i + (i % 2)];
        b = idx[i + 1 - (i % 2)];
        c = idx[i + 2];
      } else {
        a = idx[0];
        b = idx[i + 1];
        c = idx[i + 2];
      }
      if (a == b || b == c || a == c) continue;
      out.insert(out.end(), {a, b, c});
    }
  }
  return out;
}

class Converter {
 public:
  Converter(const tinygltf::Model& m, ImageStash& stash, const ImportLimits& limits,
            LoadResult& out)
      : m_(m), stash_(stash), limits_(limits), out_(out) {}

  std::string run() {
    copy_images_and_materials(m_, stash_, out_.model);
    std::string problem = compute_world_matrices();
    if (!problem.empty()) return problem;
    std::vector<int> roots;
    int scene = m_.defaultScene;
    if (scene < 0 || static_cast<std::size_t>(scene) >= m_.scenes.size())
      scene = m_.scenes.empty() ? -1 : 0;
    if (scene >= 0) {
      roots = m_.scenes[static_cast<std::size_t>(scene)].nodes;
    } else {
      for (std::size_t n = 0; n < m_.nodes.size(); ++n) {
        if (parent_[n] < 0) roots.push_back(static_cast<int>(n));
      }
    }
    std::vector<char> drawn(m_.nodes.size(), 0);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      if (n < 0 || static_cast<std::size_t>(n) >= m_.nodes.size()) {
        return "the scene refers to node " + std::to_string(n) + ", which does not exist";
      }
      if (drawn[static_cast<std::size_t>(n)]) continue;
      drawn[static_cast<std::size_t>(n)] = 1;
      const tinygltf::Node& node = m_.nodes[static_cast<std::size_t>(n)];
      if (node.mesh >= 0) {
        problem = add_mesh(node, n);
        if (!problem.empty()) return problem;
      }
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
    }
    if (!m_.skins.empty()) {
      out_.warnings.push_back("the file's skin was dropped; the model is rigged afresh");
    }
    if (!m_.animations.empty()) {
      out_.warnings.push_back(std::to_string(m_.animations.size()) + " animation(s) dropped");
    }
    if (has_morph_targets_) out_.warnings.push_back("morph targets dropped");
    for (const std::string& extension : m_.extensionsUsed) {
      if (extension == "KHR_mesh_quantization") continue;
      if (is_texture_codec(extension)) {
        out_.warnings.push_back("textures stored with the extension " +
                                describe_extension(extension) +
                                " can't be decoded; the model is shown without them");
      } else {
        out_.warnings.push_back("the extension " + describe_extension(extension) + " is not kept");
      }
    }
    return {};
  }

 private:
  std::string compute_world_matrices() {
    const std::size_t n = m_.nodes.size();
    parent_.assign(n, -1);
    for (std::size_t p = 0; p < n; ++p) {
      for (int c : m_.nodes[p].children) {
        if (c < 0 || static_cast<std::size_t>(c) >= n) {
          return "node " + std::to_string(p) + " has child " + std::to_string(c) +
                 ", which does not exist";
        }
        if (parent_[static_cast<std::size_t>(c)] >= 0 || static_cast<std::size_t>(c) == p) {
          return "node " + std::to_string(c) +
                 " has more than one parent (the node graph is not a "
                 "tree)";
        }
        parent_[static_cast<std::size_t>(c)] = static_cast<int>(p);
      }
    }
    // Resolve in an order where parents come first; a cycle leaves nodes unresolved.
    world_.assign(n, glm::dmat4(1.0));
    std::vector<char> done(n, 0);
    std::vector<int> stack;
    std::size_t resolved = 0;
    for (std::size_t r = 0; r < n; ++r) {
      if (parent_[r] >= 0) continue;
      stack.push_back(static_cast<int>(r));
      while (!stack.empty()) {
        const auto i = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        const glm::dmat4 parent_world =
            parent_[i] < 0 ? glm::dmat4(1.0) : world_[static_cast<std::size_t>(parent_[i])];
        world_[i] = parent_world * local_matrix(m_.nodes[i]);
        done[i] = 1;
        ++resolved;
        for (int c : m_.nodes[i].children) stack.push_back(c);
      }
    }
    if (resolved != n) return "the node graph has a cycle";
    return {};
  }

  // The matrices a skinned primitive's vertices are blended with (joint world times inverse
  // bind), or empty when the node has no usable skin.
  std::vector<glm::dmat4> joint_matrices(const tinygltf::Node& node) {
    std::vector<glm::dmat4> result;
    if (node.skin < 0 || static_cast<std::size_t>(node.skin) >= m_.skins.size()) return result;
    const tinygltf::Skin& skin = m_.skins[static_cast<std::size_t>(node.skin)];
    std::vector<double> ibm;
    int comps = 0;
    if (skin.inverseBindMatrices >= 0) {
      if (!read_accessor(m_, skin.inverseBindMatrices, ibm, comps).empty() || comps != 16 ||
          ibm.size() / 16 < skin.joints.size()) {
        return result;
      }
    }
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      const int jn = skin.joints[j];
      if (jn < 0 || static_cast<std::size_t>(jn) >= world_.size()) return {};
      glm::dmat4 inverse_bind(1.0);
      if (!ibm.empty()) inverse_bind = glm::make_mat4(ibm.data() + 16 * j);
      result.push_back(world_[static_cast<std::size_t>(jn)] * inverse_bind);
    }
    return result;
  }

  std::string add_mesh(const tinygltf::Node& node, int node_index) {
    if (static_cast<std::size_t>(node.mesh) >= m_.meshes.size()) {
      return "node " + std::to_string(node_index) + " refers to mesh " + std::to_string(node.mesh) +
             ", which does not exist";
    }
    const tinygltf::Mesh& mesh = m_.meshes[static_cast<std::size_t>(node.mesh)];
    const glm::dmat4& world = world_[static_cast<std::size_t>(node_index)];
    const std::vector<glm::dmat4> joints = joint_matrices(node);
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string label = "mesh " + std::to_string(node.mesh) +
                                (mesh.name.empty() ? "" : " ('" + mesh.name + "')") +
                                " primitive " + std::to_string(p);
      if (!prim.targets.empty()) has_morph_targets_ = true;
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        out_.warnings.push_back(label + " draws points or lines; skipped");
        continue;
      }
      const auto position = prim.attributes.find("POSITION");
      if (position == prim.attributes.end()) {
        out_.warnings.push_back(label + " has no POSITION; skipped");
        continue;
      }
      std::vector<double> values;
      int comps = 0;
      std::string problem = check_budget(prim, position->second, label);
      if (!problem.empty()) return problem;
      problem = read_accessor(m_, position->second, values, comps);
      if (!problem.empty()) return label + ": POSITION " + problem;
      if (comps != 3) return label + ": POSITION is not a vec3";
      const std::size_t n = values.size() / 3;
      if (n > std::numeric_limits<std::uint32_t>::max()) return label + " has too many vertices";
      Mesh out;
      out.name = mesh.name.empty() ? node.name : mesh.name;
      out.material =
          prim.material >= 0 && static_cast<std::size_t>(prim.material) < m_.materials.size()
              ? prim.material
              : -1;
      out.positions.resize(n);
      for (std::size_t v = 0; v < n; ++v) {
        out.positions[v] = glm::vec3(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
      }
      const auto attribute = [&](const char* name, int want_min, int want_max,
                                 std::vector<double>& data) -> int {
        const auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) return 0;
        int c = 0;
        const std::string why = read_accessor(m_, it->second, data, c);
        if (!why.empty() || c < want_min || c > want_max ||
            data.size() / static_cast<std::size_t>(c) != n) {
          out_.warnings.push_back(label + ": " + name + " is unusable and was left out" +
                                  (why.empty() ? "" : " (" + why + ")"));
          return 0;
        }
        return c;
      };
      if (attribute("NORMAL", 3, 3, values) == 3) {
        out.normals.resize(n);
        for (std::size_t v = 0; v < n; ++v) {
          out.normals[v] = glm::vec3(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
        }
      }
      if (attribute("TEXCOORD_0", 2, 2, values) == 2) {
        out.uvs.resize(n);
        for (std::size_t v = 0; v < n; ++v)
          out.uvs[v] = glm::vec2(values[2 * v], values[2 * v + 1]);
      }
      if (const int c = attribute("COLOR_0", 3, 4, values); c > 0) {
        out.colors.resize(n);
        for (std::size_t v = 0; v < n; ++v) {
          const double* x = values.data() + v * static_cast<std::size_t>(c);
          out.colors[v] = glm::vec4(x[0], x[1], x[2], c == 4 ? x[3] : 1.0);
        }
      }
      std::vector<std::uint32_t> stream;
      if (prim.indices >= 0) {
        problem = read_accessor(m_, prim.indices, values, comps);
        if (!problem.empty()) return label + ": indices " + problem;
        const int type = m_.accessors[static_cast<std::size_t>(prim.indices)].componentType;
        if (comps != 1 || (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                           type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                           type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
          return label + ": indices are not unsigned integer scalars";
        }
        stream.resize(values.size());
        for (std::size_t i = 0; i < values.size(); ++i) {
          if (values[i] >= static_cast<double>(n)) {
            return label + ": index " + std::to_string(static_cast<std::uint64_t>(values[i])) +
                   " is out of range (" + std::to_string(n) + " vertices)";
          }
          stream[i] = static_cast<std::uint32_t>(values[i]);
        }
      } else {
        stream.resize(n);
        for (std::size_t i = 0; i < n; ++i) stream[i] = static_cast<std::uint32_t>(i);
      }
      out.indices = triangle_list(stream, prim.mode);
      if (prim.mode == TINYGLTF_MODE_TRIANGLES && stream.size() % 3 != 0) {
        out_.warnings.push_back(label + " has " + std::to_string(stream.size() % 3) +
                                " index(es) after its last whole triangle; ignored");
      }
      if (out.indices.empty()) continue;
      problem = place(out, prim, world, joints, label);
      if (!problem.empty()) return problem;
      out_.model.meshes.push_back(std::move(out));
    }
    return {};
  }

  // Moves a primitive into model coordinates: by its node's world matrix, or for a skinned
  // primitive by the skin at the pose the file's nodes describe (what a viewer shows).
  std::string place(Mesh& mesh, const tinygltf::Primitive& prim, const glm::dmat4& world,
                    const std::vector<glm::dmat4>& joints, const std::string& label) {
    const std::size_t n = mesh.positions.size();
    std::vector<glm::dmat4> per_vertex;
    if (!joints.empty()) {
      // Each set of 4 influences the file has (JOINTS_0/WEIGHTS_0, then JOINTS_1/WEIGHTS_1 and
      // on), as long as they come whole.
      std::vector<std::vector<double>> jv;
      std::vector<std::vector<double>> wv;
      for (int set = 0;; ++set) {
        const auto ji = prim.attributes.find("JOINTS_" + std::to_string(set));
        const auto wi = prim.attributes.find("WEIGHTS_" + std::to_string(set));
        std::vector<double> j;
        std::vector<double> w;
        int jc = 0;
        int wc = 0;
        if (ji == prim.attributes.end() || wi == prim.attributes.end() ||
            !read_accessor(m_, ji->second, j, jc).empty() ||
            !read_accessor(m_, wi->second, w, wc).empty() || jc != 4 || wc != 4 ||
            j.size() != 4 * n || w.size() != 4 * n) {
          break;
        }
        jv.push_back(std::move(j));
        wv.push_back(std::move(w));
      }
      if (!jv.empty()) {
        per_vertex.resize(n);
        for (std::size_t v = 0; v < n && !per_vertex.empty(); ++v) {
          glm::dmat4 blend(0.0);
          double total = 0.0;
          for (std::size_t set = 0; set < jv.size(); ++set) {
            for (std::size_t k = 0; k < 4; ++k) {
              const double w = wv[set][4 * v + k];
              const double j = jv[set][4 * v + k];
              if (!(w > 0.0)) continue;
              if (j >= static_cast<double>(joints.size())) {
                return label + ": JOINTS_" + std::to_string(set) + " refers to joint " +
                       std::to_string(static_cast<std::uint64_t>(j)) + " of a skin with " +
                       std::to_string(joints.size());
              }
              blend += joints[static_cast<std::size_t>(j)] * w;
              total += w;
            }
          }
          per_vertex[v] = total > 0.0 ? blend / total : world;
        }
      }
    }
    const auto matrix = [&](std::size_t v) -> const glm::dmat4& {
      return per_vertex.empty() ? world : per_vertex[v];
    };
    const glm::dmat3 world_normal = glm::transpose(glm::inverse(glm::dmat3(world)));
    for (std::size_t v = 0; v < n; ++v) {
      const glm::dmat4& m = matrix(v);
      mesh.positions[v] = glm::vec3(m * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
      if (!mesh.normals.empty()) {
        const glm::dmat3 nm =
            per_vertex.empty() ? world_normal : glm::transpose(glm::inverse(glm::dmat3(m)));
        glm::dvec3 normal = nm * glm::dvec3(mesh.normals[v]);
        const double len = glm::length(normal);
        mesh.normals[v] =
            len > 0.0 && std::isfinite(len) ? glm::vec3(normal / len) : glm::vec3(0.0f, 0.0f, 1.0f);
      }
    }
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      if (glm::determinant(glm::dmat3(matrix(mesh.indices[t]))) < 0.0) {
        std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
      }
    }
    return {};
  }

  // Refuses a primitive that would take the model past the vertex or triangle limit, before its
  // accessors are read.
  std::string check_budget(const tinygltf::Primitive& prim, int position,
                           const std::string& label) {
    std::uint64_t vertices = 0;
    if (position >= 0 && static_cast<std::size_t>(position) < m_.accessors.size()) {
      vertices = m_.accessors[static_cast<std::size_t>(position)].count;
    }
    std::uint64_t corners = vertices;
    if (prim.indices >= 0 && static_cast<std::size_t>(prim.indices) < m_.accessors.size()) {
      corners = m_.accessors[static_cast<std::size_t>(prim.indices)].count;
    }
    const std::uint64_t triangles = prim.mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners;
    if (vertices > limits_.max_vertices - std::min(vertices_, limits_.max_vertices)) {
      return label + " has " + std::to_string(vertices) + " vertices, which takes the model past " +
             std::to_string(limits_.max_vertices) +
             ", the most Posable opens (its memory budget on a phone)";
    }
    if (triangles > limits_.max_triangles - std::min(triangles_, limits_.max_triangles)) {
      return label + " has " + std::to_string(triangles) +
             " triangles, which takes the model past " + std::to_string(limits_.max_triangles) +
             ", the most Posable opens (its memory budget on a phone)";
    }
    vertices_ += static_cast<std::size_t>(vertices);
    triangles_ += static_cast<std::size_t>(triangles);
    return {};
  }

  const tinygltf::Model& m_;
  ImageStash& stash_;
  const ImportLimits& limits_;
  std::size_t vertices_ = 0;
  std::size_t triangles_ = 0;
  LoadResult& out_;
  std::vector<int> parent_;
  std::vector<glm::dmat4> world_;
  bool has_morph_targets_ = false;
};

}  // namespace

std::string convert_gltf(const tinygltf::Model& m, ImageStash& stash, const ImportLimits& limits,
                         LoadResult& out) {
  return Converter(m, stash, limits, out).run();
}

}  // namespace posable::scene::detail
