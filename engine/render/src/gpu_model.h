#pragma once
// The uploaded model: one vertex array per mesh (position, normal, uv, colour, 4 joints, 4
// weights, 4 more joints and weights at attribute locations 0-7, as mesh.vert and capture.vert
// read them; the second set is zero weights on a mesh with 4 influences), the textures,
// materials and skeleton, the joint palette and the joints' posed positions. The passes draw from
// it; only the renderer changes it. Private to posable::render; GL thread only.
//
// A re-rig replaces the model with a copy that shares its images (scene/shared_bytes.h): an upload
// keeps the textures it made of the very same pixels and sampler, rather than sending megabytes
// of texture and building their mipmaps again for each handle count.

#include <render/renderer.h>
#include <scene/model.h>

#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gl_object.h"
#include "joint_palette.h"

namespace posable::render::detail {

struct GpuMesh {
  GlVertexArray vao;
  GlBuffer vbo;
  GlBuffer ibo;
  GLsizei index_count = 0;
  GLsizei vertex_count = 0;
  int material = -1;
  bool skinned = false;
};

class GpuModel {
 public:
  void init(const Gl& gl);

  /// Checks that the GPU can hold `model` (at most `max_joints` joints, indices and joint ids in
  /// range) and returns an error naming the problem with nothing changed; otherwise replaces the
  /// uploaded model with it, posed at rest.
  std::string upload(const scene::Model& model, int max_joints);

  /// One matrix per joint; returns an error (nothing changed) when the count does not match.
  std::string set_palette(const std::vector<glm::mat4>& palette);

  [[nodiscard]] const std::vector<GpuMesh>& meshes() const { return meshes_; }
  [[nodiscard]] const scene::Skeleton& skeleton() const { return skeleton_; }
  [[nodiscard]] int joint_count() const { return static_cast<int>(skeleton_.joints.size()); }
  /// The material of a mesh, or null when it names none.
  [[nodiscard]] const scene::Material* material(const GpuMesh& mesh) const;
  /// The texture a material's base colour reads, or 0 for none (or one that could not be made).
  [[nodiscard]] GLuint base_color_texture(const scene::Material* material) const;
  /// Joint positions in the current pose, model space.
  [[nodiscard]] const std::vector<glm::vec3>& joint_positions() const { return joint_positions_; }
  /// Bounding box at rest, model space: Model::bounds(), or the joints' spheres for a model
  /// without drawable meshes.
  [[nodiscard]] const std::pair<glm::vec3, glm::vec3>& bounds() const { return bounds_; }
  [[nodiscard]] const JointPalette& palette() const { return palette_; }
  [[nodiscard]] const UploadStats& upload_stats() const { return upload_stats_; }

 private:
  void write_palette(const std::vector<glm::mat4>& palette);

  // What a texture was made of: the pixels (shared with the model) and the sampler's values.
  struct TextureSource {
    scene::SharedBytes rgba;
    int width = 0;
    int height = 0;
    scene::Sampler sampler;
    [[nodiscard]] bool same_as(const TextureSource& other) const;
  };

  const Gl* gl_ = nullptr;
  std::vector<GpuMesh> meshes_;
  std::vector<GlTexture> textures_;             // per scene::Texture; empty where unusable
  std::vector<TextureSource> texture_sources_;  // of each of textures_
  UploadStats upload_stats_;
  std::vector<scene::Material> materials_;
  scene::Skeleton skeleton_;
  std::pair<glm::vec3, glm::vec3> bounds_{glm::vec3(0.0f), glm::vec3(0.0f)};
  JointPalette palette_;
  std::vector<glm::vec3> joint_positions_;
};

}  // namespace posable::render::detail
