// The camera image as the GPU texture a phone's camera writes (ARCore's GL_TEXTURE_EXTERNAL_OES):
// an external texture made here the way Android makes one, from an EGLImage, draws what the CPU
// path draws from the same pixels, at the corners the platform gives.

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include <camera/display.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "render_test_support.h"

namespace posable::render {
namespace {

constexpr GLenum texture_external = 0x8D65;  // GL_TEXTURE_EXTERNAL_OES

template <typename Fn>
Fn proc(const char* name) {
  Fn fn = nullptr;
  void* address = OffscreenContext::get_proc_address(name);
  std::memcpy(&fn, &address, sizeof(fn));
  return fn;
}

// An RGB image in a GL_TEXTURE_2D, shared through an EGLImage with a GL_TEXTURE_EXTERNAL_OES
// texture, as a SurfaceTexture shares a camera's buffers.
class ExternalTexture {
 public:
  ExternalTexture(const std::vector<std::uint8_t>& rgb, int width, int height) {
    using GenTextures = void (*)(GLsizei, GLuint*);
    using BindTexture = void (*)(GLenum, GLuint);
    using TexImage2D =
        void (*)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*);
    using TexParameteri = void (*)(GLenum, GLenum, GLint);
    using PixelStorei = void (*)(GLenum, GLint);
    using TargetTexture = void (*)(GLenum, void*);
    const auto gen = proc<GenTextures>("glGenTextures");
    const auto bind = proc<BindTexture>("glBindTexture");
    const auto image = proc<TexImage2D>("glTexImage2D");
    const auto parameter = proc<TexParameteri>("glTexParameteri");
    const auto store = proc<PixelStorei>("glPixelStorei");
    const auto target = proc<TargetTexture>("glEGLImageTargetTexture2DOES");
    const auto create_image = proc<PFNEGLCREATEIMAGEKHRPROC>("eglCreateImageKHR");
    destroy_image_ = proc<PFNEGLDESTROYIMAGEKHRPROC>("eglDestroyImageKHR");
    delete_textures_ = proc<void (*)(GLsizei, const GLuint*)>("glDeleteTextures");
    if (gen == nullptr || target == nullptr || create_image == nullptr) return;
    gen(1, &source_);
    bind(GL_TEXTURE_2D, source_);
    store(GL_UNPACK_ALIGNMENT, 1);
    image(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    display_ = eglGetCurrentDisplay();
    const EGLint attributes[] = {EGL_GL_TEXTURE_LEVEL_KHR, 0, EGL_NONE};
    image_ = create_image(display_, eglGetCurrentContext(), EGL_GL_TEXTURE_2D_KHR,
                          reinterpret_cast<EGLClientBuffer>(static_cast<std::uintptr_t>(source_)),
                          attributes);
    if (image_ == EGL_NO_IMAGE_KHR) return;
    gen(1, &external_);
    bind(texture_external, external_);
    target(texture_external, image_);
    parameter(texture_external, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    parameter(texture_external, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    parameter(texture_external, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    parameter(texture_external, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    bind(texture_external, 0);
    bind(GL_TEXTURE_2D, 0);
  }
  ~ExternalTexture() {
    if (image_ != EGL_NO_IMAGE_KHR) destroy_image_(display_, image_);
    const GLuint names[] = {external_, source_};
    if (delete_textures_ != nullptr) delete_textures_(2, names);
  }
  ExternalTexture(const ExternalTexture&) = delete;
  ExternalTexture& operator=(const ExternalTexture&) = delete;

  [[nodiscard]] GLuint id() const { return external_; }

 private:
  GLuint source_ = 0;
  GLuint external_ = 0;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLImageKHR image_ = EGL_NO_IMAGE_KHR;
  PFNEGLDESTROYIMAGEKHRPROC destroy_image_ = nullptr;
  void (*delete_textures_)(GLsizei, const GLuint*) = nullptr;
};

// Where a platform that shows the image as `display` does (ARCore: OpenGL NDC corners to
// TEXTURE_NORMALIZED) puts the view's corners in the texture.
std::array<glm::vec2, 4> view_corners_in_texture(const camera::Camera& cam) {
  const glm::mat3 to_image = camera::view_to_image(cam.intrinsics, cam.display);
  const auto vw = static_cast<float>(cam.display.view_size.x);
  const auto vh = static_cast<float>(cam.display.view_size.y);
  const glm::vec2 size(static_cast<float>(cam.intrinsics.width),
                       static_cast<float>(cam.intrinsics.height));
  const glm::vec2 corners[4] = {
      {-0.5f, vh - 0.5f}, {vw - 0.5f, vh - 0.5f}, {-0.5f, -0.5f}, {vw - 0.5f, -0.5f}};
  std::array<glm::vec2, 4> uv;
  for (int i = 0; i < 4; ++i)
    uv[i] = (glm::vec2(to_image * glm::vec3(corners[i], 1.0f)) + 0.5f) / size;
  return uv;
}

FrameParams portrait_view_of(int width, int height) {
  // A landscape camera image shown in a portrait view, turned and cropped to fill it.
  FrameParams params;
  params.camera.intrinsics = {90.0f, 90.0f, 47.5f, 31.5f, width, height};
  params.camera.display = {{48, 80}, 90};
  params.draw_model = false;
  return params;
}

TEST(BackgroundTexture, AnExternalCameraTextureDrawsWhatTheCpuImageDraws) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  ASSERT_TRUE(gpu.renderer->can_draw_camera_texture());
  const int w = 96;
  const int h = 64;
  const std::vector<std::uint8_t> rgb = testing::make_background(w, h);
  const ExternalTexture texture(rgb, w, h);
  ASSERT_NE(texture.id(), 0U) << "no EGLImage-backed external texture";

  FrameParams cpu = portrait_view_of(w, h);
  cpu.background = ImageView{rgb.data(), w, h, 3, 0};
  std::vector<std::uint8_t> want;
  ASSERT_EQ(gpu.renderer->draw_to_image(cpu, want), "");

  FrameParams gpu_path = portrait_view_of(w, h);
  gpu_path.camera_texture = CameraTexture{texture.id(), view_corners_in_texture(gpu_path.camera)};
  std::vector<std::uint8_t> got;
  ASSERT_EQ(gpu.renderer->draw_to_image(gpu_path, got), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
  EXPECT_EQ(gpu.renderer->last_stats().draw_calls, 1);
  const testing::ImageDiff diff = testing::compare_images(got, want, 1);
  EXPECT_LE(diff.max_channel_difference, 1);

  // Given either way at once, the texture is what is drawn: the CPU image may be stale.
  FrameParams both = gpu_path;
  std::vector<std::uint8_t> black(rgb.size(), 0);
  both.background = ImageView{black.data(), w, h, 3, 0};
  ASSERT_EQ(gpu.renderer->draw_to_image(both, got), "");
  EXPECT_LE(testing::compare_images(got, want, 1).max_channel_difference, 1);
}

TEST(BackgroundTexture, DesktopGlDrawsTheCpuImageInstead) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Desktop33);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  EXPECT_FALSE(gpu.renderer->can_draw_camera_texture());
  const int w = 96;
  const int h = 64;
  const std::vector<std::uint8_t> rgb = testing::make_background(w, h);
  FrameParams cpu = portrait_view_of(w, h);
  cpu.background = ImageView{rgb.data(), w, h, 3, 0};
  std::vector<std::uint8_t> want;
  ASSERT_EQ(gpu.renderer->draw_to_image(cpu, want), "");
  FrameParams both = cpu;
  both.camera_texture = CameraTexture{7, view_corners_in_texture(cpu.camera)};
  std::vector<std::uint8_t> got;
  ASSERT_EQ(gpu.renderer->draw_to_image(both, got), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
  EXPECT_EQ(testing::compare_images(got, want, 0).max_channel_difference, 0);
}

}  // namespace
}  // namespace posable::render
