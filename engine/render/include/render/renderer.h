#pragma once
// The renderer: the camera image as background, a soft ground shadow, the model (GPU-skinned,
// textured and lit, or a weight view), and the posing handles with their links, each drawn by a
// pass of its own (engine/render/src/*_pass.h) that this class conducts. One code path serves
// OpenGL ES 3.0 and desktop GL 3.3 core, from the GLSL ES 3.00 sources in shaders/.
//
// Threads: every member function must be called on the thread where the GL context given to
// create() is current (the GL thread), with that context current. Nothing here is thread-safe.
// FrameParams and the data passed in are plain values that another thread may build. Destroy the
// renderer before its context: its destructor deletes GL objects in the current context.

#include <camera/camera.h>
#include <render/ui_drawing.h>
#include <scene/model.h>
#include <scene/skinning.h>

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace posable::render {

/// CPU pixels for the background: row 0 at the top (as cameras deliver them), 3 (RGB8) or 4
/// (RGBA8) channels, rows `stride_bytes` apart (0: tightly packed; otherwise a multiple of
/// `channels`, at least width * channels). The renderer copies them during draw(); the pointer
/// need only live until draw() returns.
struct ImageView {
  const std::uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;
  int channels = 4;
  int stride_bytes = 0;
};

/// A 4:2:0 YCbCr camera image as phones deliver it (ARKit's bi-planar pixel buffer, Android's
/// YUV_420_888), for the background without a conversion on the CPU: a full-size Y plane and
/// half-size Cb and Cr planes, row 0 at the top. Sample (c, r) of a plane is at
/// data[r * row_stride + c * pixel_stride]. The renderer takes Cb and Cr interleaved in either
/// order (pixel stride 2, one buffer: NV12 or NV21) or as two planes (pixel stride 1); other
/// layouts need a conversion first (ar/yuv.h). The pointers need only live until draw() returns.
struct YuvView {
  struct Plane {
    const std::uint8_t* data = nullptr;
    int width = 0;
    int height = 0;
    int row_stride = 0;
    int pixel_stride = 1;
  };
  Plane y;
  Plane cb;
  Plane cr;
  bool full_range = true;  // codes 0..255; else video range (Y 16..235, Cb and Cr 16..240)
  bool bt709 = false;      // else BT.601
};

/// True when the background pass can draw `image` as it is.
bool can_draw_yuv(const YuvView& image);

/// The camera image as a GPU texture the platform's camera writes (ARCore's
/// GL_TEXTURE_EXTERNAL_OES, from ArSession_setCameraTextureName): nothing crosses the CPU. It is
/// sampled at `corner_uv`, the texture coordinates the platform gives for the view's corners in
/// the order bottom-left, bottom-right, top-left, top-right (ARCore: ArFrame_transformCoordinates2d
/// from OpenGL normalized device coordinates to TEXTURE_NORMALIZED), so its crop and rotation are
/// the platform's own.
struct CameraTexture {
  std::uint32_t texture = 0;  // a texture name of the renderer's context
  std::array<glm::vec2, 4> corner_uv{};
};

/// The frame's light estimate (ARKit/ARCore style): intensity 1 is neutral, colour is a white
/// balance tint. The directional part comes from `direction` (world, towards the light).
struct Light {
  float intensity = 1.0f;
  glm::vec3 color{1.0f};
  glm::vec3 direction{0.35f, 1.0f, 0.45f};
  float ambient = 0.35f;  // share of the light that arrives from everywhere
};

/// The plane the model stands on (world).
struct GroundPlane {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

enum class ShadeMode {
  Lit,           // base colour x texture x vertex colour, Lambert + ambient
  Segmentation,  // every bone's colour blended by its weights
  BoneHeat,      // the weight of `heat_joint` as a heat map (blue 0 .. red 1)
};

struct FrameParams {
  camera::Camera camera;                  // view size = viewport size in pixels
  glm::mat4 model_to_world{1.0f};         // placement of the model (may scale uniformly)
  std::optional<ImageView> background;    // none: clear to clear_color
  std::optional<YuvView> background_yuv;  // drawn instead of `background` when set and drawable
  /// Drawn instead of both when set and can_draw_camera_texture().
  std::optional<CameraTexture> camera_texture;
  glm::vec4 clear_color{0.12f, 0.12f, 0.14f, 1.0f};
  Light light;
  ShadeMode shade = ShadeMode::Lit;
  scene::SkinningMethod skinning = scene::SkinningMethod::Linear;
  int heat_joint = 0;
  bool draw_model = true;
  bool pose_mode = false;  // model semi-transparent (depth pre-pass) so the handles inside show
  float pose_mode_opacity = 0.72f;
  float pose_mode_lighten = 0.3f;  // the model's own colours, lifted towards white
  bool draw_handles = false;
  int selected_handle = -1;
  /// On-screen minimum radius, via camera.pixels_per_mm. Smaller than posing's 9 mm touch target
  /// on purpose: it keeps a far handle visible without covering the model. Where handles crowd on
  /// screen (a small or far model) it gives way to a share of the gap to the nearest other one.
  float handle_min_radius_mm = 1.5f;
  /// Ground shadow: one soft blob per handle (or one for an unrigged model) on this plane,
  /// darkening what is behind by up to `shadow_strength`, fading with height above the plane.
  std::optional<GroundPlane> plane;
  float shadow_strength = 0.55f;
  /// The app's user interface, drawn last over everything; null for none. Its textures come from
  /// create_ui_texture(). Screenshots through draw_to_image() include it when set.
  const UiDrawing* ui = nullptr;
};

/// Statistics of the last draw(), for tests and the benchmark.
struct DrawStats {
  int draw_calls = 0;
  int triangles = 0;
  int handles = 0;
};

/// What the last upload() did with the model's textures, for tests and the benchmark.
struct UploadStats {
  int textures_sent = 0;  // made from the model's pixels
  int textures_kept = 0;  // kept from the model uploaded before
};

class Renderer {
 public:
  using GetProcAddress = void* (*)(const char*);

  /// Loads GL through `get_proc` from the current context (GLES 3.0+ or GL 3.3+ core), compiles
  /// the shaders and creates the shared resources. Returns null and sets `error` on failure
  /// (missing entry point, too old a context, shader compile or link log).
  static std::unique_ptr<Renderer> create(GetProcAddress get_proc, std::string& error);

  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads a model's meshes, textures and skeleton, replacing what was there; the palette is
  /// reset to the rest pose. Returns an error (empty on success) for a model the GPU cannot hold
  /// (more joints than the palette texture height allows, joint indices out of range). A
  /// texture of the very pixels (copies of a model share them, scene/shared_bytes.h) and sampler
  /// that the model uploaded before had is kept rather than sent again: a re-rig sends only the
  /// meshes and the skeleton.
  std::string upload(const scene::Model& model);
  [[nodiscard]] const UploadStats& last_upload() const;

  /// Sets the joint palette (one matrix per joint of the uploaded skeleton, as from
  /// scene::skinning_palette). Also derives the handles' positions. Cheap: one texture update.
  /// Returns an error when the size does not match the skeleton.
  std::string set_palette(const std::vector<glm::mat4>& palette);

  /// Draws one frame into the currently bound framebuffer (0 or the caller's FBO), viewport
  /// (0, 0, camera.display.view_size). The framebuffer needs a depth buffer. Never blocks on the
  /// GPU.
  void draw(const FrameParams& params);

  /// Skins mesh `mesh` of the uploaded model on the GPU with the current palette and reads the
  /// result back (transform feedback). For tests and tools; stalls the pipeline.
  std::string read_skinned(int mesh, scene::SkinningMethod method, scene::SkinnedVertices& out);

  /// Draws a frame into an internal offscreen target of the view's size and reads it back as
  /// RGBA8, row 0 at the top. Restores the previously bound framebuffer.
  std::string draw_to_image(const FrameParams& params, std::vector<std::uint8_t>& rgba);

  /// Binds the renderer's own offscreen framebuffer (RGBA8 colour, 24-bit depth), sized `size`,
  /// so that draw() renders into it; for headless use, where there may be no default
  /// framebuffer. Returns an error for a size the GPU cannot hold.
  std::string bind_offscreen(glm::ivec2 size);

  /// Reads the bound offscreen framebuffer back as RGBA8, row 0 at the top (waits for the GPU).
  std::string read_offscreen(std::vector<std::uint8_t>& rgba);

  /// Waits until the GPU has finished every command so far (glFinish); for benchmarks.
  void finish();

  /// Makes an RGBA8 texture for UiCommand::texture (row 0 at the top, tightly packed), kept
  /// until the renderer goes. Returns 0 and sets `error` for a size the GPU cannot hold.
  std::uint32_t create_ui_texture(const std::uint8_t* rgba, int width, int height,
                                  std::string& error);

  /// The context is gone (a phone's surface was destroyed) and its objects with it: forget them,
  /// so that destroying the renderer makes no GL call. The renderer is unusable afterwards.
  void abandon();

  /// The first GL error since the last call ("" when none), naming where it happened.
  std::string take_gl_error();

  [[nodiscard]] bool is_gles() const;
  /// Whether FrameParams::camera_texture can be drawn: a GLES context with
  /// GL_OES_EGL_image_external_essl3 (what Android's camera textures need).
  [[nodiscard]] bool can_draw_camera_texture() const;
  [[nodiscard]] int max_joints() const;
  [[nodiscard]] const DrawStats& last_stats() const;

  /// Model-space bounding box of the uploaded model at rest (min, max).
  [[nodiscard]] std::pair<glm::vec3, glm::vec3> model_bounds() const;

 private:
  Renderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes RGBA8 pixels (row 0 at the top) as a PNG, atomically (temporary file, then rename).
/// Returns an error naming the path on failure.
std::string write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
                      int height);

}  // namespace posable::render
