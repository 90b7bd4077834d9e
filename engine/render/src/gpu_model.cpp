#include "gpu_model.h"

#include <scene/pose.h>

#include <cstddef>
#include <cstdint>

namespace posable::render::detail {
namespace {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec4 color;
  glm::u16vec4 joints;
  glm::vec4 weights;
  glm::u16vec4 joints_1;  // the second set of 4 influences, zero weights where there is none
  glm::vec4 weights_1;
};

std::string check(const scene::Model& model, int max_joints) {
  const std::size_t joint_count = model.skeleton.joints.size();
  if (static_cast<int>(joint_count) > max_joints) {
    return "model '" + model.name + "' has " + std::to_string(joint_count) +
           " joints; this GPU's palette holds at most " + std::to_string(max_joints);
  }
  for (const scene::Mesh& mesh : model.meshes) {
    const std::size_t n = mesh.positions.size();
    for (std::uint32_t i : mesh.indices) {
      if (i >= n) {
        return "mesh '" + mesh.name + "' of model '" + model.name + "' has index " +
               std::to_string(i) + " past its " + std::to_string(n) + " vertices";
      }
    }
    if (!mesh.skinned()) continue;
    const bool second = mesh.has_second_influences();
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 8; ++k) {
        if (k >= 4 && !second) break;
        const float w = k < 4 ? mesh.weights[v][k] : mesh.weights_1[v][k - 4];
        const std::uint16_t j = k < 4 ? mesh.joints[v][k] : mesh.joints_1[v][k - 4];
        if (w != 0.0f && j >= joint_count) {
          return "mesh '" + mesh.name + "' vertex " + std::to_string(v) + " uses joint " +
                 std::to_string(j) + " but the skeleton has " + std::to_string(joint_count);
        }
      }
    }
  }
  return {};
}

scene::Sampler sampler_of(const scene::Model& model, const scene::Texture& t) {
  if (t.sampler >= 0 && t.sampler < static_cast<int>(model.samplers.size())) {
    return model.samplers[static_cast<std::size_t>(t.sampler)];
  }
  return {};
}

GlTexture upload_texture(const Gl& gl, const scene::Image& image, const scene::Sampler& sampler) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    return {};
  }
  GlTexture texture(gl);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, texture.id());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                image.rgba.data());
  const int min_filter = sampler.min_filter > 0 ? sampler.min_filter : GL_LINEAR_MIPMAP_LINEAR;
  const int mag_filter = sampler.mag_filter > 0 ? sampler.mag_filter : GL_LINEAR;
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, sampler.wrap_s);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sampler.wrap_t);
  if (min_filter != GL_LINEAR && min_filter != GL_NEAREST) gl.GenerateMipmap(GL_TEXTURE_2D);
  return texture;
}

GpuMesh upload_mesh(const Gl& gl, const scene::Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  const std::vector<glm::vec3> computed =
      mesh.normals.size() == n ? std::vector<glm::vec3>() : mesh.area_weighted_normals();
  const std::vector<glm::vec3>& normals = mesh.normals.size() == n ? mesh.normals : computed;
  GpuMesh g;
  g.skinned = mesh.joints.size() == n && mesh.weights.size() == n;
  const bool second = g.skinned && mesh.has_second_influences();
  std::vector<Vertex> vertices(n);
  for (std::size_t v = 0; v < n; ++v) {
    Vertex& out = vertices[v];
    out.position = mesh.positions[v];
    out.normal = normals[v];
    out.uv = mesh.uvs.size() == n ? mesh.uvs[v] : glm::vec2(0.0f);
    out.color = mesh.colors.size() == n ? mesh.colors[v] : glm::vec4(1.0f);
    out.joints = g.skinned ? mesh.joints[v] : glm::u16vec4(0);
    out.weights = g.skinned ? mesh.weights[v] : glm::vec4(0.0f);
    out.joints_1 = second ? mesh.joints_1[v] : glm::u16vec4(0);
    out.weights_1 = second ? mesh.weights_1[v] : glm::vec4(0.0f);
  }
  g.vao = GlVertexArray(gl);
  g.vbo = GlBuffer(gl);
  g.ibo = GlBuffer(gl);
  gl.BindVertexArray(g.vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(Vertex)), vertices.data(),
                GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, normal)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, uv)));
  gl.EnableVertexAttribArray(3);
  gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, color)));
  gl.EnableVertexAttribArray(4);
  gl.VertexAttribIPointer(4, 4, GL_UNSIGNED_SHORT, sizeof(Vertex),
                          buffer_offset(offsetof(Vertex, joints)));
  gl.EnableVertexAttribArray(5);
  gl.VertexAttribPointer(5, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, weights)));
  gl.EnableVertexAttribArray(6);
  gl.VertexAttribIPointer(6, 4, GL_UNSIGNED_SHORT, sizeof(Vertex),
                          buffer_offset(offsetof(Vertex, joints_1)));
  gl.EnableVertexAttribArray(7);
  gl.VertexAttribPointer(7, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, weights_1)));
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo.id());
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                mesh.indices.data(), GL_STATIC_DRAW);
  gl.BindVertexArray(0);
  g.index_count = static_cast<GLsizei>(mesh.indices.size());
  g.vertex_count = static_cast<GLsizei>(n);
  g.material = mesh.material;
  return g;
}

}  // namespace

