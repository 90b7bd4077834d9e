// The fake ARCore C API: see fake_arcore.h for what it models.
#include "fake_arcore.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <memory>
#include <vector>

namespace fa = posable::fake_arcore;

namespace {

fa::Device g_device;
fa::Observed g_observed;
int g_checks = 0;
bool g_install_shown = false;

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// The CPU image's planes in one allocation, laid out as the device is configured.
struct YuvBuffer {
  std::vector<std::uint8_t> bytes;
  int width = 0;
  int height = 0;
  std::size_t offset[3] = {};
  int row_stride[3] = {};
  int pixel_stride[3] = {};
  int length[3] = {};
};

// RGBA -> YUV_420_888, full-range BT.601 (JFIF) as Android cameras deliver it; chroma from the mean
// colour of each 2x2 block.
std::shared_ptr<const YuvBuffer> make_yuv(const std::vector<std::uint8_t>& rgba, int w, int h) {
  auto out = std::make_shared<YuvBuffer>();
  const int cw = (w + 1) / 2;
  const int ch = (h + 1) / 2;
  const int pad = g_device.row_padding;
  const bool interleaved = g_device.layout != fa::ChromaLayout::Planar;
  const int y_stride = w + pad;
  const int c_stride = (interleaved ? 2 * cw : cw) + pad;
  const std::size_t y_size = static_cast<std::size_t>(y_stride) * h;
  const std::size_t c_size = static_cast<std::size_t>(c_stride) * ch;
  out->bytes.assign(y_size + (interleaved ? c_size : 2 * c_size), 0xA5);  // padding is garbage
  out->width = w;
  out->height = h;
  out->row_stride[0] = y_stride;
  out->pixel_stride[0] = 1;
  out->length[0] = static_cast<int>(y_size);
  for (int p = 1; p < 3; ++p) {
    out->row_stride[p] = c_stride;
    out->pixel_stride[p] = interleaved ? 2 : 1;
    // As on devices, an interleaved view stops at its own last sample.
    out->length[p] =
        interleaved ? c_stride * (ch - 1) + 2 * (cw - 1) + 1 : static_cast<int>(c_size);
  }
  switch (g_device.layout) {
    case fa::ChromaLayout::InterleavedVu:
      out->offset[2] = y_size;
      out->offset[1] = y_size + 1;
      break;
    case fa::ChromaLayout::InterleavedUv:
      out->offset[1] = y_size;
      out->offset[2] = y_size + 1;
      break;
    case fa::ChromaLayout::Planar:
      out->offset[1] = y_size;
      out->offset[2] = y_size + c_size;
      break;
  }
  auto at = [&](int x, int y) {
    return glm::vec3(rgba[4 * (static_cast<std::size_t>(y) * w + x)],
                     rgba[4 * (static_cast<std::size_t>(y) * w + x) + 1],
                     rgba[4 * (static_cast<std::size_t>(y) * w + x) + 2]);
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const glm::vec3 c = at(x, y);
      out->bytes[static_cast<std::size_t>(y) * y_stride + x] =
          to_byte(0.299f * c.x + 0.587f * c.y + 0.114f * c.z);
    }
  }
  for (int j = 0; j < ch; ++j) {
    for (int i = 0; i < cw; ++i) {
      glm::vec3 sum(0.0f);
      int n = 0;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          if (2 * i + dx < w && 2 * j + dy < h) {
            sum += at(2 * i + dx, 2 * j + dy);
            ++n;
          }
        }
      }
      const glm::vec3 c = sum / static_cast<float>(n);
      const float u = 128.0f - 0.168736f * c.x - 0.331264f * c.y + 0.5f * c.z;
      const float v = 128.0f + 0.5f * c.x - 0.418688f * c.y - 0.081312f * c.z;
      const std::size_t row = static_cast<std::size_t>(j) * c_stride;
      const auto step = static_cast<std::size_t>(out->pixel_stride[1]);
      out->bytes[out->offset[1] + row + i * step] = to_byte(u);
      out->bytes[out->offset[2] + row + i * step] = to_byte(v);
    }
  }
  return out;
}

glm::vec2 rotate_normalized(int degrees, glm::vec2 n) {
  switch (degrees) {
    case 90:
      return {1.0f - n.y, n.x};
    case 180:
      return {1.0f - n.x, 1.0f - n.y};
    case 270:
      return {n.y, 1.0f - n.x};
    default:
      return n;
  }
}

glm::vec2 unrotate_normalized(int degrees, glm::vec2 r) {
  switch (degrees) {
    case 90:
      return {r.y, 1.0f - r.x};
    case 180:
      return {1.0f - r.x, 1.0f - r.y};
    case 270:
      return {1.0f - r.y, r.x};
    default:
      return r;
  }
}

}  // namespace

