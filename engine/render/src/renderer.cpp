// The conductor: loads GL, owns the uploaded model and one object per pass, and runs the passes of
// a frame in order. What each pass draws, and the GL objects it needs, live in its own file.

#include <render/renderer.h>

#include <cstdio>

#include "background_pass.h"
#include "capture_pass.h"
#include "gl.h"
#include "gpu_model.h"
#include "handle_pass.h"
#include "mesh_pass.h"
#include "render_target.h"
#include "shadow_pass.h"
#include "ui_pass.h"

namespace posable::render {

using detail::Gl;

// Members are destroyed in reverse order: the passes and the model delete their GL objects
// while the entry points in `gl` are still there.
struct Renderer::Impl {
  Gl gl;
  int max_texture_size = 2048;
  detail::GpuModel model;
  detail::RenderTarget target;
  detail::BackgroundPass background;
  detail::ShadowPass shadow;
  detail::MeshPass mesh;
  detail::HandlePass handles;
  detail::CapturePass capture;
  detail::UiPass ui;
  DrawStats stats;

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
    if (std::string e = mesh.init(gl); !e.empty()) return e;
    if (std::string e = capture.init(gl); !e.empty()) return e;
    if (std::string e = background.init(gl); !e.empty()) return e;
    if (std::string e = shadow.init(gl); !e.empty()) return e;
    if (std::string e = handles.init(gl); !e.empty()) return e;
    if (std::string e = ui.init(gl); !e.empty()) return e;
    model.init(gl);
    target.init(gl);
    return detail::take_error(gl, "creating the renderer");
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
    const detail::PassContext frame{
        params, model,
        camera::projection_matrix(params.camera) * camera::view_matrix(params.camera), stats};
    background.draw(frame);
    shadow.draw(frame);
    mesh.draw(frame);
    handles.draw(frame);
    ui.draw(frame);  // the app's user interface, over everything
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
  if (std::string e = impl_->model.upload(model, impl_->max_texture_size); !e.empty()) return e;
  return detail::take_error(impl_->gl, "uploading model '" + model.name + "'");
}

std::string Renderer::set_palette(const std::vector<glm::mat4>& palette) {
  return impl_->model.set_palette(palette);
}

void Renderer::draw(const FrameParams& params) { impl_->draw(params); }

std::string Renderer::read_skinned(int mesh, scene::SkinningMethod method,
                                   scene::SkinnedVertices& out) {
  Impl& s = *impl_;
  const auto& meshes = s.model.meshes();
  if (mesh < 0 || mesh >= static_cast<int>(meshes.size())) {
    return "no uploaded mesh " + std::to_string(mesh);
  }
  // A context without a default framebuffer (surfaceless) refuses draws on framebuffer 0 even
  // with rasterisation off, so the capture runs with the offscreen target bound.
  GLint previous = 0;
  s.gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  std::string e = s.target.bind(s.target.size().x > 0 ? s.target.size() : glm::ivec2(1));
  if (e.empty()) {
    e = s.capture.read(s.model, meshes[static_cast<std::size_t>(mesh)], method, out);
  }
  s.gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  return e.empty() ? detail::take_error(s.gl, "reading skinning back") : e;
}

std::string Renderer::bind_offscreen(glm::ivec2 size) {
  Impl& s = *impl_;
  if (size.x <= 0 || size.y <= 0 || size.x > s.max_texture_size || size.y > s.max_texture_size) {
    return "cannot render a " + std::to_string(size.x) + "x" + std::to_string(size.y) +
           " image (this GPU allows up to " + std::to_string(s.max_texture_size) + ")";
  }
  return s.target.bind(size);
}

std::string Renderer::read_offscreen(std::vector<std::uint8_t>& rgba) {
  return impl_->target.read(rgba);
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
  return e.empty() ? detail::take_error(gl, "drawing to an image") : e;
}

std::uint32_t Renderer::create_ui_texture(const std::uint8_t* rgba, int width, int height,
                                          std::string& error) {
  return impl_->ui.create_texture(rgba, width, height, impl_->max_texture_size, error);
}

void Renderer::abandon() {
  // Every GL object's owner checks the entry points before deleting: with them cleared, nothing
  // here makes a GL call again.
  impl_->gl = Gl{};
}

std::string Renderer::take_gl_error() { return detail::take_error(impl_->gl, "rendering"); }
bool Renderer::is_gles() const { return impl_->gl.gles; }
bool Renderer::can_draw_camera_texture() const { return impl_->background.draws_camera_texture(); }
int Renderer::max_joints() const { return impl_->max_texture_size; }
const DrawStats& Renderer::last_stats() const { return impl_->stats; }
const UploadStats& Renderer::last_upload() const { return impl_->model.upload_stats(); }
std::pair<glm::vec3, glm::vec3> Renderer::model_bounds() const { return impl_->model.bounds(); }

}  // namespace posable::render
