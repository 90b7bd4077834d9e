#include <render/renderer.h>
#include <scene/pose.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "gl.h"
#include "render_shaders.h"
#include "ui_pass.h"

namespace posable::render {

using detail::Gl;

namespace {

constexpr int kPaletteTexels = 5;  // per joint: 3 matrix rows, rotation quaternion, dual part

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec4 color;
  glm::u16vec4 joints;
  glm::vec4 weights;
};

const void* offset_of(std::size_t bytes) {
  return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(bytes));
}

// A linked program with its uniform locations looked up once per name.
struct Program {
  GLuint id = 0;
  std::vector<std::pair<const char*, GLint>> uniforms;
  const Gl* gl = nullptr;

  GLint operator[](const char* name) {
    for (const auto& [key, location] : uniforms) {
      if (key == name || std::strcmp(key, name) == 0) return location;
    }
    const GLint location = gl->GetUniformLocation(id, name);
    uniforms.emplace_back(name, location);
    return location;
  }
};

struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei index_count = 0;
  GLsizei vertex_count = 0;
  int material = -1;
  bool skinned = false;
};

// Area-weighted vertex normals for meshes that come without them.
std::vector<glm::vec3> compute_normals(const scene::Mesh& mesh) {
  std::vector<glm::vec3> normals(mesh.positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t];
    const std::uint32_t b = mesh.indices[t + 1];
    const std::uint32_t c = mesh.indices[t + 2];
    if (a >= normals.size() || b >= normals.size() || c >= normals.size()) continue;
    const glm::vec3 n =
        glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    normals[a] += n;
    normals[b] += n;
    normals[c] += n;
  }
  for (glm::vec3& n : normals) {
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

glm::mat3 cofactor(const glm::mat3& m) {
  return {glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1])};
}

// One corner of a handle's screen-facing quad; four per sphere or link. Built on the CPU each
// frame and drawn in one non-instanced call per kind (instancing of tiny meshes is slow on
// software rasterisers, and a quad per handle is all a ray-traced sphere needs).
struct HandleVertex {
  glm::vec4 a;  // sphere: centre, radius; link: start, half width
  glm::vec4 b;  // link: end
  glm::vec4 color;
  glm::vec2 corner;  // (-1..1, -1..1) for spheres; (-1..1 across, 0..1 along) for links
};

struct BlobInstance {
  glm::vec4 blob;
  float strength;
};

// A dynamic vertex buffer of quads with a shared index buffer.
struct QuadBatch {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  std::size_t quad_capacity = 0;
  std::vector<HandleVertex> vertices;
};

}  // namespace

struct Renderer::Impl {
  Gl gl;
  int max_texture_size = 2048;
  std::string error_where;

  Program mesh_program;
  Program capture_program;
  Program background_program;
  Program ui_program;
  detail::UiPass ui_pass;
  Program darken_program;
  Program shadow_program;
  Program handle_program;

  std::vector<GpuMesh> meshes;
  std::vector<GLuint> textures;  // per scene::Texture, 0 where unusable
  std::vector<scene::Material> materials;
  scene::Skeleton skeleton;
  glm::vec3 bounds_min{0.0f};
  glm::vec3 bounds_max{0.0f};

  GLuint palette_texture = 0;
  int palette_capacity = 0;
  std::vector<float> palette_staging;
  std::vector<glm::vec3> joint_positions;  // model space, current pose

  GLuint empty_vao = 0;  // for attribute-less full-view quads
  QuadBatch sphere_batch;
  QuadBatch link_batch;
  GLuint shadow_vao = 0;
  GLuint shadow_instances = 0;
  std::vector<BlobInstance> blob_data;

  GLuint background_texture = 0;
  GLuint background_pbo = 0;
  int background_width = 0;
  int background_height = 0;
  int background_channels = 0;

  GLuint fbo = 0;
  GLuint fbo_color = 0;
  GLuint fbo_depth = 0;
  glm::ivec2 fbo_size{0};

  GLuint capture_buffer = 0;
  DrawStats stats;

  ~Impl() { release(); }

  void release_model() {
    for (GpuMesh& m : meshes) {
      gl.DeleteVertexArrays(1, &m.vao);
      gl.DeleteBuffers(1, &m.vbo);
      gl.DeleteBuffers(1, &m.ibo);
    }
    meshes.clear();
    for (GLuint t : textures) {
      if (t != 0) gl.DeleteTextures(1, &t);
    }
    textures.clear();
  }

  void release() {
    if (gl.DeleteProgram == nullptr) return;
    release_model();
    ui_pass.release();
    for (Program* p : {&mesh_program, &capture_program, &background_program, &darken_program,
                       &shadow_program, &handle_program, &ui_program}) {
      if (p->id != 0) gl.DeleteProgram(p->id);
      p->id = 0;
    }
    for (QuadBatch* q : {&sphere_batch, &link_batch}) {
      gl.DeleteVertexArrays(1, &q->vao);
      gl.DeleteBuffers(1, &q->vbo);
      gl.DeleteBuffers(1, &q->ibo);
    }
    const GLuint vaos[] = {empty_vao, shadow_vao};
    gl.DeleteVertexArrays(2, vaos);
    const GLuint buffers[] = {shadow_instances, background_pbo, capture_buffer};
    gl.DeleteBuffers(3, buffers);
    const GLuint texs[] = {palette_texture, background_texture};
    gl.DeleteTextures(2, texs);
    if (fbo != 0) gl.DeleteFramebuffers(1, &fbo);
    const GLuint rbs[] = {fbo_color, fbo_depth};
    gl.DeleteRenderbuffers(2, rbs);
  }