struct ArConfig_ {
  ArPlaneFindingMode plane = AR_PLANE_FINDING_MODE_HORIZONTAL;
  ArLightEstimationMode light = AR_LIGHT_ESTIMATION_MODE_AMBIENT_INTENSITY;
  ArUpdateMode update = AR_UPDATE_MODE_BLOCKING;
  ArFocusMode focus = AR_FOCUS_MODE_FIXED;
};

struct ArPose_ {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 translation{0.0f};
};

struct ArCameraIntrinsics_ {
  fa::CameraModel model;
};

struct ArLightEstimate_ {
  bool valid = false;
  float intensity = 0.0f;
  float color[4] = {};
};

// A trackable (here always a plane; ArPlane* points at the same object).
struct ArTrackable_ {
  ArSession* session = nullptr;
  int plane_id = 0;
};

struct ArTrackableList_ {
  std::vector<ArTrackable_*> items;
};

struct ArHitResult_ {
  float distance = 0.0f;
  ArPose_ pose;
  ArTrackable_* trackable = nullptr;
};

struct ArHitResultList_ {
  std::vector<ArHitResult_> hits;
};

struct ArCamera_ {
  ArSession* session = nullptr;
};

struct ArImage_ {
  std::shared_ptr<const YuvBuffer> buffer;
};

struct ArFrame_ {
  ArSession* session = nullptr;
  int index = -1;  // into the recording; -1: no camera image yet
  std::int64_t timestamp = 0;
  int generation = 0;
  bool geometry_changed = false;
};

struct ArSession_ {
  ArConfig_ config;
  bool running = false;
  std::uint32_t texture = 0;
  int rotation = 0;
  int view_width = 0;
  int view_height = 0;
  bool geometry_dirty = true;
  int cursor = -1;
  int startup_left = 0;
  int generation = 0;
  int latest_index = -1;
  ArCamera_ camera;
  std::map<int, std::unique_ptr<ArTrackable_>> trackables;
  std::map<int, std::shared_ptr<const YuvBuffer>> images;

  [[nodiscard]] const fa::Frame* frame() const {
    return latest_index >= 0 ? &g_device.frames[static_cast<std::size_t>(latest_index)] : nullptr;
  }
  [[nodiscard]] const fa::Plane* plane(int id) const {
    const fa::Frame* f = frame();
    if (f == nullptr) return nullptr;
    for (const fa::Plane& p : f->planes) {
      if (p.id == id) return &p;
    }
    return nullptr;
  }
  [[nodiscard]] bool finds(const fa::Plane& p) const {
    switch (config.plane) {
      case AR_PLANE_FINDING_MODE_HORIZONTAL:
        return !p.vertical;
      case AR_PLANE_FINDING_MODE_VERTICAL:
        return p.vertical;
      case AR_PLANE_FINDING_MODE_HORIZONTAL_AND_VERTICAL:
        return true;
      default:
        return false;
    }
  }
  // The one handle of a plane, the same every time it is listed or acquired.
  ArTrackable_* handle(int id) {
    auto& t = trackables[id];
    if (!t) {
      t = std::make_unique<ArTrackable_>();
      t->session = this;
      t->plane_id = id;
    }
    return t.get();
  }
  [[nodiscard]] int image_rotation() const { return fa::image_rotation(rotation); }

  // The view's size, or the rotated image's when no geometry was set.
  [[nodiscard]] glm::vec2 view_size() const {
    if (view_width > 0 && view_height > 0) {
      return {static_cast<float>(view_width), static_cast<float>(view_height)};
    }
    const fa::CameraModel& k = g_device.image;
    const bool quarter = image_rotation() % 180 == 90;
    return {static_cast<float>(quarter ? k.height : k.width),
            static_cast<float>(quarter ? k.width : k.height)};
  }
  // Aspect fill: the share of the rotated image that the view shows along each axis.
  [[nodiscard]] glm::vec2 visible_fraction() const {
    const fa::CameraModel& k = g_device.image;
    const bool quarter = image_rotation() % 180 == 90;
    const glm::vec2 rotated(static_cast<float>(quarter ? k.height : k.width),
                            static_cast<float>(quarter ? k.width : k.height));
    const glm::vec2 view = view_size();
    const float scale = std::max(view.x / rotated.x, view.y / rotated.y);
    return view / (scale * rotated);
  }
  [[nodiscard]] glm::vec2 view_normalized_to_image(glm::vec2 v) const {
    return unrotate_normalized(image_rotation(), (v - 0.5f) * visible_fraction() + 0.5f);
  }
  [[nodiscard]] glm::vec2 image_to_view_normalized(glm::vec2 n) const {
    return (rotate_normalized(image_rotation(), n) - 0.5f) / visible_fraction() + 0.5f;
  }
};

