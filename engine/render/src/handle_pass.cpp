#include "handle_pass.h"

#include <camera/camera.h>
#include <scene/handle_size.h>

#include <algorithm>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>

#include "gpu_model.h"
#include "render_shaders.h"
#include "shader_modes.h"

namespace posable::render::detail {
namespace {

// Most of the on-screen gap to the nearest other handle that the on-screen minimum radius takes.
constexpr float handle_gap_share = 0.35f;

}  // namespace

std::string HandlePass::init(const Gl& gl) {
  gl_ = &gl;
  if (std::string e = program_.link(gl, shaders::handle_vert, "handle.vert", shaders::handle_frag,
                                    "handle.frag");
      !e.empty()) {
    return e;
  }
  init_batch(spheres_);
  init_batch(links_);
  return {};
}

void HandlePass::init_batch(QuadBatch& q) {
  const Gl& gl = *gl_;
  q.vao = GlVertexArray(gl);
  q.vertex_buffer = GlBuffer(gl);
  q.index_buffer = GlBuffer(gl);
  gl.BindVertexArray(q.vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, q.vertex_buffer.id());
  for (GLuint a = 0; a < 3; ++a) {
    gl.EnableVertexAttribArray(a);
    gl.VertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           buffer_offset(a * sizeof(glm::vec4)));
  }
  gl.EnableVertexAttribArray(3);
  gl.VertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         buffer_offset(offsetof(Vertex, corner)));
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, q.index_buffer.id());
  gl.BindVertexArray(0);
}

void HandlePass::draw_batch(QuadBatch& q, DrawStats& stats) {
  const std::size_t quads = q.vertices.size() / 4;
  if (quads == 0) return;
  const Gl& gl = *gl_;
  gl.BindVertexArray(q.vao.id());
  if (quads > q.quad_capacity) {
    q.quad_capacity = std::max<std::size_t>(quads, 2 * q.quad_capacity);
    std::vector<std::uint32_t> indices;
    indices.reserve(q.quad_capacity * 6);
    for (std::uint32_t k = 0; k < q.quad_capacity; ++k) {
      indices.insert(indices.end(), {4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 2, 4 * k + 1, 4 * k + 3});
    }
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                  GL_STATIC_DRAW);
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, q.vertex_buffer.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(q.vertices.size() * sizeof(Vertex)),
                q.vertices.data(), GL_STREAM_DRAW);
  gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(quads * 6), GL_UNSIGNED_INT, buffer_offset(0));
  ++stats.draw_calls;
}

void HandlePass::spheres(const PassContext& frame, std::vector<glm::vec4>& out) const {
  out.clear();
  const FrameParams& params = frame.params;
  const camera::Camera& cam = params.camera;
  // View pixels per metre at unit depth: the one on-screen size that picking uses too.
  const float pixels_per_metre = camera::projected_size(cam, 1.0f, 1.0f);
  const float min_px = params.handle_min_radius_mm * cam.pixels_per_mm;
  const glm::mat4 view = camera::view_matrix(cam);
  const float scale = uniform_scale(params.model_to_world);
  const std::vector<float> radii = scene::handle_radii(frame.model.skeleton());
  const std::vector<glm::vec3>& positions = frame.model.joint_positions();
  const std::size_t count = std::min(radii.size(), positions.size());
  // Where each handle is on screen (view pixels at unit depth, times the depth's inverse).
  std::vector<glm::vec3> at(count);  // x, y on screen; depth
  for (std::size_t j = 0; j < count; ++j) {
    const glm::vec3 c = glm::vec3(params.model_to_world * glm::vec4(positions[j], 1.0f));
    const glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
    at[j] = {v.x, v.y, -v.z};
    out.emplace_back(c, radii[j] * scale);
  }
  if (!(pixels_per_metre > 0.0f)) return;
  for (std::size_t j = 0; j < count; ++j) {
    const float depth = at[j].z;
    if (!(depth > 0.0f)) continue;
    // The minimum keeps a far handle in sight, but where the model is small on screen it would
    // merge the handles into one blob over it: it gives way to a share of the gap to the
    // nearest other handle on screen (picking keeps its own, larger target).
    float px = min_px;
    const glm::vec2 p = glm::vec2(at[j]) * (pixels_per_metre / depth);
    for (std::size_t k = 0; k < count; ++k) {
      if (k == j || !(at[k].z > 0.0f)) continue;
      const glm::vec2 q = glm::vec2(at[k]) * (pixels_per_metre / at[k].z);
      px = std::min(px, handle_gap_share * glm::length(p - q));
    }
    out[j].w = std::max(out[j].w, px * depth / pixels_per_metre);
  }
}

void HandlePass::draw(const PassContext& frame) {
  const FrameParams& params = frame.params;
  if (!params.draw_handles) return;
  spheres(frame, sphere_data_);
  if (sphere_data_.empty()) return;
  const std::vector<scene::Joint>& joints = frame.model.skeleton().joints;
  const glm::vec4 root_color(1.0f, 0.82f, 0.1f, 1.0f);
  const glm::vec4 joint_color(0.9f, 0.13f, 0.1f, 1.0f);
  const glm::vec4 selected_color(0.25f, 0.85f, 1.0f, 1.0f);
  const glm::vec4 link_color(0.92f, 0.92f, 0.92f, 1.0f);
  const glm::vec2 sphere_corners[4] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  const glm::vec2 link_corners[4] = {{-1, 0}, {1, 0}, {-1, 1}, {1, 1}};
  spheres_.vertices.clear();
  links_.vertices.clear();
  for (std::size_t j = 0; j < sphere_data_.size(); ++j) {
    const int parent = joints[j].parent;
    glm::vec4 color = parent < 0 ? root_color : joint_color;
    glm::vec4 s = sphere_data_[j];
    if (static_cast<int>(j) == params.selected_handle) {
      color = selected_color;
      s.w *= 1.15f;
    }
    for (const glm::vec2& c : sphere_corners)
      spheres_.vertices.push_back({s, glm::vec4(0.0f), color, c});
    if (parent >= 0 && parent < static_cast<int>(sphere_data_.size())) {
      const glm::vec4& ps = sphere_data_[static_cast<std::size_t>(parent)];
      const float half_width = 0.2f * std::min(ps.w, sphere_data_[j].w);
      for (const glm::vec2& c : link_corners) {
        links_.vertices.push_back({glm::vec4(glm::vec3(ps), half_width),
                                   glm::vec4(glm::vec3(sphere_data_[j]), 1.0f), link_color, c});
      }
    }
  }
  const Gl& gl = *gl_;
  // Handles show through the model: they get a depth buffer of their own.
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Disable(GL_BLEND);
  Program& p = program_;
  gl.UseProgram(p.id());
  gl.UniformMatrix4fv(p["u_view_proj"], 1, GL_FALSE, glm::value_ptr(frame.view_proj));
  const glm::vec3 eye(params.camera.camera_to_world[3]);
  const glm::vec3 up(params.camera.camera_to_world[1]);
  gl.Uniform3fv(p["u_eye"], 1, glm::value_ptr(eye));
  gl.Uniform3fv(p["u_camera_up"], 1, glm::value_ptr(up));
  gl.Uniform1i(p["u_handle_kind"], static_cast<int>(ShaderHandle::Link));
  draw_batch(links_, frame.stats);
  gl.Uniform1i(p["u_handle_kind"], static_cast<int>(ShaderHandle::Sphere));
  draw_batch(spheres_, frame.stats);
  frame.stats.handles = static_cast<int>(sphere_data_.size());
}

}  // namespace posable::render::detail