  std::string compile(GLenum stage, const std::string& source, const char* name, GLuint& out) {
    const std::string prologue = gl.gles ? "#version 300 es\nprecision highp float;\n"
                                           "precision highp int;\nprecision highp sampler2D;\n"
                                         : "#version 330 core\n";
    const std::string text = prologue + source;
    const char* ptr = text.c_str();
    out = gl.CreateShader(stage);
    gl.ShaderSource(out, 1, &ptr, nullptr);
    gl.CompileShader(out);
    GLint ok = 0;
    gl.GetShaderiv(out, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return {};
    char log[2048] = {};
    gl.GetShaderInfoLog(out, sizeof(log), nullptr, log);
    gl.DeleteShader(out);
    out = 0;
    return std::string("shader ") + name + " does not compile: " + log;
  }

  std::string link(Program& program, const std::string& vert, const char* vert_name,
                   const std::string& frag, const char* frag_name,
                   const std::vector<const char*>& feedback = {}) {
    GLuint vs = 0;
    GLuint fs = 0;
    if (std::string e = compile(GL_VERTEX_SHADER, vert, vert_name, vs); !e.empty()) return e;
    if (std::string e = compile(GL_FRAGMENT_SHADER, frag, frag_name, fs); !e.empty()) {
      gl.DeleteShader(vs);
      return e;
    }
    program.gl = &gl;
    program.id = gl.CreateProgram();
    gl.AttachShader(program.id, vs);
    gl.AttachShader(program.id, fs);
    if (!feedback.empty()) {
      gl.TransformFeedbackVaryings(program.id, static_cast<GLsizei>(feedback.size()),
                                   feedback.data(), GL_INTERLEAVED_ATTRIBS);
    }
    gl.LinkProgram(program.id);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(program.id, GL_LINK_STATUS, &ok);
    if (ok == GL_TRUE) return {};
    char log[2048] = {};
    gl.GetProgramInfoLog(program.id, sizeof(log), nullptr, log);
    return std::string("program ") + vert_name + " + " + frag_name + " does not link: " + log;
  }

  std::string init() {
    const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    int major = 0;
    int minor = 0;
    const char* digits = version;
    while (*digits != '\0' && (*digits < '0' || *digits > '9')) ++digits;
    if (std::sscanf(digits, "%d.%d", &major, &minor) != 2) {
      return std::string("cannot read the GL version from \"") + version + "\"";
    }
    const int v = major * 10 + minor;
    if ((gl.gles && v < 30) || (!gl.gles && v < 33)) {
      return std::string("GL context too old (need GLES 3.0 or GL 3.3 core): ") + version;
    }
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_size);

    const std::string skinning = shaders::skinning_glsl;
    std::string e;
    if (e = link(mesh_program, skinning + shaders::mesh_vert, "mesh.vert", shaders::mesh_frag,
                 "mesh.frag");
        !e.empty()) {
      return e;
    }
    if (e = link(capture_program, skinning + shaders::capture_vert, "capture.vert",
                 shaders::capture_frag, "capture.frag", {"tf_position", "tf_normal"});
        !e.empty()) {
      return e;
    }
    if (e = link(background_program, shaders::fullscreen_vert, "fullscreen.vert",
                 shaders::background_frag, "background.frag");
        !e.empty()) {
      return e;
    }
    if (e = link(darken_program, shaders::fullscreen_vert, "fullscreen.vert", shaders::darken_frag,
                 "darken.frag");
        !e.empty()) {
      return e;
    }
    if (e = link(shadow_program, shaders::shadow_vert, "shadow.vert", shaders::shadow_frag,
                 "shadow.frag");
        !e.empty()) {
      return e;
    }
    if (e = link(handle_program, shaders::handle_vert, "handle.vert", shaders::handle_frag,
                 "handle.frag");
        !e.empty()) {
      return e;
    }
    if (e = link(ui_program, shaders::ui_vert, "ui.vert", shaders::ui_frag, "ui.frag");
        !e.empty()) {
      return e;
    }
    ui_pass.init(gl, ui_program.id);

    gl.GenVertexArrays(1, &empty_vao);
    make_batch(sphere_batch);
    make_batch(link_batch);

    gl.GenVertexArrays(1, &shadow_vao);
    gl.GenBuffers(1, &shadow_instances);
    gl.BindVertexArray(shadow_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, shadow_instances);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(BlobInstance), offset_of(0));
    gl.VertexAttribDivisor(0, 1);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(BlobInstance),
                           offset_of(offsetof(BlobInstance, strength)));
    gl.VertexAttribDivisor(1, 1);
    gl.BindVertexArray(0);

    gl.GenTextures(1, &palette_texture);
    gl.GenTextures(1, &background_texture);
    gl.GenBuffers(1, &background_pbo);
    gl.GenBuffers(1, &capture_buffer);
    resize_palette(1);
    return take_error("creating the renderer");
  }

  void make_batch(QuadBatch& q) {
    gl.GenVertexArrays(1, &q.vao);
    gl.GenBuffers(1, &q.vbo);
    gl.GenBuffers(1, &q.ibo);
    gl.BindVertexArray(q.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, q.vbo);
    for (GLuint a = 0; a < 3; ++a) {
      gl.EnableVertexAttribArray(a);
      gl.VertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, sizeof(HandleVertex),
                             offset_of(a * sizeof(glm::vec4)));
    }
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(HandleVertex),
                           offset_of(offsetof(HandleVertex, corner)));
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, q.ibo);
    gl.BindVertexArray(0);
  }

  // Uploads the batch's quads (growing the shared index list when needed) and draws them.
  void draw_batch(QuadBatch& q) {
    const std::size_t quads = q.vertices.size() / 4;
    if (quads == 0) return;
    gl.BindVertexArray(q.vao);
    if (quads > q.quad_capacity) {
      q.quad_capacity = std::max<std::size_t>(quads, 2 * q.quad_capacity);
      std::vector<std::uint32_t> indices;
      indices.reserve(q.quad_capacity * 6);
      for (std::uint32_t k = 0; k < q.quad_capacity; ++k) {
        indices.insert(indices.end(),
                       {4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 2, 4 * k + 1, 4 * k + 3});
      }
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                    GL_STATIC_DRAW);
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, q.vbo);
    gl.BufferData(GL_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(q.vertices.size() * sizeof(HandleVertex)),
                  q.vertices.data(), GL_STREAM_DRAW);
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(quads * 6), GL_UNSIGNED_INT, offset_of(0));
    ++stats.draw_calls;
  }

  std::string take_error(const std::string& where) {
    const GLenum first = gl.GetError();
    if (first == GL_NO_ERROR) return {};
    for (int i = 0; i < 32 && gl.GetError() != GL_NO_ERROR; ++i) {
    }
    return std::string(detail::gl_error_name(first)) + " while " + where;
  }

  void resize_palette(int joints) {
    palette_capacity = std::max(joints, 1);
    palette_staging.assign(static_cast<std::size_t>(palette_capacity) * kPaletteTexels * 4, 0.0f);
    gl.BindTexture(GL_TEXTURE_2D, palette_texture);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kPaletteTexels, palette_capacity, 0, GL_RGBA,
                  GL_FLOAT, palette_staging.data());
  }

  void write_palette(const std::vector<glm::mat4>& palette) {
    joint_positions.resize(palette.size());
    for (std::size_t j = 0; j < palette.size(); ++j) {
      const glm::mat4& m = palette[j];
      float* texel = palette_staging.data() + j * kPaletteTexels * 4;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) texel[r * 4 + c] = m[c][r];
      }
      const scene::DualQuaternion q = scene::to_dual_quaternion(m);
      const float dq[8] = {q.real.x, q.real.y, q.real.z, q.real.w,
                           q.dual.x, q.dual.y, q.dual.z, q.dual.w};
      std::memcpy(texel + 12, dq, sizeof(dq));
      joint_positions[j] = glm::vec3(m * glm::vec4(skeleton.joints[j].rest_position, 1.0f));
    }
    gl.BindTexture(GL_TEXTURE_2D, palette_texture);
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kPaletteTexels,
                     std::max(static_cast<int>(palette.size()), 1), GL_RGBA, GL_FLOAT,
                     palette_staging.data());
  }

  void bind_palette(Program& program, int texture_unit) {
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + texture_unit));
    gl.BindTexture(GL_TEXTURE_2D, palette_texture);
    gl.Uniform1i(program["u_palette"], texture_unit);
    gl.Uniform1i(program["u_joint_count"], static_cast<GLint>(skeleton.joints.size()));
  }

  void upload_background(const ImageView& image) {
    const GLenum format = image.channels == 3 ? GL_RGB : GL_RGBA;
    const GLenum internal = image.channels == 3 ? GL_RGB8 : GL_RGBA8;
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, background_texture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (image.width != background_width || image.height != background_height ||
        image.channels != background_channels) {
      gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), image.width, image.height, 0,
                    format, GL_UNSIGNED_BYTE, nullptr);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      background_width = image.width;
      background_height = image.height;
      background_channels = image.channels;
    }
    // Through a pixel-unpack buffer whose storage is orphaned every frame: the copy into the
    // buffer returns at once and the texture update is queued, so the frame never waits for the
    // GPU to finish with the previous image.
    const int row = image.width * image.channels;
    const int stride = image.stride_bytes > 0 ? image.stride_bytes : row;
    const auto bytes = static_cast<GLsizeiptr>(stride) * (image.height - 1) + row;
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, background_pbo);
    gl.BufferData(GL_PIXEL_UNPACK_BUFFER, bytes, nullptr, GL_STREAM_DRAW);
    gl.BufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, bytes, image.pixels);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, stride / image.channels);
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, format, GL_UNSIGNED_BYTE,
                     nullptr);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  }

  void draw_background(const FrameParams& params) {
    const ImageView& image = *params.background;
    if (image.pixels == nullptr || image.width <= 0 || image.height <= 0 ||
        (image.channels != 3 && image.channels != 4) ||
        (image.stride_bytes != 0 && (image.stride_bytes < image.width * image.channels ||
                                     image.stride_bytes % image.channels != 0))) {
      return;  // not an image this path can show; the clear colour stays
    }
    upload_background(image);
    // The view corners (edges of the corner pixels) mapped back into the image give the texture
    // coordinates; the mapping is affine, so interpolating them across the quad is exact.
    camera::Intrinsics k = params.camera.intrinsics;
    k.width = image.width;
    k.height = image.height;
    const glm::mat3 view_to_image = camera::view_to_image(k, params.camera.display);
    const auto vw = static_cast<float>(params.camera.display.view_size.x);
    const auto vh = static_cast<float>(params.camera.display.view_size.y);
    const glm::vec2 corners[4] = {
        {-0.5f, vh - 0.5f}, {vw - 0.5f, vh - 0.5f}, {-0.5f, -0.5f}, {vw - 0.5f, -0.5f}};
    glm::vec2 uv[4];
    for (int i = 0; i < 4; ++i) {
      const glm::vec3 p = view_to_image * glm::vec3(corners[i], 1.0f);
      uv[i] = (glm::vec2(p) + 0.5f) /
              glm::vec2(static_cast<float>(image.width), static_cast<float>(image.height));
    }
    Program& p = background_program;
    gl.UseProgram(p.id);
    gl.Uniform2fv(p["u_corner_uv"], 4, glm::value_ptr(uv[0]));
    gl.Uniform1i(p["u_image"], 0);
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    ++stats.draw_calls;
  }

  float model_scale(const glm::mat4& m) const {
    return std::cbrt(std::abs(glm::determinant(glm::mat3(m))));
  }

  // Handle sphere centres (world) and radii (world), with the on-screen minimum.
  void handle_geometry(const FrameParams& params, std::vector<glm::vec4>& out) const {
    out.clear();
    const camera::Camera& cam = params.camera;
    // View pixels per metre at unit depth: the one on-screen size that picking uses too.
    const float pixels_per_metre = camera::projected_size(cam, 1.0f, 1.0f);
    const float min_px = params.handle_min_radius_mm * cam.pixels_per_mm;
    const glm::mat4 view = camera::view_matrix(cam);
    const float scale = model_scale(params.model_to_world);
    for (std::size_t j = 0; j < skeleton.joints.size() && j < joint_positions.size(); ++j) {
      const glm::vec3 c = glm::vec3(params.model_to_world * glm::vec4(joint_positions[j], 1.0f));
      const float depth = -(view * glm::vec4(c, 1.0f)).z;
      float r = skeleton.joints[j].radius * scale * params.handle_shrink;
      if (depth > 0.0f && pixels_per_metre > 0.0f) {
        r = std::max(r, min_px * depth / pixels_per_metre);
      }
      out.emplace_back(c, r);
    }
  }

  void draw_shadow(const FrameParams& params, const glm::mat4& view_proj) {
    const GroundPlane& plane = *params.plane;
    const float nlen = glm::length(plane.normal);
    if (nlen <= 0.0f || params.shadow_strength <= 0.0f || meshes.empty()) return;
    const glm::vec3 n = plane.normal / nlen;
    const float scale = model_scale(params.model_to_world);
    const float size = std::max(glm::length(bounds_max - bounds_min) * scale, 1e-6f);
    blob_data.clear();
    auto add_blob = [&](const glm::vec3& c, float radius) {
      const float h = glm::dot(c - plane.point, n);
      if (h < -radius) return;
      const float height = std::max(h, 0.0f);
      const glm::vec3 foot = c - h * n;
      const float strength = params.shadow_strength * std::exp(-height / (0.6f * size));
      blob_data.push_back({glm::vec4(foot, radius * 1.4f + 0.3f * height), strength});
    };
    if (skeleton.joints.empty()) {
      const glm::vec3 c = 0.5f * (bounds_min + bounds_max);
      add_blob(glm::vec3(params.model_to_world * glm::vec4(c, 1.0f)), 0.35f * size);
    } else {
      for (std::size_t j = 0; j < skeleton.joints.size() && j < joint_positions.size(); ++j) {
        const float r =
            skeleton.joints[j].radius > 0.0f ? skeleton.joints[j].radius * scale : 0.08f * size;
        add_blob(glm::vec3(params.model_to_world * glm::vec4(joint_positions[j], 1.0f)), r);
      }
    }
    if (blob_data.empty()) return;
    const glm::vec3 helper = std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 u = glm::normalize(glm::cross(helper, n));
    const glm::vec3 v = glm::cross(n, u);

    // The view's alpha channel collects the shadow mask (MAX of the blobs), then one full-view
    // pass scales the colour by (1 - mask), then alpha goes back to opaque.
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_MAX);
    gl.BlendFunc(GL_ONE, GL_ONE);
    Program& p = shadow_program;
    gl.UseProgram(p.id);
    gl.UniformMatrix4fv(p["u_view_proj"], 1, GL_FALSE, glm::value_ptr(view_proj));
    gl.Uniform3fv(p["u_plane_u"], 1, glm::value_ptr(u));
    gl.Uniform3fv(p["u_plane_v"], 1, glm::value_ptr(v));
    gl.Uniform3fv(p["u_plane_normal"], 1, glm::value_ptr(n));
    gl.BindVertexArray(shadow_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, shadow_instances);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(blob_data.size() * sizeof(BlobInstance)),
                  blob_data.data(), GL_STREAM_DRAW);
    gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(blob_data.size()));
    gl.BlendEquation(GL_FUNC_ADD);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    gl.BlendFunc(GL_ZERO, GL_ONE_MINUS_DST_ALPHA);
    gl.UseProgram(darken_program.id);
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    stats.draw_calls += 2;
  }

  void draw_meshes(const FrameParams& params, const glm::mat4& view_proj, bool depth_only,
                   float opacity, bool blended_materials) {
    Program& p = mesh_program;
    gl.UseProgram(p.id);
    bind_palette(p, 1);
    gl.UniformMatrix4fv(p["u_model"], 1, GL_FALSE, glm::value_ptr(params.model_to_world));
    const glm::mat3 normal_model = cofactor(glm::mat3(params.model_to_world));
    gl.UniformMatrix3fv(p["u_normal_model"], 1, GL_FALSE, glm::value_ptr(normal_model));
    gl.UniformMatrix4fv(p["u_view_proj"], 1, GL_FALSE, glm::value_ptr(view_proj));
    const int shade = depth_only ? 3 : static_cast<int>(params.shade);
    gl.Uniform1i(p["u_shade"], shade);
    gl.Uniform1i(p["u_heat_joint"], params.heat_joint);
    const float dlen = glm::length(params.light.direction);
    const glm::vec3 dir = dlen > 0.0f ? params.light.direction / dlen : glm::vec3(0, 1, 0);
    gl.Uniform3fv(p["u_light_dir"], 1, glm::value_ptr(dir));
    const glm::vec3 light = params.light.color * params.light.intensity;
    gl.Uniform3fv(p["u_light_color"], 1, glm::value_ptr(light));
    gl.Uniform1f(p["u_ambient"], std::clamp(params.light.ambient, 0.0f, 1.0f));
    gl.Uniform1f(p["u_opacity"], opacity);
    gl.Uniform1i(p["u_base_texture"], 0);
    const int skin_mode = params.skinning == scene::SkinningMethod::Linear ? 1 : 2;
    for (const GpuMesh& m : meshes) {
      const scene::Material* material =
          m.material >= 0 && m.material < static_cast<int>(materials.size())
              ? &materials[static_cast<std::size_t>(m.material)]
              : nullptr;
      const bool blend = material != nullptr && material->alpha_mode == scene::AlphaMode::Blend;
      if (!depth_only && blend != blended_materials) continue;
      if (depth_only && blend) continue;
      const glm::vec4 base = material != nullptr ? material->base_color : glm::vec4(0.8f);
      gl.Uniform4fv(p["u_base_color"], 1, glm::value_ptr(base));
      GLuint texture = 0;
      if (material != nullptr && material->base_color_texture.texture >= 0 &&
          material->base_color_texture.texture < static_cast<int>(textures.size())) {
        texture = textures[static_cast<std::size_t>(material->base_color_texture.texture)];
      }
      gl.Uniform1i(p["u_has_texture"], texture != 0 ? 1 : 0);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, texture);
      const bool mask = material != nullptr && material->alpha_mode == scene::AlphaMode::Mask;
      gl.Uniform1f(p["u_alpha_cutoff"], mask ? material->alpha_cutoff : -1.0f);
      gl.Uniform1i(p["u_skin_mode"], m.skinned ? skin_mode : 0);
      gl.BindVertexArray(m.vao);
      gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, offset_of(0));
      ++stats.draw_calls;
      stats.triangles += m.index_count / 3;
    }
  }

  void draw_model(const FrameParams& params, const glm::mat4& view_proj) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    if (params.pose_mode) {
      // Depth pre-pass: only the nearest surface survives, so the see-through model shows no
      // sorting artefacts from its own overlapping layers.
      gl.DepthMask(GL_TRUE);
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      draw_meshes(params, view_proj, true, 1.0f, false);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      gl.DepthMask(GL_FALSE);
      gl.Enable(GL_BLEND);
      gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      draw_meshes(params, view_proj, false, std::clamp(params.pose_mode_opacity, 0.0f, 1.0f),
                  false);
      draw_meshes(params, view_proj, false, std::clamp(params.pose_mode_opacity, 0.0f, 1.0f), true);
      gl.Disable(GL_BLEND);
    } else {
      gl.DepthMask(GL_TRUE);
      gl.Disable(GL_BLEND);
      draw_meshes(params, view_proj, false, 1.0f, false);
      gl.DepthMask(GL_FALSE);
      gl.Enable(GL_BLEND);
      gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      draw_meshes(params, view_proj, false, 1.0f, true);
      gl.Disable(GL_BLEND);
    }
    gl.DepthMask(GL_TRUE);
  }

  void draw_handles(const FrameParams& params, const glm::mat4& view_proj) {
    std::vector<glm::vec4> spheres;
    handle_geometry(params, spheres);
    if (spheres.empty()) return;
    const glm::vec4 root_color(1.0f, 0.82f, 0.1f, 1.0f);
    const glm::vec4 joint_color(0.9f, 0.13f, 0.1f, 1.0f);
    const glm::vec4 selected_color(0.25f, 0.85f, 1.0f, 1.0f);
    const glm::vec4 link_color(0.92f, 0.92f, 0.92f, 1.0f);
    const glm::vec2 sphere_corners[4] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
    const glm::vec2 link_corners[4] = {{-1, 0}, {1, 0}, {-1, 1}, {1, 1}};
    sphere_batch.vertices.clear();
    link_batch.vertices.clear();
    for (std::size_t j = 0; j < spheres.size(); ++j) {
      const int parent = skeleton.joints[j].parent;
      glm::vec4 color = parent < 0 ? root_color : joint_color;
      glm::vec4 s = spheres[j];
      if (static_cast<int>(j) == params.selected_handle) {
        color = selected_color;
        s.w *= 1.15f;
      }
      for (const glm::vec2& c : sphere_corners) {
        sphere_batch.vertices.push_back({s, glm::vec4(0.0f), color, c});
      }
      if (parent >= 0 && parent < static_cast<int>(spheres.size())) {
        const glm::vec4& ps = spheres[static_cast<std::size_t>(parent)];
        const float half_width = 0.2f * std::min(ps.w, spheres[j].w);
        for (const glm::vec2& c : link_corners) {
          link_batch.vertices.push_back({glm::vec4(glm::vec3(ps), half_width),
                                         glm::vec4(glm::vec3(spheres[j]), 1.0f), link_color, c});
        }
      }
    }
    // Handles show through the model: they get a depth buffer of their own.
    gl.DepthMask(GL_TRUE);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.Disable(GL_BLEND);
    Program& p = handle_program;
    gl.UseProgram(p.id);
    gl.UniformMatrix4fv(p["u_view_proj"], 1, GL_FALSE, glm::value_ptr(view_proj));
    const glm::vec3 eye(params.camera.camera_to_world[3]);
    const glm::vec3 up(params.camera.camera_to_world[1]);
    gl.Uniform3fv(p["u_eye"], 1, glm::value_ptr(eye));
    gl.Uniform3fv(p["u_camera_up"], 1, glm::value_ptr(up));
    gl.Uniform1i(p["u_link"], 1);
    draw_batch(link_batch);
    gl.Uniform1i(p["u_link"], 0);
    draw_batch(sphere_batch);
    stats.handles = static_cast<int>(spheres.size());
  }

  // Binds the internal offscreen framebuffer (RGBA8 + depth/stencil), resized to `size`.
  std::string bind_target(glm::ivec2 size) {
    if (fbo == 0) {
      gl.GenFramebuffers(1, &fbo);
      gl.GenRenderbuffers(1, &fbo_color);
      gl.GenRenderbuffers(1, &fbo_depth);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (fbo_size != size) {
      gl.BindRenderbuffer(GL_RENDERBUFFER, fbo_color);
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
      gl.BindRenderbuffer(GL_RENDERBUFFER, fbo_depth);
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.x, size.y);
      gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fbo_color);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 fbo_depth);
      fbo_size = size;
    }
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return "the offscreen framebuffer is incomplete";
    }
    return {};
  }

  void draw(const FrameParams& params) {
    stats = DrawStats{};
    const glm::ivec2 size = params.camera.display.view_size;
    if (size.x <= 0 || size.y <= 0 || params.camera.intrinsics.width <= 0 ||
        params.camera.intrinsics.height <= 0) {
      return;
    }
    gl.Viewport(0, 0, size.x, size.y);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.ClearColor(params.clear_color.x, params.clear_color.y, params.clear_color.z, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (params.background) draw_background(params);
    const glm::mat4 view_proj =
        camera::projection_matrix(params.camera) * camera::view_matrix(params.camera);
    if (params.plane) draw_shadow(params, view_proj);
    if (params.draw_model) draw_model(params, view_proj);
    if (params.draw_handles) draw_handles(params, view_proj);
    if (params.ui != nullptr) stats.draw_calls += ui_pass.draw(*params.ui, size);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

std::unique_ptr<Renderer> Renderer::create(GetProcAddress get_proc, std::string& error) {
  std::unique_ptr<Renderer> r(new Renderer());
  error = r->impl_->gl.load(get_proc);
  if (error.empty()) error = r->impl_->init();
  if (!error.empty()) return nullptr;
  return r;
}

std::string Renderer::upload(const scene::Model& model) {
  Impl& s = *impl_;
  Gl& gl = s.gl;
  const std::size_t joint_count = model.skeleton.joints.size();
  if (static_cast<int>(joint_count) > s.max_texture_size) {
    return "model '" + model.name + "' has " + std::to_string(joint_count) +
           " joints; this GPU's palette holds at most " + std::to_string(s.max_texture_size);
  }
  for (const scene::Mesh& mesh : model.meshes) {
    const std::size_t n = mesh.positions.size();
    for (std::uint32_t i : mesh.indices) {
      if (i >= n) {
        return "mesh '" + mesh.name + "' of model '" + model.name + "' has index " +
               std::to_string(i) + " past its " + std::to_string(n) + " vertices";
      }
    }
    const bool skinned = mesh.joints.size() == n && mesh.weights.size() == n && n > 0;
    if (!skinned) continue;
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 4; ++k) {
        if (mesh.weights[v][k] != 0.0f && mesh.joints[v][k] >= joint_count) {
          return "mesh '" + mesh.name + "' vertex " + std::to_string(v) + " uses joint " +
                 std::to_string(mesh.joints[v][k]) + " but the skeleton has " +
                 std::to_string(joint_count);
        }
      }
    }
  }

  s.release_model();
  s.materials = model.materials;
  s.skeleton = model.skeleton;
  s.bounds_min = glm::vec3(std::numeric_limits<float>::max());
  s.bounds_max = glm::vec3(-std::numeric_limits<float>::max());

  for (const scene::Texture& t : model.textures) {
    GLuint id = 0;
    const bool valid_image = t.image >= 0 && t.image < static_cast<int>(model.images.size());
    if (valid_image) {
      const scene::Image& image = model.images[static_cast<std::size_t>(t.image)];
      if (image.width > 0 && image.height > 0 &&
          image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4) {
        gl.GenTextures(1, &id);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, id);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                      GL_UNSIGNED_BYTE, image.rgba.data());
        scene::Sampler sampler;
        if (t.sampler >= 0 && t.sampler < static_cast<int>(model.samplers.size())) {
          sampler = model.samplers[static_cast<std::size_t>(t.sampler)];
        }
        const int min_filter =
            sampler.min_filter > 0 ? sampler.min_filter : GL_LINEAR_MIPMAP_LINEAR;
        const int mag_filter = sampler.mag_filter > 0 ? sampler.mag_filter : GL_LINEAR;
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, sampler.wrap_s);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sampler.wrap_t);
        if (min_filter != GL_LINEAR && min_filter != GL_NEAREST) {
          gl.GenerateMipmap(GL_TEXTURE_2D);
        }
      }
    }
    s.textures.push_back(id);
  }

  for (const scene::Mesh& mesh : model.meshes) {
    const std::size_t n = mesh.positions.size();
    if (n == 0 || mesh.indices.empty()) continue;
    const std::vector<glm::vec3> computed =
        mesh.normals.size() == n ? std::vector<glm::vec3>() : compute_normals(mesh);
    const std::vector<glm::vec3>& normals = mesh.normals.size() == n ? mesh.normals : computed;
    GpuMesh g;
    g.skinned = mesh.joints.size() == n && mesh.weights.size() == n;
    std::vector<Vertex> vertices(n);
    for (std::size_t v = 0; v < n; ++v) {
      Vertex& out = vertices[v];
      out.position = mesh.positions[v];
      out.normal = normals[v];
      out.uv = mesh.uvs.size() == n ? mesh.uvs[v] : glm::vec2(0.0f);
      out.color = mesh.colors.size() == n ? mesh.colors[v] : glm::vec4(1.0f);
      out.joints = g.skinned ? mesh.joints[v] : glm::u16vec4(0);
      out.weights = g.skinned ? mesh.weights[v] : glm::vec4(0.0f);
      s.bounds_min = glm::min(s.bounds_min, out.position);
      s.bounds_max = glm::max(s.bounds_max, out.position);
    }
    gl.GenVertexArrays(1, &g.vao);
    gl.GenBuffers(1, &g.vbo);
    gl.GenBuffers(1, &g.ibo);
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(Vertex)), vertices.data(),
                  GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           offset_of(offsetof(Vertex, position)));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           offset_of(offsetof(Vertex, normal)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           offset_of(offsetof(Vertex, uv)));
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           offset_of(offsetof(Vertex, color)));
    gl.EnableVertexAttribArray(4);
    gl.VertexAttribIPointer(4, 4, GL_UNSIGNED_SHORT, sizeof(Vertex),
                            offset_of(offsetof(Vertex, joints)));
    gl.EnableVertexAttribArray(5);
    gl.VertexAttribPointer(5, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           offset_of(offsetof(Vertex, weights)));
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                  mesh.indices.data(), GL_STATIC_DRAW);
    gl.BindVertexArray(0);
    g.index_count = static_cast<GLsizei>(mesh.indices.size());
    g.vertex_count = static_cast<GLsizei>(n);
    g.material = mesh.material;
    s.meshes.push_back(g);
  }
  if (s.meshes.empty()) {
    s.bounds_min = glm::vec3(0.0f);
    s.bounds_max = glm::vec3(0.0f);
    for (const scene::Joint& j : s.skeleton.joints) {
      s.bounds_min = glm::min(s.bounds_min, j.rest_position - j.radius);
      s.bounds_max = glm::max(s.bounds_max, j.rest_position + j.radius);
    }
  }
  s.resize_palette(static_cast<int>(joint_count));
  s.write_palette(scene::skinning_palette(s.skeleton, scene::rest_pose(s.skeleton)));
  return s.take_error("uploading model '" + model.name + "'");
}

