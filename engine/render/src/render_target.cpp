#include "render_target.h"

#include <cstring>

namespace posable::render::detail {

std::string RenderTarget::bind(glm::ivec2 size) {
  const Gl& gl = *gl_;
  if (!framebuffer_) {
    framebuffer_ = GlFramebuffer(gl);
    color_ = GlRenderbuffer(gl);
    depth_ = GlRenderbuffer(gl);
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  if (size_ != size) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, color_.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.x, size.y);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               depth_.id());
    size_ = size;
  }
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return "the offscreen framebuffer is incomplete";
  }
  return {};
}

std::string RenderTarget::read(std::vector<std::uint8_t>& rgba) const {
  const Gl& gl = *gl_;
  const auto w = static_cast<std::size_t>(size_.x);
  const auto h = static_cast<std::size_t>(size_.y);
  if (w == 0 || h == 0) return "no offscreen framebuffer to read";
  std::vector<std::uint8_t> bottom_up(w * h * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, size_.x, size_.y, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  rgba.resize(w * h * 4);
  for (std::size_t y = 0; y < h; ++y) {
    std::memcpy(rgba.data() + y * w * 4, bottom_up.data() + (h - 1 - y) * w * 4, w * 4);
  }
  return take_error(gl, "reading the offscreen image");
}

}  // namespace posable::render::detail
