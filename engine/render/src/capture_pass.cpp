#include "capture_pass.h"

#include "gpu_model.h"
#include "render_shaders.h"
#include "shader_modes.h"

namespace posable::render::detail {

std::string CapturePass::init(const Gl& gl) {
  gl_ = &gl;
  const std::string skinning = shaders::skinning_glsl;
  if (std::string e =
          program_.link(gl, skinning + shaders::capture_vert, "capture.vert", shaders::capture_frag,
                        "capture.frag", {"tf_position", "tf_normal"});
      !e.empty()) {
    return e;
  }
  buffer_ = GlBuffer(gl);
  return {};
}

std::string CapturePass::read(const GpuModel& model, const GpuMesh& m, scene::SkinningMethod method,
                              scene::SkinnedVertices& out) {
  const Gl& gl = *gl_;
  const auto bytes = static_cast<GLsizeiptr>(m.vertex_count) * 6 * sizeof(float);
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer_.id());
  gl.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
  Program& p = program_;
  gl.UseProgram(p.id());
  model.palette().bind(p, 1, model.joint_count());
  const ShaderSkin mode = !m.skinned                                ? ShaderSkin::None
                          : method == scene::SkinningMethod::Linear ? ShaderSkin::Linear
                                                                    : ShaderSkin::DualQuaternion;
  gl.Uniform1i(p["u_skin_mode"], static_cast<int>(mode));
  gl.BindVertexArray(m.vao.id());
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer_.id());
  gl.Enable(GL_RASTERIZER_DISCARD);
  gl.BeginTransformFeedback(GL_POINTS);
  gl.DrawArrays(GL_POINTS, 0, m.vertex_count);
  gl.EndTransformFeedback();
  gl.Disable(GL_RASTERIZER_DISCARD);
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer_.id());
  const void* mapped = gl.MapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, GL_MAP_READ_BIT);
  if (mapped == nullptr) {
    gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
    return "cannot map the transform feedback buffer: " + take_error(gl, "reading skinning back");
  }
  const auto* data = static_cast<const float*>(mapped);
  out.positions.resize(static_cast<std::size_t>(m.vertex_count));
  out.normals.resize(static_cast<std::size_t>(m.vertex_count));
  for (std::size_t v = 0; v < out.positions.size(); ++v) {
    out.positions[v] = glm::vec3(data[6 * v], data[6 * v + 1], data[6 * v + 2]);
    out.normals[v] = glm::vec3(data[6 * v + 3], data[6 * v + 4], data[6 * v + 5]);
  }
  gl.UnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  return {};
}

}  // namespace posable::render::detail