std::string Renderer::set_palette(const std::vector<glm::mat4>& palette) {
  if (palette.size() != impl_->skeleton.joints.size()) {
    return "palette has " + std::to_string(palette.size()) + " matrices but the skeleton has " +
           std::to_string(impl_->skeleton.joints.size()) + " joints";
  }
  impl_->write_palette(palette);
  return {};
}

void Renderer::draw(const FrameParams& params) { impl_->draw(params); }

std::string Renderer::read_skinned(int mesh, scene::SkinningMethod method,
                                   scene::SkinnedVertices& out) {
  Impl& s = *impl_;
  Gl& gl = s.gl;
  if (mesh < 0 || mesh >= static_cast<int>(s.meshes.size())) {
    return "no uploaded mesh " + std::to_string(mesh);
  }
  const GpuMesh& m = s.meshes[static_cast<std::size_t>(mesh)];
  const auto bytes = static_cast<GLsizeiptr>(m.vertex_count) * 6 * sizeof(float);
  // A context without a default framebuffer (surfaceless) refuses draws on framebuffer 0 even
  // with rasterisation off, so the capture runs with the offscreen target bound.
  GLint previous = 0;
  gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  if (std::string e = s.bind_target(s.fbo_size.x > 0 ? s.fbo_size : glm::ivec2(1)); !e.empty()) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    return e;
  }
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, s.capture_buffer);
  gl.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
  Program& p = s.capture_program;
  gl.UseProgram(p.id);
  s.bind_palette(p, 1);
  const int mode = !m.skinned ? 0 : method == scene::SkinningMethod::Linear ? 1 : 2;
  gl.Uniform1i(p["u_skin_mode"], mode);
  gl.BindVertexArray(m.vao);
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, s.capture_buffer);
  gl.Enable(GL_RASTERIZER_DISCARD);
  gl.BeginTransformFeedback(GL_POINTS);
  gl.DrawArrays(GL_POINTS, 0, m.vertex_count);
  gl.EndTransformFeedback();
  gl.Disable(GL_RASTERIZER_DISCARD);
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, s.capture_buffer);
  const void* mapped = gl.MapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, GL_MAP_READ_BIT);
  if (mapped == nullptr) {
    gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    return "cannot map the transform feedback buffer: " + s.take_error("reading skinning back");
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
  gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  return s.take_error("reading skinning back");
}