namespace {

const ArTrackable_* as_trackable(const ArPlane* plane) {
  return static_cast<const ArTrackable_*>(static_cast<const void*>(plane));
}

ArPose_ pose_of(const glm::mat4& m) {
  ArPose_ p;
  p.rotation = glm::normalize(glm::quat_cast(glm::mat3(m)));
  p.translation = glm::vec3(m[3]);
  return p;
}

glm::mat4 matrix_of(const ArPose_& p) {
  glm::mat4 m = glm::mat4_cast(p.rotation);
  m[3] = glm::vec4(p.translation, 1.0f);
  return m;
}

glm::vec2 to_normalized(ArCoordinates2dType type, glm::vec2 p, const ArSession& s) {
  const fa::CameraModel& image = g_device.image;
  const fa::CameraModel& texture = g_device.texture;
  switch (type) {
    case AR_COORDINATES_2D_IMAGE_PIXELS:
      return (p + 0.5f) /
             glm::vec2(static_cast<float>(image.width), static_cast<float>(image.height));
    case AR_COORDINATES_2D_TEXTURE_TEXELS:
      return (p + 0.5f) /
             glm::vec2(static_cast<float>(texture.width), static_cast<float>(texture.height));
    case AR_COORDINATES_2D_VIEW:
      return s.view_normalized_to_image((p + 0.5f) / s.view_size());
    case AR_COORDINATES_2D_VIEW_NORMALIZED:
      return s.view_normalized_to_image(p);
    case AR_COORDINATES_2D_OPENGL_NORMALIZED_DEVICE_COORDINATES:
      return s.view_normalized_to_image({(p.x + 1.0f) * 0.5f, (1.0f - p.y) * 0.5f});
    default:  // IMAGE_NORMALIZED, TEXTURE_NORMALIZED: the same field of view
      return p;
  }
}

glm::vec2 from_normalized(ArCoordinates2dType type, glm::vec2 n, const ArSession& s) {
  const fa::CameraModel& image = g_device.image;
  const fa::CameraModel& texture = g_device.texture;
  switch (type) {
    case AR_COORDINATES_2D_IMAGE_PIXELS:
      return n * glm::vec2(static_cast<float>(image.width), static_cast<float>(image.height)) -
             0.5f;
    case AR_COORDINATES_2D_TEXTURE_TEXELS:
      return n * glm::vec2(static_cast<float>(texture.width), static_cast<float>(texture.height)) -
             0.5f;
    case AR_COORDINATES_2D_VIEW:
      return s.image_to_view_normalized(n) * s.view_size() - 0.5f;
    case AR_COORDINATES_2D_VIEW_NORMALIZED:
      return s.image_to_view_normalized(n);
    case AR_COORDINATES_2D_OPENGL_NORMALIZED_DEVICE_COORDINATES: {
      const glm::vec2 v = s.image_to_view_normalized(n);
      return {2.0f * v.x - 1.0f, 1.0f - 2.0f * v.y};
    }
    default:
      return n;
  }
}

}  // namespace

namespace posable::fake_arcore {

void install(Device device) {
  g_device = std::move(device);
  g_observed = {};
  g_checks = 0;
  g_install_shown = false;
}

Device& device() { return g_device; }
const Observed& observed() { return g_observed; }

int image_rotation(int surface_rotation) {
  return ((g_device.sensor_orientation - 90 * surface_rotation) % 360 + 360) % 360;
}

}  // namespace posable::fake_arcore

