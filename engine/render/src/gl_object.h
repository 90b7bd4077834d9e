#pragma once
// Owned GL objects: each handle creates one object of its kind in the current context and deletes
// it when it goes, so a pass owns exactly what it made and frees it with nothing left to track.
// A handle keeps a pointer to the context's entry points (detail::Gl), which must outlive it;
// when those have been cleared (the context is gone) the handle forgets its object without a GL
// call. Private to posable::render; GL thread only.

#include <cstddef>
#include <cstdint>
#include <utility>

#include "gl.h"

namespace posable::render::detail {

/// A byte offset into the bound buffer, as the pointer argument GL takes for it.
inline const void* buffer_offset(std::size_t bytes) {
  // GL's own convention for an offset into a bound buffer: the cast is the API, not a shortcut.
  // NOLINTNEXTLINE(performance-no-int-to-ptr)
  return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(bytes));
}

enum class GlKind { Buffer, VertexArray, Texture, Framebuffer, Renderbuffer };

template <GlKind kind>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(const Gl& gl) : gl_(&gl) {
    if constexpr (kind == GlKind::Buffer) gl.GenBuffers(1, &id_);
    if constexpr (kind == GlKind::VertexArray) gl.GenVertexArrays(1, &id_);
    if constexpr (kind == GlKind::Texture) gl.GenTextures(1, &id_);
    if constexpr (kind == GlKind::Framebuffer) gl.GenFramebuffers(1, &id_);
    if constexpr (kind == GlKind::Renderbuffer) gl.GenRenderbuffers(1, &id_);
  }
  ~GlObject() { reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept
      : gl_(std::exchange(other.gl_, nullptr)), id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      gl_ = std::exchange(other.gl_, nullptr);
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }

  [[nodiscard]] GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

  /// Deletes the object (if any) in the current context.
  void reset() {
    if (id_ != 0 && gl_ != nullptr) {
      if constexpr (kind == GlKind::Buffer) {
        if (gl_->DeleteBuffers != nullptr) gl_->DeleteBuffers(1, &id_);
      }
      if constexpr (kind == GlKind::VertexArray) {
        if (gl_->DeleteVertexArrays != nullptr) gl_->DeleteVertexArrays(1, &id_);
      }
      if constexpr (kind == GlKind::Texture) {
        if (gl_->DeleteTextures != nullptr) gl_->DeleteTextures(1, &id_);
      }
      if constexpr (kind == GlKind::Framebuffer) {
        if (gl_->DeleteFramebuffers != nullptr) gl_->DeleteFramebuffers(1, &id_);
      }
      if constexpr (kind == GlKind::Renderbuffer) {
        if (gl_->DeleteRenderbuffers != nullptr) gl_->DeleteRenderbuffers(1, &id_);
      }
    }
    gl_ = nullptr;
    id_ = 0;
  }

 private:
  const Gl* gl_ = nullptr;
  GLuint id_ = 0;
};

using GlBuffer = GlObject<GlKind::Buffer>;
using GlVertexArray = GlObject<GlKind::VertexArray>;
using GlTexture = GlObject<GlKind::Texture>;
using GlFramebuffer = GlObject<GlKind::Framebuffer>;
using GlRenderbuffer = GlObject<GlKind::Renderbuffer>;

}  // namespace posable::render::detail