std::string Renderer::bind_offscreen(glm::ivec2 size) {
  Impl& s = *impl_;
  if (size.x <= 0 || size.y <= 0 || size.x > s.max_texture_size || size.y > s.max_texture_size) {
    return "cannot render a " + std::to_string(size.x) + "x" + std::to_string(size.y) +
           " image (this GPU allows up to " + std::to_string(s.max_texture_size) + ")";
  }
  return s.bind_target(size);
}

std::string Renderer::read_offscreen(std::vector<std::uint8_t>& rgba) {
  Impl& s = *impl_;
  Gl& gl = s.gl;
  const auto w = static_cast<std::size_t>(s.fbo_size.x);
  const auto h = static_cast<std::size_t>(s.fbo_size.y);
  if (w == 0 || h == 0) return "no offscreen framebuffer to read";
  std::vector<std::uint8_t> bottom_up(w * h * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, s.fbo_size.x, s.fbo_size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  rgba.resize(w * h * 4);
  for (std::size_t y = 0; y < h; ++y) {
    std::memcpy(rgba.data() + y * w * 4, bottom_up.data() + (h - 1 - y) * w * 4, w * 4);
  }
  return s.take_error("reading the offscreen image");
}

void Renderer::finish() { impl_->gl.Finish(); }

std::string Renderer::draw_to_image(const FrameParams& params, std::vector<std::uint8_t>& rgba) {
  Gl& gl = impl_->gl;
  GLint previous = 0;
  gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  std::string e = bind_offscreen(params.camera.display.view_size);
  if (e.empty()) {
    impl_->draw(params);
    e = read_offscreen(rgba);
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  return e.empty() ? impl_->take_error("drawing to an image") : e;
}

std::uint32_t Renderer::create_ui_texture(const std::uint8_t* rgba, int width, int height,
                                         std::string& error) {
  return impl_->ui_pass.create_texture(rgba, width, height, impl_->max_texture_size, error);
}

void Renderer::abandon() {
  impl_->ui_pass.abandon();
  impl_->gl = Gl{};  // release() does nothing without entry points
}

std::string Renderer::take_gl_error() { return impl_->take_error("rendering"); }
bool Renderer::is_gles() const { return impl_->gl.gles; }
int Renderer::max_joints() const { return impl_->max_texture_size; }
const DrawStats& Renderer::last_stats() const { return impl_->stats; }
std::pair<glm::vec3, glm::vec3> Renderer::model_bounds() const {
  return {impl_->bounds_min, impl_->bounds_max};
}

}  // namespace posable::render
