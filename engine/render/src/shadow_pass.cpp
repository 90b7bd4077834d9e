#include "shadow_pass.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "gpu_model.h"
#include "render_shaders.h"

namespace posable::render::detail {
std::string ShadowPass::init(const Gl& gl) {
  gl_ = &gl;
  if (std::string e = darken_program_.link(gl, shaders::fullscreen_vert, "fullscreen.vert",
                                           shaders::darken_frag, "darken.frag");
      !e.empty()) {
    return e;
  }
  if (std::string e = blob_program_.link(gl, shaders::shadow_vert, "shadow.vert",
                                         shaders::shadow_frag, "shadow.frag");
      !e.empty()) {
    return e;
  }
  empty_vao_ = GlVertexArray(gl);
  blob_vao_ = GlVertexArray(gl);
  blob_buffer_ = GlBuffer(gl);
  gl.BindVertexArray(blob_vao_.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, blob_buffer_.id());
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(Blob), buffer_offset(0));
  gl.VertexAttribDivisor(0, 1);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(Blob),
                         buffer_offset(offsetof(Blob, strength)));
  gl.VertexAttribDivisor(1, 1);
  gl.BindVertexArray(0);
  return {};
}

void ShadowPass::draw(const PassContext& frame) {
  const FrameParams& params = frame.params;
  const GpuModel& model = frame.model;
  if (!params.plane) return;
  const GroundPlane& plane = *params.plane;
  const float nlen = glm::length(plane.normal);
  if (nlen <= 0.0f || params.shadow_strength <= 0.0f || model.meshes().empty()) return;
  const glm::vec3 n = plane.normal / nlen;
  const float scale = uniform_scale(params.model_to_world);
  const auto& [bounds_min, bounds_max] = model.bounds();
  const float size = std::max(glm::length(bounds_max - bounds_min) * scale, 1e-6f);
  blobs_.clear();
  auto add_blob = [&](const glm::vec3& c, float radius) {
    const float h = glm::dot(c - plane.point, n);
    if (h < -radius) return;
    const float height = std::max(h, 0.0f);
    const glm::vec3 foot = c - h * n;
    const float strength = params.shadow_strength * std::exp(-height / (0.6f * size));
    blobs_.push_back({glm::vec4(foot, radius * 1.4f + 0.3f * height), strength});
  };
  const std::vector<scene::Joint>& joints = model.skeleton().joints;
  const std::vector<glm::vec3>& positions = model.joint_positions();
  if (joints.empty()) {
    const glm::vec3 c = 0.5f * (bounds_min + bounds_max);
    add_blob(glm::vec3(params.model_to_world * glm::vec4(c, 1.0f)), 0.35f * size);
  } else {
    for (std::size_t j = 0; j < joints.size() && j < positions.size(); ++j) {
      const float r = joints[j].radius > 0.0f ? joints[j].radius * scale : 0.08f * size;
      add_blob(glm::vec3(params.model_to_world * glm::vec4(positions[j], 1.0f)), r);
    }
  }
  if (blobs_.empty()) return;
  const glm::vec3 helper = std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(helper, n));
  const glm::vec3 v = glm::cross(n, u);

  const Gl& gl = *gl_;
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_MAX);
  gl.BlendFunc(GL_ONE, GL_ONE);
  Program& p = blob_program_;
  gl.UseProgram(p.id());
  gl.UniformMatrix4fv(p["u_view_proj"], 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  gl.Uniform3fv(p["u_plane_u"], 1, glm::value_ptr(u));
  gl.Uniform3fv(p["u_plane_v"], 1, glm::value_ptr(v));
  gl.Uniform3fv(p["u_plane_normal"], 1, glm::value_ptr(n));
  gl.BindVertexArray(blob_vao_.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, blob_buffer_.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(blobs_.size() * sizeof(Blob)),
                blobs_.data(), GL_STREAM_DRAW);
  gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(blobs_.size()));
  gl.BlendEquation(GL_FUNC_ADD);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl.BlendFunc(GL_ZERO, GL_ONE_MINUS_DST_ALPHA);
  gl.UseProgram(darken_program_.id());
  gl.BindVertexArray(empty_vao_.id());
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  gl.Disable(GL_BLEND);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  frame.stats.draw_calls += 2;
}

}  // namespace posable::render::detail