extern "C" {

void ArCoreApk_checkAvailability(void* /*env*/, void* /*context*/,
                                 ArAvailability* out_availability) {
  if (g_checks++ < g_device.checks_before_known) {
    *out_availability = AR_AVAILABILITY_UNKNOWN_CHECKING;
    return;
  }
  *out_availability = g_device.availability;
}

ArStatus ArCoreApk_requestInstall(void* /*env*/, void* /*activity*/, int32_t user_requested_install,
                                  ArInstallStatus* out_install_status) {
  ++g_observed.install_requests;
  switch (g_device.availability) {
    case AR_AVAILABILITY_SUPPORTED_INSTALLED:
      *out_install_status = AR_INSTALL_STATUS_INSTALLED;
      return AR_SUCCESS;
    case AR_AVAILABILITY_UNSUPPORTED_DEVICE_NOT_CAPABLE:
      return AR_UNAVAILABLE_DEVICE_NOT_COMPATIBLE;
    case AR_AVAILABILITY_SUPPORTED_NOT_INSTALLED:
    case AR_AVAILABILITY_SUPPORTED_APK_TOO_OLD:
      break;
    default:
      return AR_ERROR_FATAL;
  }
  if (!g_install_shown || user_requested_install != 0) {
    // The Play Store screen opens; the activity pauses and resumes when it closes.
    g_install_shown = true;
    *out_install_status = AR_INSTALL_STATUS_INSTALL_REQUESTED;
    return AR_SUCCESS;
  }
  if (g_device.user_declines_install) return AR_UNAVAILABLE_USER_DECLINED_INSTALLATION;
  g_device.availability = AR_AVAILABILITY_SUPPORTED_INSTALLED;
  *out_install_status = AR_INSTALL_STATUS_INSTALLED;
  return AR_SUCCESS;
}

ArStatus ArSession_create(void* /*env*/, void* /*context*/, ArSession** out_session_pointer) {
  *out_session_pointer = nullptr;
  switch (g_device.availability) {
    case AR_AVAILABILITY_SUPPORTED_INSTALLED:
      break;
    case AR_AVAILABILITY_SUPPORTED_APK_TOO_OLD:
      return AR_UNAVAILABLE_APK_TOO_OLD;
    case AR_AVAILABILITY_UNSUPPORTED_DEVICE_NOT_CAPABLE:
      return AR_UNAVAILABLE_DEVICE_NOT_COMPATIBLE;
    default:
      return AR_UNAVAILABLE_ARCORE_NOT_INSTALLED;
  }
  if (!g_device.camera_permission) return AR_ERROR_CAMERA_PERMISSION_NOT_GRANTED;
  auto* s = new ArSession_();
  s->camera.session = s;
  ++g_observed.sessions_open;
  *out_session_pointer = s;
  return AR_SUCCESS;
}

void ArSession_destroy(ArSession* session) {
  if (session == nullptr) return;
  --g_observed.sessions_open;
  delete session;
}

void ArConfig_create(const ArSession* /*session*/, ArConfig** out_config) {
  ++g_observed.objects_open;
  *out_config = new ArConfig_();
}

void ArConfig_destroy(ArConfig* config) {
  if (config == nullptr) return;
  --g_observed.objects_open;
  delete config;
}

void ArConfig_setPlaneFindingMode(const ArSession* /*session*/, ArConfig* config,
                                  ArPlaneFindingMode plane_finding_mode) {
  config->plane = plane_finding_mode;
}

void ArConfig_setLightEstimationMode(const ArSession* /*session*/, ArConfig* config,
                                     ArLightEstimationMode light_estimation_mode) {
  config->light = light_estimation_mode;
}

void ArConfig_setUpdateMode(const ArSession* /*session*/, ArConfig* config,
                            ArUpdateMode update_mode) {
  config->update = update_mode;
}

void ArConfig_setFocusMode(const ArSession* /*session*/, ArConfig* config, ArFocusMode focus_mode) {
  config->focus = focus_mode;
}

ArStatus ArSession_configure(ArSession* session, const ArConfig* config) {
  session->config = *config;
  g_observed.configured = true;
  g_observed.plane_finding = config->plane;
  g_observed.light_estimation = config->light;
  g_observed.update_mode = config->update;
  g_observed.focus_mode = config->focus;
  return AR_SUCCESS;
}

ArStatus ArSession_resume(ArSession* session) {
  if (!g_device.camera_permission) return AR_ERROR_CAMERA_PERMISSION_NOT_GRANTED;
  if (g_device.camera_in_use) return AR_ERROR_CAMERA_NOT_AVAILABLE;
  if (!session->running) session->startup_left = g_device.startup_updates;
  session->running = true;
  return AR_SUCCESS;
}

ArStatus ArSession_pause(ArSession* session) {
  session->running = false;
  return AR_SUCCESS;
}

void ArSession_setDisplayGeometry(ArSession* session, int32_t rotation, int32_t width,
                                  int32_t height) {
  if (rotation < 0 || rotation > 3 || width <= 0 || height <= 0) return;  // logged, ignored
  if (rotation != session->rotation || width != session->view_width ||
      height != session->view_height) {
    session->geometry_dirty = true;
  }
  session->rotation = rotation;
  session->view_width = width;
  session->view_height = height;
  g_observed.display_rotation = rotation;
  g_observed.view_width = width;
  g_observed.view_height = height;
}

void ArSession_setCameraTextureName(ArSession* session, uint32_t texture_id) {
  session->texture = texture_id;
  g_observed.texture_name = texture_id;
}

ArStatus ArSession_update(ArSession* session, ArFrame* out_frame) {
  if (!session->running) return AR_ERROR_SESSION_PAUSED;
  if (session->texture == 0) return AR_ERROR_TEXTURE_NOT_SET;
  ArFrame_& f = *out_frame;
  f.generation = ++session->generation;
  f.geometry_changed = session->geometry_dirty;
  session->geometry_dirty = false;
  if (session->startup_left > 0 || g_device.frames.empty()) {
    --session->startup_left;
    f.index = -1;
    f.timestamp = 0;
    session->latest_index = -1;
    return AR_SUCCESS;
  }
  // Stepping through the recording; at its end the last frame stays (no new timestamp).
  session->cursor = std::min(session->cursor + 1, static_cast<int>(g_device.frames.size()) - 1);
  f.index = session->cursor;
  f.timestamp = g_device.frames[static_cast<std::size_t>(f.index)].timestamp_ns;
  session->latest_index = f.index;
  return AR_SUCCESS;
}

void ArSession_getAllTrackables(const ArSession* session, ArTrackableType filter_type,
                                ArTrackableList* out_trackable_list) {
  out_trackable_list->items.clear();
  const fa::Frame* f = session->frame();
  if (f == nullptr) return;
  if (filter_type != AR_TRACKABLE_PLANE && filter_type != AR_TRACKABLE_BASE_TRACKABLE) return;
  auto* s = const_cast<ArSession*>(session);
  for (const fa::Plane& p : f->planes) {
    if (!session->finds(p)) continue;
    out_trackable_list->items.push_back(s->handle(p.id));
  }
}

void ArFrame_create(const ArSession* session, ArFrame** out_frame) {
  ++g_observed.objects_open;
  *out_frame = new ArFrame_();
  (*out_frame)->session = const_cast<ArSession*>(session);
}

void ArFrame_destroy(ArFrame* frame) {
  if (frame == nullptr) return;
  --g_observed.objects_open;
  delete frame;
}

void ArFrame_getTimestamp(const ArSession* /*session*/, const ArFrame* frame,
                          int64_t* out_timestamp_ns) {
  *out_timestamp_ns = frame->timestamp;
}

void ArFrame_getDisplayGeometryChanged(const ArSession* /*session*/, const ArFrame* frame,
                                       int32_t* out_geometry_changed) {
  *out_geometry_changed = frame->geometry_changed ? 1 : 0;
}

void ArFrame_transformCoordinates2d(const ArSession* session, const ArFrame* /*frame*/,
                                    ArCoordinates2dType input_coordinates,
                                    int32_t number_of_vertices, const float* vertices_2d,
                                    ArCoordinates2dType output_coordinates,
                                    float* out_vertices_2d) {
  for (std::ptrdiff_t i = 0; i < number_of_vertices; ++i) {
    const glm::vec2 in(vertices_2d[2 * i], vertices_2d[2 * i + 1]);
    glm::vec2 out = in;
    if (input_coordinates != output_coordinates) {
      out = from_normalized(output_coordinates, to_normalized(input_coordinates, in, *session),
                            *session);
    }
    out_vertices_2d[2 * i] = out.x;
    out_vertices_2d[2 * i + 1] = out.y;
  }
}

void ArFrame_acquireCamera(const ArSession* session, const ArFrame* /*frame*/,
                           ArCamera** out_camera) {
  ++g_observed.cameras_held;
  *out_camera = &const_cast<ArSession*>(session)->camera;
}

ArStatus ArFrame_acquireCameraImage(ArSession* session, ArFrame* frame, ArImage** out_image) {
  *out_image = nullptr;
  if (frame->generation != session->generation) return AR_ERROR_DEADLINE_EXCEEDED;
  if (frame->index < 0) return AR_ERROR_NOT_YET_AVAILABLE;
  const fa::Frame& f = g_device.frames[static_cast<std::size_t>(frame->index)];
  if (!f.rgba) return AR_ERROR_NOT_YET_AVAILABLE;
  if (g_observed.images_held >= g_device.max_held_images) return AR_ERROR_RESOURCE_EXHAUSTED;
  auto& cached = session->images[frame->index];
  if (!cached) cached = make_yuv(*f.rgba, g_device.image.width, g_device.image.height);
  ++g_observed.images_held;
  *out_image = new ArImage_{cached};
  return AR_SUCCESS;
}

void ArFrame_getLightEstimate(const ArSession* session, const ArFrame* frame,
                              ArLightEstimate* out_light_estimate) {
  *out_light_estimate = {};
  if (frame->index < 0 || session->config.light == AR_LIGHT_ESTIMATION_MODE_DISABLED) return;
  const fa::Frame& f = g_device.frames[static_cast<std::size_t>(frame->index)];
  out_light_estimate->valid = f.light_valid;
  out_light_estimate->intensity = f.pixel_intensity;
  std::copy(f.color_correction, f.color_correction + 4, out_light_estimate->color);
}

void ArFrame_hitTest(const ArSession* session, const ArFrame* frame, float pixel_x, float pixel_y,
                     ArHitResultList* hit_result_list) {
  hit_result_list->hits.clear();
  if (frame->generation != session->generation || frame->index < 0) return;
  const fa::Frame& f = g_device.frames[static_cast<std::size_t>(frame->index)];
  if (f.tracking != AR_TRACKING_STATE_TRACKING) return;
  const fa::CameraModel& k = g_device.image;
  const glm::vec2 n = to_normalized(AR_COORDINATES_2D_VIEW, {pixel_x, pixel_y}, *session);
  const glm::vec2 px =
      n * glm::vec2(static_cast<float>(k.width), static_cast<float>(k.height)) - 0.5f;
  const glm::vec3 dir_camera((px.x - k.cx) / k.fx, -(px.y - k.cy) / k.fy, -1.0f);
  const glm::vec3 origin(f.camera_to_world[3]);
  const glm::vec3 dir = glm::normalize(glm::mat3(f.camera_to_world) * dir_camera);
  auto* s = const_cast<ArSession*>(session);
  for (const fa::Plane& p : f.planes) {
    if (!session->finds(p) || p.state != AR_TRACKING_STATE_TRACKING || p.subsumed_by >= 0) {
      continue;
    }
    const glm::mat4 to_plane = glm::inverse(p.center_to_world);
    const glm::vec3 o = glm::vec3(to_plane * glm::vec4(origin, 1.0f));
    const glm::vec3 d = glm::mat3(to_plane) * dir;
    if (std::abs(d.y) < 1e-6f) continue;
    const float t = -o.y / d.y;
    if (t <= 0.0f) continue;
    const glm::vec3 local = o + t * d;
    // Geometric leeway: near misses up to a fifth beyond the plane's bounds are returned too.
    if (std::abs(local.x) > 0.6f * p.extent.x || std::abs(local.z) > 0.6f * p.extent.y) continue;
    glm::mat4 hit = p.center_to_world;
    hit[3] = glm::vec4(origin + t * dir, 1.0f);
    ArHitResult_ r;
    r.distance = t;
    r.pose = pose_of(hit);
    r.trackable = s->handle(p.id);
    hit_result_list->hits.push_back(r);
  }
  std::sort(hit_result_list->hits.begin(), hit_result_list->hits.end(),
            [](const ArHitResult_& a, const ArHitResult_& b) { return a.distance < b.distance; });
}

void ArCamera_getPose(const ArSession* session, const ArCamera* /*camera*/, ArPose* out_pose) {
  const fa::Frame* f = session->frame();
  *out_pose = f != nullptr ? pose_of(f->camera_to_world) : ArPose_{};
}

void ArCamera_getTrackingState(const ArSession* session, const ArCamera* /*camera*/,
                               ArTrackingState* out_tracking_state) {
  const fa::Frame* f = session->frame();
  *out_tracking_state = f != nullptr ? f->tracking : AR_TRACKING_STATE_PAUSED;
}

void ArCamera_getTrackingFailureReason(const ArSession* session, const ArCamera* /*camera*/,
                                       ArTrackingFailureReason* out_tracking_failure_reason) {
  const fa::Frame* f = session->frame();
  *out_tracking_failure_reason = f != nullptr && f->tracking == AR_TRACKING_STATE_PAUSED
                                     ? f->failure
                                     : AR_TRACKING_FAILURE_REASON_NONE;
}

void ArCamera_getImageIntrinsics(const ArSession* /*session*/, const ArCamera* /*camera*/,
                                 ArCameraIntrinsics* out_camera_intrinsics) {
  out_camera_intrinsics->model = g_device.image;
}

void ArCamera_getTextureIntrinsics(const ArSession* /*session*/, const ArCamera* /*camera*/,
                                   ArCameraIntrinsics* out_camera_intrinsics) {
  out_camera_intrinsics->model = g_device.texture;
}

void ArCamera_release(ArCamera* camera) {
  if (camera != nullptr) --g_observed.cameras_held;
}

void ArCameraIntrinsics_create(const ArSession* /*session*/,
                               ArCameraIntrinsics** out_camera_intrinsics) {
  ++g_observed.objects_open;
  *out_camera_intrinsics = new ArCameraIntrinsics_();
}

void ArCameraIntrinsics_destroy(ArCameraIntrinsics* camera_intrinsics) {
  if (camera_intrinsics == nullptr) return;
  --g_observed.objects_open;
  delete camera_intrinsics;
}

void ArCameraIntrinsics_getFocalLength(const ArSession* /*session*/,
                                       const ArCameraIntrinsics* intrinsics, float* out_fx,
                                       float* out_fy) {
  *out_fx = intrinsics->model.fx;
  *out_fy = intrinsics->model.fy;
}

void ArCameraIntrinsics_getPrincipalPoint(const ArSession* /*session*/,
                                          const ArCameraIntrinsics* intrinsics, float* out_cx,
                                          float* out_cy) {
  *out_cx = intrinsics->model.cx;
  *out_cy = intrinsics->model.cy;
}

void ArCameraIntrinsics_getImageDimensions(const ArSession* /*session*/,
                                           const ArCameraIntrinsics* intrinsics, int32_t* out_width,
                                           int32_t* out_height) {
  *out_width = intrinsics->model.width;
  *out_height = intrinsics->model.height;
}

void ArPose_create(const ArSession* /*session*/, const float* pose_raw, ArPose** out_pose) {
  ++g_observed.objects_open;
  auto* p = new ArPose_();
  if (pose_raw != nullptr) {
    p->rotation = glm::quat(pose_raw[3], pose_raw[0], pose_raw[1], pose_raw[2]);
    p->translation = glm::vec3(pose_raw[4], pose_raw[5], pose_raw[6]);
  }
  *out_pose = p;
}

void ArPose_destroy(ArPose* pose) {
  if (pose == nullptr) return;
  --g_observed.objects_open;
  delete pose;
}

void ArPose_getMatrix(const ArSession* /*session*/, const ArPose* pose,
                      float* out_matrix_col_major_4x4) {
  const glm::mat4 m = matrix_of(*pose);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out_matrix_col_major_4x4[4 * c + r] = m[c][r];
  }
}

