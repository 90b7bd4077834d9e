#include "mesh_pass.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>

#include "gl_object.h"
#include "gpu_model.h"
#include "render_shaders.h"
#include "shader_modes.h"

namespace posable::render::detail {
namespace {

glm::mat3 cofactor(const glm::mat3& m) {
  return {glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1])};
}

ShaderShade shader_shade(ShadeMode mode) {
  switch (mode) {
    case ShadeMode::Segmentation:
      return ShaderShade::Segmentation;
    case ShadeMode::BoneHeat:
      return ShaderShade::BoneHeat;
    case ShadeMode::Lit:
      break;
  }
  return ShaderShade::Lit;
}

}  // namespace

std::string MeshPass::init(const Gl& gl) {
  gl_ = &gl;
  const std::string skinning = shaders::skinning_glsl;
  return program_.link(gl, skinning + shaders::mesh_vert, "mesh.vert", shaders::mesh_frag,
                       "mesh.frag");
}

void MeshPass::draw_meshes(const PassContext& frame, Layer layer, float opacity) {
  const Gl& gl = *gl_;
  const FrameParams& params = frame.params;
  const GpuModel& model = frame.model;
  Program& p = program_;
  gl.UseProgram(p.id());
  model.palette().bind(p, 1, model.joint_count());
  gl.UniformMatrix4fv(p["u_model"], 1, GL_FALSE, glm::value_ptr(params.model_to_world));
  const glm::mat3 normal_model = cofactor(glm::mat3(params.model_to_world));
  gl.UniformMatrix3fv(p["u_normal_model"], 1, GL_FALSE, glm::value_ptr(normal_model));
  gl.UniformMatrix4fv(p["u_view_proj"], 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  const ShaderShade shade =
      layer == Layer::DepthOnly ? ShaderShade::DepthOnly : shader_shade(params.shade);
  gl.Uniform1i(p["u_shade"], static_cast<int>(shade));
  gl.Uniform1i(p["u_heat_joint"], params.heat_joint);
  const float dlen = glm::length(params.light.direction);
  const glm::vec3 dir = dlen > 0.0f ? params.light.direction / dlen : glm::vec3(0, 1, 0);
  gl.Uniform3fv(p["u_light_dir"], 1, glm::value_ptr(dir));
  const glm::vec3 light = params.light.color * params.light.intensity;
  gl.Uniform3fv(p["u_light_color"], 1, glm::value_ptr(light));
  gl.Uniform1f(p["u_ambient"], std::clamp(params.light.ambient, 0.0f, 1.0f));
  gl.Uniform1f(p["u_opacity"], opacity);
  gl.Uniform1f(p["u_lighten"], params.pose_mode && layer != Layer::DepthOnly
                                   ? std::clamp(params.pose_mode_lighten, 0.0f, 1.0f)
                                   : 0.0f);
  gl.Uniform1i(p["u_base_texture"], 0);
  const ShaderSkin skin = params.skinning == scene::SkinningMethod::Linear
                              ? ShaderSkin::Linear
                              : ShaderSkin::DualQuaternion;
  for (const GpuMesh& m : model.meshes()) {
    const scene::Material* material = model.material(m);
    const bool blend = material != nullptr && material->alpha_mode == scene::AlphaMode::Blend;
    // Blended materials are drawn after the others and stay out of the depth pre-pass.
    if (blend != (layer == Layer::Blended)) continue;
    const glm::vec4 base = material != nullptr ? material->base_color : glm::vec4(0.8f);
    gl.Uniform4fv(p["u_base_color"], 1, glm::value_ptr(base));
    const GLuint texture = model.base_color_texture(material);
    gl.Uniform1i(p["u_has_texture"], texture != 0 ? 1 : 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    const bool mask = material != nullptr && material->alpha_mode == scene::AlphaMode::Mask;
    gl.Uniform1f(p["u_alpha_cutoff"], mask ? material->alpha_cutoff : -1.0f);
    gl.Uniform1i(p["u_skin_mode"], static_cast<int>(m.skinned ? skin : ShaderSkin::None));
    gl.BindVertexArray(m.vao.id());
    gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, buffer_offset(0));
    ++frame.stats.draw_calls;
    frame.stats.triangles += m.index_count / 3;
  }
}

void MeshPass::draw(const PassContext& frame) {
  if (!frame.params.draw_model) return;
  const Gl& gl = *gl_;
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  const FrameParams& params = frame.params;
  if (params.pose_mode) {
    // Depth pre-pass: only the nearest surface survives, so the see-through model shows no
    // sorting artefacts from its own overlapping layers.
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_meshes(frame, Layer::DepthOnly, 1.0f);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    const float opacity = std::clamp(params.pose_mode_opacity, 0.0f, 1.0f);
    draw_meshes(frame, Layer::Opaque, opacity);
    draw_meshes(frame, Layer::Blended, opacity);
    gl.Disable(GL_BLEND);
  } else {
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    draw_meshes(frame, Layer::Opaque, 1.0f);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    draw_meshes(frame, Layer::Blended, 1.0f);
    gl.Disable(GL_BLEND);
  }
  gl.DepthMask(GL_TRUE);
}

}  // namespace posable::render::detail