void GpuModel::init(const Gl& gl) {
  gl_ = &gl;
  palette_.init(gl);
  palette_.resize(1);
}

bool GpuModel::TextureSource::same_as(const TextureSource& other) const {
  return !rgba.empty() && rgba.same_as(other.rgba) && width == other.width &&
         height == other.height && sampler.mag_filter == other.sampler.mag_filter &&
         sampler.min_filter == other.sampler.min_filter && sampler.wrap_s == other.sampler.wrap_s &&
         sampler.wrap_t == other.sampler.wrap_t;
}

std::string GpuModel::upload(const scene::Model& model, int max_joints) {
  if (std::string e = check(model, max_joints); !e.empty()) return e;
  const Gl& gl = *gl_;
  meshes_.clear();
  materials_ = model.materials;
  skeleton_ = model.skeleton;
  std::vector<GlTexture> kept = std::move(textures_);
  std::vector<TextureSource> kept_sources = std::move(texture_sources_);
  textures_.clear();
  texture_sources_.clear();
  upload_stats_ = {};
  for (const scene::Texture& t : model.textures) {
    TextureSource source;
    source.sampler = sampler_of(model, t);
    const bool has_image = t.image >= 0 && t.image < static_cast<int>(model.images.size());
    if (has_image) {
      const scene::Image& image = model.images[static_cast<std::size_t>(t.image)];
      source.rgba = image.rgba;
      source.width = image.width;
      source.height = image.height;
    }
    std::size_t k = 0;
    while (k < kept.size() && !(kept[k].id() != 0 && source.same_as(kept_sources[k]))) ++k;
    if (k < kept.size()) {
      textures_.push_back(std::move(kept[k]));
      ++upload_stats_.textures_kept;
    } else {
      textures_.push_back(
          has_image
              ? upload_texture(gl, model.images[static_cast<std::size_t>(t.image)], source.sampler)
              : GlTexture());
      if (textures_.back().id() != 0) ++upload_stats_.textures_sent;
    }
    texture_sources_.push_back(std::move(source));
  }
  for (const scene::Mesh& mesh : model.meshes) {
    if (mesh.positions.empty() || mesh.indices.empty()) continue;
    meshes_.push_back(upload_mesh(gl, mesh));
  }
  if (!meshes_.empty()) {
    bounds_ = model.bounds();
  } else {
    // Nothing to draw but the handles: their spheres bound the model (for framing and shadows).
    bounds_ = {glm::vec3(0.0f), glm::vec3(0.0f)};
    for (const scene::Joint& j : skeleton_.joints) {
      bounds_.first = glm::min(bounds_.first, j.rest_position - j.radius);
      bounds_.second = glm::max(bounds_.second, j.rest_position + j.radius);
    }
  }
  palette_.resize(joint_count());
  write_palette(scene::skinning_palette(skeleton_, scene::rest_pose(skeleton_)));
  return {};
}

std::string GpuModel::set_palette(const std::vector<glm::mat4>& palette) {
  if (palette.size() != skeleton_.joints.size()) {
    return "palette has " + std::to_string(palette.size()) + " matrices but the skeleton has " +
           std::to_string(skeleton_.joints.size()) + " joints";
  }
  write_palette(palette);
  return {};
}

void GpuModel::write_palette(const std::vector<glm::mat4>& palette) {
  palette_.write(palette);
  joint_positions_.resize(palette.size());
  for (std::size_t j = 0; j < palette.size(); ++j) {
    joint_positions_[j] =
        glm::vec3(palette[j] * glm::vec4(skeleton_.joints[j].rest_position, 1.0f));
  }
}

const scene::Material* GpuModel::material(const GpuMesh& mesh) const {
  return mesh.material >= 0 && mesh.material < static_cast<int>(materials_.size())
             ? &materials_[static_cast<std::size_t>(mesh.material)]
             : nullptr;
}

GLuint GpuModel::base_color_texture(const scene::Material* material) const {
  if (material == nullptr || material->base_color_texture.texture < 0 ||
      material->base_color_texture.texture >= static_cast<int>(textures_.size())) {
    return 0;
  }
  return textures_[static_cast<std::size_t>(material->base_color_texture.texture)].id();
}

}  // namespace posable::render::detail