void ArImage_getWidth(const ArSession* /*session*/, const ArImage* image, int32_t* out_width) {
  *out_width = image->buffer->width;
}

void ArImage_getHeight(const ArSession* /*session*/, const ArImage* image, int32_t* out_height) {
  *out_height = image->buffer->height;
}

void ArImage_getFormat(const ArSession* /*session*/, const ArImage* /*image*/,
                       ArImageFormat* out_format) {
  *out_format = AR_IMAGE_FORMAT_YUV_420_888;
}

void ArImage_getNumberOfPlanes(const ArSession* /*session*/, const ArImage* /*image*/,
                               int32_t* out_num_planes) {
  *out_num_planes = 3;
}

void ArImage_getPlaneData(const ArSession* /*session*/, const ArImage* image, int32_t plane_index,
                          const uint8_t** out_data, int32_t* out_data_length) {
  const YuvBuffer& b = *image->buffer;
  const auto i = static_cast<std::size_t>(plane_index);
  *out_data = b.bytes.data() + b.offset[i];
  *out_data_length = b.length[i];
}

void ArImage_getPlaneRowStride(const ArSession* /*session*/, const ArImage* image,
                               int32_t plane_index, int32_t* out_row_stride) {
  *out_row_stride = image->buffer->row_stride[plane_index];
}

