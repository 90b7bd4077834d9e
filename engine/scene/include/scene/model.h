#pragma once
// A static or rigged model as plain data: what import produces, what rigging adds a skin to, what
// the renderer draws and what export writes. Positions are in the model's own coordinates with
// every glTF node transform already applied, so one model has one coordinate frame.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include <scene/shared_bytes.h>

namespace posable::scene {

/// An image used by a texture. `encoded` keeps the file bytes (PNG or JPEG) so export writes them
/// unchanged; `rgba` is the decoded RGBA8 image, row 0 at the top (empty where the model was read
/// with its images kept encoded). Copies of a model share both (scene/shared_bytes.h).
struct Image {
  std::string name;
  std::string mime_type;  // "image/png" or "image/jpeg"
  SharedBytes encoded;
  int width = 0;
  int height = 0;
  SharedBytes rgba;
};

/// glTF sampler values (GL enums); -1 where the file left them unset.
struct Sampler {
  int mag_filter = -1;
  int min_filter = -1;
  int wrap_s = 10497;  // GL_REPEAT
  int wrap_t = 10497;
};

struct Texture {
  int image = -1;
  int sampler = -1;
};

struct TextureRef {
  int texture = -1;  // index into Model::textures, -1 when absent
  int uv_set = 0;
  float scale = 1.0f;  // normal scale or occlusion strength where it applies
};

enum class AlphaMode { Opaque, Mask, Blend };

/// A glTF metallic-roughness material; other formats fill what they have.
struct Material {
  std::string name;
  glm::vec4 base_color{1.0f};
  TextureRef base_color_texture;
  float metallic = 1.0f;
  float roughness = 1.0f;
  TextureRef metallic_roughness_texture;
  TextureRef normal_texture;
  TextureRef occlusion_texture;
  TextureRef emissive_texture;
  glm::vec3 emissive{0.0f};
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
};

/// One triangle list with one material. Attribute arrays are either empty or as long as
/// `positions`. `joints`/`weights` are the skin: 4 influences per vertex, indices into
/// Model::skeleton.joints, weights summing to 1; `joints_1`/`weights_1` (glTF's JOINTS_1 and
/// WEIGHTS_1), when not empty, 4 more per vertex, and then the 8 together sum to 1.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> colors;
  std::vector<std::uint32_t> indices;  // 3 per triangle
  int material = -1;
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<glm::u16vec4> joints_1;
  std::vector<glm::vec4> weights_1;

  /// Whether the mesh has a skin (joints and weights for every vertex), and a second set of 4.
  [[nodiscard]] bool skinned() const {
    return !positions.empty() && joints.size() == positions.size() &&
           weights.size() == positions.size();
  }
  [[nodiscard]] bool has_second_influences() const {
    return skinned() && joints_1.size() == positions.size() && weights_1.size() == positions.size();
  }

  /// Unit vertex normals from the triangles, each the area-weighted sum of its faces' normals
  /// (+Y where a vertex touches no triangle of nonzero area); for a mesh that came without
  /// `normals`. Triangles with an index out of range are skipped.
  [[nodiscard]] std::vector<glm::vec3> area_weighted_normals() const;
};

/// A joint of the rig. Rest frames are translations only: joint i rests at `rest_position` (model
/// coordinates) with no rotation, so its inverse bind matrix is a translation by -rest_position.
struct Joint {
  std::string name;
  int parent = -1;  // -1 for a root; parents come before their children
  glm::vec3 rest_position{0.0f};
  float radius = 0.0f;  // the sphere-mesh sphere, in model units, for drawing handles
};

struct Skeleton {
  std::vector<Joint> joints;
  [[nodiscard]] bool empty() const { return joints.empty(); }
};

struct Model {
  std::string name;
  std::string source_path;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Sampler> samplers;
  std::vector<Image> images;
  Skeleton skeleton;  // empty until rigged; every mesh then has joints and weights

  [[nodiscard]] std::size_t vertex_count() const;
  [[nodiscard]] std::size_t triangle_count() const;
  /// Bounding box (min, max) of every mesh's positions; both zero for a model without vertices.
  [[nodiscard]] std::pair<glm::vec3, glm::vec3> bounds() const;
};

}  // namespace posable::scene
