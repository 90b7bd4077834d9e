// GLB export, written directly (JSON through nlohmann, the binary chunk by hand) so that every
// byte of the layout is chosen here and checked by the Khronos validator in the tests.

#include <scene/export.h>

#include <base/atomic_file.h>
#include <scene/bone_frames.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>

#include <stb_image_write.h>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace posable::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int gl_float = 5126;
constexpr int gl_unsigned_byte = 5121;
constexpr int gl_unsigned_short = 5123;
constexpr int gl_unsigned_int = 5125;
constexpr int gl_array_buffer = 34962;
constexpr int gl_element_array_buffer = 34963;

class GlbBuilder {
 public:
  // Appends bytes as a new bufferView (4-byte aligned) and returns its index.
  int add_view(const void* data, std::size_t size, int target) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    bin_.insert(bin_.end(), bytes, bytes + size);
    views_.push_back(std::move(view));
    return static_cast<int>(views_.size() - 1);
  }

  int add_accessor(int view, int component_type, std::size_t count, const char* type,
                   const json& extra = json::object()) {
    json a = {
        {"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
    a.update(extra);
    accessors_.push_back(std::move(a));
    return static_cast<int>(accessors_.size() - 1);
  }

  template <typename T>
  int add_attribute(const std::vector<T>& values, int component_type, const char* type,
                    const json& extra = json::object()) {
    const int view = add_view(values.data(), values.size() * sizeof(T), gl_array_buffer);
    return add_accessor(view, component_type, values.size(), type, extra);
  }

  std::vector<std::uint8_t> finish(json doc) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    if (!bin_.empty()) {
      doc["buffers"] = json::array({{{"byteLength", bin_.size()}}});
      doc["bufferViews"] = views_;
      doc["accessors"] = accessors_;
    }
    std::string text = doc.dump();
    while (text.size() % 4 != 0) text.push_back(' ');
    std::vector<std::uint8_t> out;
    const auto put32 = [&out](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    };
    const std::size_t total = 12 + 8 + text.size() + (bin_.empty() ? 0 : 8 + bin_.size());
    put32(0x46546C67u);  // "glTF"
    put32(2);
    put32(static_cast<std::uint32_t>(total));
    put32(static_cast<std::uint32_t>(text.size()));
    put32(0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (!bin_.empty()) {
      put32(static_cast<std::uint32_t>(bin_.size()));
      put32(0x004E4942u);  // "BIN\0"
      out.insert(out.end(), bin_.begin(), bin_.end());
    }
    return out;
  }

  [[nodiscard]] std::size_t size() const { return bin_.size(); }

 private:
  std::vector<std::uint8_t> bin_;
  json views_ = json::array();
  json accessors_ = json::array();
};

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

// The influences of one vertex (4, or 8 with the second set) as the validator wants them: finite,
// non-negative, summing to one, no joint twice, unused slots joint 0 with weight 0.
void clean_influences(const std::array<std::uint16_t, 8>& joints,
                      const std::array<float, 8>& weights, int count, std::size_t joint_count,
                      std::array<std::uint16_t, 8>& out_joints, std::array<float, 8>& out_weights) {
  out_joints = {};
  out_weights = {};
  int used = 0;
  for (int k = 0; k < count; ++k) {
    const float w = weights[static_cast<std::size_t>(k)];
    const std::uint16_t j = joints[static_cast<std::size_t>(k)];
    if (!(w > 0.0f) || !std::isfinite(w) || j >= joint_count) continue;
    int slot = 0;
    while (slot < used && out_joints[static_cast<std::size_t>(slot)] != j) ++slot;
    if (slot == used) out_joints[static_cast<std::size_t>(used++)] = j;
    out_weights[static_cast<std::size_t>(slot)] += w;
  }
  float total = 0.0f;
  for (float w : out_weights) total += w;
  if (used == 0 || !(total > 0.0f)) {
    out_joints = {};
    out_weights = {};
    out_weights[0] = 1.0f;
    return;
  }
  for (float& w : out_weights) w /= total;
}

// Per-vertex tangents (xyz unit, w the bitangent's handedness) from UV derivatives, for
// normal-mapped materials: glTF viewers otherwise generate their own, which differ between them.
// `normals` are unit length.
std::vector<glm::vec4> tangents(const Mesh& mesh, const std::vector<glm::vec3>& normals) {
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> tan(n, glm::vec3(0.0f));
  std::vector<glm::vec3> bit(n, glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t];
    const std::uint32_t b = mesh.indices[t + 1];
    const std::uint32_t c = mesh.indices[t + 2];
    const glm::vec3 e1 = mesh.positions[b] - mesh.positions[a];
    const glm::vec3 e2 = mesh.positions[c] - mesh.positions[a];
    const glm::vec2 d1 = mesh.uvs[b] - mesh.uvs[a];
    const glm::vec2 d2 = mesh.uvs[c] - mesh.uvs[a];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;
    const glm::vec3 s = (e1 * d2.y - e2 * d1.y) / det;
    const glm::vec3 u = (e2 * d1.x - e1 * d2.x) / det;
    if (!finite(s) || !finite(u)) continue;
    for (std::uint32_t v : {a, b, c}) {
      tan[v] += s;
      bit[v] += u;
    }
  }
  std::vector<glm::vec4> out(n);
  for (std::size_t v = 0; v < n; ++v) {
    const glm::vec3& nv = normals[v];
    glm::vec3 t = tan[v] - nv * glm::dot(nv, tan[v]);
    float len = glm::length(t);
    if (!(len > 1e-12f) || !std::isfinite(len)) {
      // No usable UV gradient: any direction perpendicular to the normal.
      t = std::abs(nv.x) < 0.9f ? glm::cross(nv, glm::vec3(1.0f, 0.0f, 0.0f))
                                : glm::cross(nv, glm::vec3(0.0f, 1.0f, 0.0f));
      len = glm::length(t);
    }
    t /= len;
    const float w = glm::dot(glm::cross(nv, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    out[v] = glm::vec4(t, w);
  }
  return out;
}

json texture_info(const TextureRef& ref, const std::vector<int>& texture_map,
                  const char* scale_key) {
  json info = {{"index", texture_map[static_cast<std::size_t>(ref.texture)]}};
  if (scale_key != nullptr && ref.scale != 1.0f) info[scale_key] = ref.scale;
  return info;
}

std::string build(const Model& model, const ExportOptions& options,
                  std::vector<std::uint8_t>& glb) {
  const Skeleton& skeleton = model.skeleton;
  const std::size_t joint_count = skeleton.joints.size();
  const bool rigged = !skeleton.empty();
  if (joint_count > 65535) return "the skeleton has more than 65535 joints";
  if (options.pose && options.pose->local.size() != joint_count) {
    return "the pose has " + std::to_string(options.pose->local.size()) +
           " joint transforms but the skeleton has " + std::to_string(joint_count) + " joints";
  }
  for (std::size_t j = 0; j < joint_count; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent >= static_cast<int>(j) || parent < -1) {
      return "joint " + std::to_string(j) + " has parent " + std::to_string(parent) +
             " (parents must come before their children)";
    }
    if (!finite(skeleton.joints[j].rest_position)) {
      return "joint " + std::to_string(j) + " has a non-finite rest position";
    }
  }

  GlbBuilder b;
  json doc = {{"asset", {{"version", "2.0"}, {"generator", options.generator}}}};
  json nodes = json::array();
  json scene_nodes = json::array();

  // Images, samplers, textures, materials: only what can be written; indices remapped.
  json images = json::array();
  std::vector<int> image_map(model.images.size(), -1);
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const Image& image = model.images[i];
    std::vector<std::uint8_t> png;
    const std::vector<std::uint8_t>* bytes = &image.encoded.bytes();
    std::string mime = image.mime_type;
    if (image.encoded.empty() || (mime != "image/png" && mime != "image/jpeg")) {
      if (image.rgba.size() !=
              static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4 ||
          image.width <= 0 ||
          !stbi_write_png_to_func(&append_bytes, &png, image.width, image.height, 4,
                                  image.rgba.data(), image.width * 4)) {
        continue;
      }
      bytes = &png;
      mime = "image/png";
    }
    json entry = {{"bufferView", b.add_view(bytes->data(), bytes->size(), 0)}, {"mimeType", mime}};
    if (!image.name.empty()) entry["name"] = image.name;
    image_map[i] = static_cast<int>(images.size());
    images.push_back(std::move(entry));
  }
  // Samplers are written when a written texture uses them, so none is left unused.
  json samplers = json::array();
  std::vector<int> sampler_map(model.samplers.size(), -1);
  const auto sampler_index = [&](int s) {
    auto& mapped = sampler_map[static_cast<std::size_t>(s)];
    if (mapped < 0) {
      const Sampler& sampler = model.samplers[static_cast<std::size_t>(s)];
      json entry = {{"wrapS", sampler.wrap_s}, {"wrapT", sampler.wrap_t}};
      if (sampler.mag_filter >= 0) entry["magFilter"] = sampler.mag_filter;
      if (sampler.min_filter >= 0) entry["minFilter"] = sampler.min_filter;
      mapped = static_cast<int>(samplers.size());
      samplers.push_back(std::move(entry));
    }
    return mapped;
  };
  json textures = json::array();
  std::vector<int> texture_map(model.textures.size(), -1);
  for (std::size_t t = 0; t < model.textures.size(); ++t) {
    const Texture& tex = model.textures[t];
    if (tex.image < 0 || static_cast<std::size_t>(tex.image) >= image_map.size() ||
        image_map[static_cast<std::size_t>(tex.image)] < 0) {
      continue;
    }
    json entry = {{"source", image_map[static_cast<std::size_t>(tex.image)]}};
    if (tex.sampler >= 0 && static_cast<std::size_t>(tex.sampler) < model.samplers.size()) {
      entry["sampler"] = sampler_index(tex.sampler);
    }
    texture_map[t] = static_cast<int>(textures.size());
    textures.push_back(std::move(entry));
  }
  const auto usable = [&](const TextureRef& ref) {
    return ref.texture >= 0 && static_cast<std::size_t>(ref.texture) < texture_map.size() &&
           texture_map[static_cast<std::size_t>(ref.texture)] >= 0;
  };
  json materials = json::array();
  for (const Material& m : model.materials) {
    // Only TEXCOORD_0 is written, so every texture reads set 0.
    json pbr = {
        {"baseColorFactor", {m.base_color.x, m.base_color.y, m.base_color.z, m.base_color.w}},
        {"metallicFactor", m.metallic},
        {"roughnessFactor", m.roughness}};
    if (usable(m.base_color_texture)) {
      pbr["baseColorTexture"] = texture_info(m.base_color_texture, texture_map, nullptr);
    }
    if (usable(m.metallic_roughness_texture)) {
      pbr["metallicRoughnessTexture"] =
          texture_info(m.metallic_roughness_texture, texture_map, nullptr);
    }
    json entry = {{"pbrMetallicRoughness", pbr}};
    if (!m.name.empty()) entry["name"] = m.name;
    if (usable(m.normal_texture))
      entry["normalTexture"] = texture_info(m.normal_texture, texture_map, "scale");
    if (usable(m.occlusion_texture)) {
      entry["occlusionTexture"] = texture_info(m.occlusion_texture, texture_map, "strength");
    }
    if (usable(m.emissive_texture)) {
      entry["emissiveTexture"] = texture_info(m.emissive_texture, texture_map, nullptr);
    }
    if (m.emissive != glm::vec3(0.0f))
      entry["emissiveFactor"] = json::array({m.emissive.x, m.emissive.y, m.emissive.z});
    if (m.alpha_mode == AlphaMode::Mask) {
      entry["alphaMode"] = "MASK";
      entry["alphaCutoff"] = m.alpha_cutoff;
    } else if (m.alpha_mode == AlphaMode::Blend) {
      entry["alphaMode"] = "BLEND";
    }
    if (m.double_sided) entry["doubleSided"] = true;
    materials.push_back(std::move(entry));
  }

  // Meshes: one glTF mesh, one primitive, one root node each.
  json meshes = json::array();
  const int skin_index = 0;
  for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
    const Mesh& mesh = model.meshes[mi];
    const std::size_t n = mesh.positions.size();
    const std::string label = "mesh " + std::to_string(mi) + " ('" + mesh.name + "')";
    if (n == 0 || mesh.indices.size() < 3) continue;
    if (n > std::numeric_limits<std::uint32_t>::max()) return label + " has too many vertices";
    if (mesh.indices.size() % 3 != 0) return label + " has a partial triangle";
    std::uint32_t max_index = 0;
    for (std::uint32_t i : mesh.indices) {
      if (i >= n) return label + " has index " + std::to_string(i) + " out of range";
      max_index = std::max(max_index, i);
    }
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& p : mesh.positions) {
      if (!finite(p)) return label + " has a NaN or infinite position";
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    json attributes;
    attributes["POSITION"] =
        b.add_attribute(mesh.positions, gl_float, "VEC3",
                        {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
    if (mesh.normals.size() == n) {
      std::vector<glm::vec3> normals(n);
      for (std::size_t v = 0; v < n; ++v) {
        const glm::vec3& nv = mesh.normals[v];
        const float len = glm::length(nv);
        normals[v] = finite(nv) && len > 1e-20f ? nv / len : glm::vec3(0.0f, 0.0f, 1.0f);
      }
      attributes["NORMAL"] = b.add_attribute(normals, gl_float, "VEC3");
      const bool normal_mapped =
          mesh.material >= 0 && static_cast<std::size_t>(mesh.material) < model.materials.size() &&
          usable(model.materials[static_cast<std::size_t>(mesh.material)].normal_texture);
      if (normal_mapped && mesh.uvs.size() == n) {
        attributes["TANGENT"] = b.add_attribute(tangents(mesh, normals), gl_float, "VEC4");
      }
    }
    if (mesh.uvs.size() == n) {
      std::vector<glm::vec2> uvs(n);
      for (std::size_t v = 0; v < n; ++v) {
        const glm::vec2& uv = mesh.uvs[v];
        uvs[v] = std::isfinite(uv.x) && std::isfinite(uv.y) ? uv : glm::vec2(0.0f);
      }
      attributes["TEXCOORD_0"] = b.add_attribute(uvs, gl_float, "VEC2");
    }
    if (mesh.colors.size() == n) {
      std::vector<glm::vec4> colors(n);
      for (std::size_t v = 0; v < n; ++v) {
        glm::vec4 c = mesh.colors[v];
        for (int k = 0; k < 4; ++k)
          c[k] = std::isfinite(c[k]) ? std::clamp(c[k], 0.0f, 1.0f) : 1.0f;
        colors[v] = c;
      }
      attributes["COLOR_0"] = b.add_attribute(colors, gl_float, "VEC4");
    }
    if (rigged) {
      if (mesh.joints.size() != n || mesh.weights.size() != n) {
        return label + " has no skin (joints and weights for every vertex) but the model is rigged";
      }
      // Two sets of 4 (JOINTS_0/WEIGHTS_0, JOINTS_1/WEIGHTS_1) where the mesh has 8 influences
      // and some vertex uses more than 4 once cleaned.
      const bool second = mesh.has_second_influences();
      const int count = second ? 8 : 4;
      std::array<std::vector<std::array<std::uint8_t, 4>>, 2> joints8;
      std::array<std::vector<std::array<std::uint16_t, 4>>, 2> joints16;
      std::array<std::vector<std::array<float, 4>>, 2> weights;
      bool uses_second = false;
      for (std::size_t v = 0; v < n; ++v) {
        std::array<std::uint16_t, 8> in_joints{};
        std::array<float, 8> in_weights{};
        for (int k = 0; k < 4; ++k) {
          in_joints[k] = mesh.joints[v][k];
          in_weights[k] = mesh.weights[v][k];
          if (second) {
            in_joints[4 + k] = mesh.joints_1[v][k];
            in_weights[4 + k] = mesh.weights_1[v][k];
          }
        }
        std::array<std::uint16_t, 8> j{};
        std::array<float, 8> w{};
        clean_influences(in_joints, in_weights, count, joint_count, j, w);
        uses_second = uses_second || w[4] > 0.0f;
        for (std::size_t set = 0; set < 2; ++set) {
          const std::size_t o = 4 * set;
          weights[set].push_back({w[o], w[o + 1], w[o + 2], w[o + 3]});
          if (joint_count < 256) {
            joints8[set].push_back(
                {static_cast<std::uint8_t>(j[o]), static_cast<std::uint8_t>(j[o + 1]),
                 static_cast<std::uint8_t>(j[o + 2]), static_cast<std::uint8_t>(j[o + 3])});
          } else {
            joints16[set].push_back({j[o], j[o + 1], j[o + 2], j[o + 3]});
          }
        }
      }
      for (std::size_t set = 0; set < (uses_second ? 2u : 1u); ++set) {
        const std::string suffix = std::to_string(set);
        attributes["JOINTS_" + suffix] =
            joint_count < 256 ? b.add_attribute(joints8[set], gl_unsigned_byte, "VEC4")
                              : b.add_attribute(joints16[set], gl_unsigned_short, "VEC4");
        attributes["WEIGHTS_" + suffix] = b.add_attribute(weights[set], gl_float, "VEC4");
      }
    }
    // Primitive restart values (all ones) are not allowed as indices, hence the strict bounds.
    int index_accessor = -1;
    if (max_index < 255) {
      std::vector<std::uint8_t> idx(mesh.indices.begin(), mesh.indices.end());
      const int view = b.add_view(idx.data(), idx.size(), gl_element_array_buffer);
      index_accessor = b.add_accessor(view, gl_unsigned_byte, idx.size(), "SCALAR");
    } else if (max_index < 65535) {
      std::vector<std::uint16_t> idx(mesh.indices.begin(), mesh.indices.end());
      const int view = b.add_view(idx.data(), idx.size() * 2, gl_element_array_buffer);
      index_accessor = b.add_accessor(view, gl_unsigned_short, idx.size(), "SCALAR");
    } else {
      const int view =
          b.add_view(mesh.indices.data(), mesh.indices.size() * 4, gl_element_array_buffer);
      index_accessor = b.add_accessor(view, gl_unsigned_int, mesh.indices.size(), "SCALAR");
    }
    json primitive = {{"attributes", attributes}, {"indices", index_accessor}, {"mode", 4}};
    if (mesh.material >= 0 && static_cast<std::size_t>(mesh.material) < model.materials.size()) {
      primitive["material"] = mesh.material;
    }
    json gmesh = {{"primitives", json::array({primitive})}};
    if (!mesh.name.empty()) gmesh["name"] = mesh.name;
    json node = {{"mesh", meshes.size()}};
    if (!mesh.name.empty()) node["name"] = mesh.name;
    if (rigged) node["skin"] = skin_index;
    meshes.push_back(std::move(gmesh));
    scene_nodes.push_back(nodes.size());
    nodes.push_back(std::move(node));
  }
  if (meshes.empty()) return "the model has no triangles to write";

  if (rigged) {
    // Joint nodes rest turned along their bones (scene/bone_frames.h); the pose is carried over
    // to those frames so that every joint's posed world transform times its inverse bind matrix
    // is the palette Posable skins with.
    const Pose rest = rest_pose(skeleton);
    const Pose& pose = options.pose ? *options.pose : rest;
    for (std::size_t j = 0; j < joint_count; ++j) {
      if (!finite(pose.local[j].translation)) {
        return "the pose has a non-finite translation at joint " + std::to_string(j);
      }
      const float len = glm::length(pose.local[j].rotation);
      if (!std::isfinite(len) || len < 1e-6f) {
        return "the pose has an invalid rotation at joint " + std::to_string(j);
      }
    }
    Pose unit = pose;
    for (JointTransform& t : unit.local) t.rotation = glm::normalize(t.rotation);
    const std::vector<glm::quat> bones = bone_orientations(skeleton);
    const std::vector<glm::mat4> posed = global_transforms(skeleton, unit);
    std::vector<glm::mat4> frames(joint_count);  // posed world transform of each joint node
    for (std::size_t j = 0; j < joint_count; ++j) frames[j] = posed[j] * glm::mat4_cast(bones[j]);
    const std::size_t first_joint = nodes.size();
    std::vector<json> joint_nodes(joint_count);
    std::vector<std::size_t> roots;
    for (std::size_t j = 0; j < joint_count; ++j) {
      const Joint& joint = skeleton.joints[j];
      json node = {{"name", joint.name.empty() ? "joint_" + std::to_string(j) : joint.name}};
      const glm::mat4 local =
          joint.parent < 0
              ? frames[j]
              : glm::inverse(frames[static_cast<std::size_t>(joint.parent)]) * frames[j];
      const glm::vec3 t(local[3]);
      if (t != glm::vec3(0.0f)) node["translation"] = {t.x, t.y, t.z};
      glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(local)));
      if (q.w < 0.0f) q = -q;
      if (q.w < 1.0f - 1e-7f) node["rotation"] = {q.x, q.y, q.z, q.w};
      if (options.write_handle_extras && std::isfinite(joint.radius)) {
        node["extras"] = {{"posable_radius", joint.radius}};
      }
      joint_nodes[j] = std::move(node);
      if (joint.parent < 0) {
        roots.push_back(j);
      } else {
        joint_nodes[static_cast<std::size_t>(joint.parent)]["children"].push_back(first_joint + j);
      }
    }
    for (json& node : joint_nodes) nodes.push_back(std::move(node));
    std::vector<float> ibm(16 * joint_count, 0.0f);
    json joint_list = json::array();
    for (std::size_t j = 0; j < joint_count; ++j) {
      // The inverse of the joint node's rest frame (its bone turn at its rest position), formed as
      // the inverse of a rigid motion so that its last row is exactly (0, 0, 0, 1), as glTF
      // requires: a general inverse misses by an ulp where multiply-adds are fused (arm64).
      const glm::mat3 unturn = glm::transpose(glm::mat3_cast(bones[j]));
      glm::mat4 inverse_bind(unturn);
      inverse_bind[3] = glm::vec4(-(unturn * skeleton.joints[j].rest_position), 1.0f);
      std::memcpy(ibm.data() + 16 * j, &inverse_bind[0][0], 16 * sizeof(float));
      joint_list.push_back(first_joint + j);
    }
    const int ibm_view = b.add_view(ibm.data(), ibm.size() * sizeof(float), 0);
    json skin = {{"joints", joint_list},
                 {"inverseBindMatrices", b.add_accessor(ibm_view, gl_float, joint_count, "MAT4")}};
    if (roots.size() == 1) {
      skin["skeleton"] = first_joint + roots[0];
      scene_nodes.push_back(first_joint + roots[0]);
    } else {
      // A forest: one extra node gives the joints the common root glTF requires.
      json holder = {{"name", "skeleton"}, {"children", json::array()}};
      for (std::size_t r : roots) holder["children"].push_back(first_joint + r);
      skin["skeleton"] = nodes.size();
      scene_nodes.push_back(nodes.size());
      nodes.push_back(std::move(holder));
    }
    doc["skins"] = json::array({skin});
  }

  doc["scene"] = 0;
  json scene = {{"nodes", scene_nodes}};
  if (!model.name.empty()) scene["name"] = model.name;
  doc["scenes"] = json::array({scene});
  doc["nodes"] = nodes;
  doc["meshes"] = meshes;
  if (!materials.empty()) doc["materials"] = materials;
  if (!textures.empty()) doc["textures"] = textures;
  if (!samplers.empty()) doc["samplers"] = samplers;
  if (!images.empty()) doc["images"] = images;
  if (b.size() > std::numeric_limits<std::uint32_t>::max() - 4096)
    return "the model is too large for GLB";
  glb = b.finish(std::move(doc));
  return {};
}

}  // namespace

Status save_glb(const Model& model, const std::string& path, const ExportOptions& options) {
  std::string error;
  try {
    std::vector<std::uint8_t> glb;
    error = build(model, options, glb);
    if (error.empty()) {
      return write_file_atomic(
          path, std::string_view(reinterpret_cast<const char*>(glb.data()), glb.size()));
    }
  } catch (const std::bad_alloc&) {
    error = "ran out of memory while writing";
  } catch (const std::exception& e) {
    error = std::string("writing failed: ") + e.what();
  }
  return Status::failure(path + ": " + error);
}

}  // namespace posable::scene