void ArImage_getPlanePixelStride(const ArSession* /*session*/, const ArImage* image,
                                 int32_t plane_index, int32_t* out_pixel_stride) {
  *out_pixel_stride = image->buffer->pixel_stride[plane_index];
}

void ArImage_release(ArImage* image) {
  if (image == nullptr) return;
  --g_observed.images_held;
  delete image;
}

void ArLightEstimate_create(const ArSession* /*session*/, ArLightEstimate** out_light_estimate) {
  ++g_observed.objects_open;
  *out_light_estimate = new ArLightEstimate_();
}

void ArLightEstimate_destroy(ArLightEstimate* light_estimate) {
  if (light_estimate == nullptr) return;
  --g_observed.objects_open;
  delete light_estimate;
}

void ArLightEstimate_getState(const ArSession* /*session*/, const ArLightEstimate* light_estimate,
                              ArLightEstimateState* out_light_estimate_state) {
  *out_light_estimate_state =
      light_estimate->valid ? AR_LIGHT_ESTIMATE_STATE_VALID : AR_LIGHT_ESTIMATE_STATE_NOT_VALID;
}

void ArLightEstimate_getPixelIntensity(const ArSession* /*session*/,
                                       const ArLightEstimate* light_estimate,
                                       float* out_pixel_intensity) {
  *out_pixel_intensity = light_estimate->intensity;
}

void ArLightEstimate_getColorCorrection(const ArSession* /*session*/,
                                        const ArLightEstimate* light_estimate,
                                        float* out_color_correction_4) {
  std::copy(light_estimate->color, light_estimate->color + 4, out_color_correction_4);
}

void ArTrackableList_create(const ArSession* /*session*/, ArTrackableList** out_trackable_list) {
  ++g_observed.objects_open;
  *out_trackable_list = new ArTrackableList_();
}

void ArTrackableList_destroy(ArTrackableList* trackable_list) {
  if (trackable_list == nullptr) return;
  --g_observed.objects_open;
  delete trackable_list;
}

void ArTrackableList_getSize(const ArSession* /*session*/, const ArTrackableList* trackable_list,
                             int32_t* out_size) {
  *out_size = static_cast<int32_t>(trackable_list->items.size());
}

void ArTrackableList_acquireItem(const ArSession* /*session*/,
                                 const ArTrackableList* trackable_list, int32_t index,
                                 ArTrackable** out_trackable) {
  ++g_observed.trackables_held;
  *out_trackable = trackable_list->items[static_cast<std::size_t>(index)];
}

void ArTrackable_getType(const ArSession* /*session*/, const ArTrackable* /*trackable*/,
                         ArTrackableType* out_trackable_type) {
  *out_trackable_type = AR_TRACKABLE_PLANE;
}

void ArTrackable_getTrackingState(const ArSession* session, const ArTrackable* trackable,
                                  ArTrackingState* out_tracking_state) {
  const fa::Plane* p = session->plane(trackable->plane_id);
  *out_tracking_state = p != nullptr ? p->state : AR_TRACKING_STATE_STOPPED;
}

void ArTrackable_release(ArTrackable* trackable) {
  if (trackable != nullptr) --g_observed.trackables_held;
}

void ArPlane_acquireSubsumedBy(const ArSession* session, const ArPlane* plane,
                               ArPlane** out_subsumed_by) {
  *out_subsumed_by = nullptr;
  const fa::Plane* p = session->plane(as_trackable(plane)->plane_id);
  if (p == nullptr || p->subsumed_by < 0) return;
  ++g_observed.trackables_held;
  *out_subsumed_by = ArAsPlane(const_cast<ArSession*>(session)->handle(p->subsumed_by));
}

void ArPlane_getCenterPose(const ArSession* session, const ArPlane* plane, ArPose* out_pose) {
  const fa::Plane* p = session->plane(as_trackable(plane)->plane_id);
  *out_pose = p != nullptr ? pose_of(p->center_to_world) : ArPose_{};
}

void ArPlane_getExtentX(const ArSession* session, const ArPlane* plane, float* out_extent_x) {
  const fa::Plane* p = session->plane(as_trackable(plane)->plane_id);
  *out_extent_x = p != nullptr ? p->extent.x : 0.0f;
}

void ArPlane_getExtentZ(const ArSession* session, const ArPlane* plane, float* out_extent_z) {
  const fa::Plane* p = session->plane(as_trackable(plane)->plane_id);
  *out_extent_z = p != nullptr ? p->extent.y : 0.0f;
}

void ArPlane_isPoseInPolygon(const ArSession* session, const ArPlane* plane, const ArPose* pose,
                             int32_t* out_pose_in_polygon) {
  *out_pose_in_polygon = 0;
  const fa::Plane* p = session->plane(as_trackable(plane)->plane_id);
  if (p == nullptr) return;
  const glm::vec3 local =
      glm::vec3(glm::inverse(p->center_to_world) * glm::vec4(pose->translation, 1.0f));
  // The fake's polygon is the extent rectangle.
  *out_pose_in_polygon =
      std::abs(local.x) <= 0.5f * p->extent.x && std::abs(local.z) <= 0.5f * p->extent.y ? 1 : 0;
}

void ArHitResultList_create(const ArSession* /*session*/, ArHitResultList** out_hit_result_list) {
  ++g_observed.objects_open;
  *out_hit_result_list = new ArHitResultList_();
}

void ArHitResultList_destroy(ArHitResultList* hit_result_list) {
  if (hit_result_list == nullptr) return;
  --g_observed.objects_open;
  delete hit_result_list;
}

void ArHitResultList_getSize(const ArSession* /*session*/, const ArHitResultList* hit_result_list,
                             int32_t* out_size) {
  *out_size = static_cast<int32_t>(hit_result_list->hits.size());
}

void ArHitResultList_getItem(const ArSession* /*session*/, const ArHitResultList* hit_result_list,
                             int32_t index, ArHitResult* out_hit_result) {
  *out_hit_result = hit_result_list->hits[static_cast<std::size_t>(index)];
}

void ArHitResult_create(const ArSession* /*session*/, ArHitResult** out_hit_result) {
  ++g_observed.objects_open;
  *out_hit_result = new ArHitResult_();
}

void ArHitResult_destroy(ArHitResult* hit_result) {
  if (hit_result == nullptr) return;
  --g_observed.objects_open;
  delete hit_result;
}

void ArHitResult_getDistance(const ArSession* /*session*/, const ArHitResult* hit_result,
                             float* out_distance) {
  *out_distance = hit_result->distance;
}

void ArHitResult_getHitPose(const ArSession* /*session*/, const ArHitResult* hit_result,
                            ArPose* out_pose) {
  *out_pose = hit_result->pose;
}

void ArHitResult_acquireTrackable(const ArSession* /*session*/, const ArHitResult* hit_result,
                                  ArTrackable** out_trackable) {
  *out_trackable = hit_result->trackable;
  if (hit_result->trackable != nullptr) ++g_observed.trackables_held;
}

}  // extern "C"
