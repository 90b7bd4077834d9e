// The Android app: NativeActivity's glue thread runs the app core. This file stays thin: it turns
// the glue's commands, the touches and the activity's answers into calls of the lifecycle
// (mobile/android_lifecycle.h) and carries out the steps that come back with EGL, JNI, the ARCore
// bridge (arcore_steps.h) and the app core. Everything it decides is decided there, and tested on
// the desktop.
#include <GLES3/gl3.h>
#include <android/input.h>
#include <android/log.h>
#include <android/looper.h>
#include <android_native_app_glue.h>
#include <app/app.h>
#include <mobile/android_lifecycle.h>
#include <mobile/android_touches.h>
#include <mobile/bundled_assets.h>
#include <mobile/exports.h>
#include <mobile/inbox.h>
#include <mobile/phone_folders.h>
#include <mobile/phone_panel.h>
#include <mobile/picked_file.h>
#include <mobile/screen_density.h>
#include <mobile/view_geometry.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "apk_assets.h"
#include "arcore_steps.h"
#include "egl_window.h"
#include "jni_activity.h"

namespace posable::android {
namespace {

using mobile::Action;
using mobile::AndroidMotionAction;

// The plain C++ side names android/input.h's values itself.
static_assert(static_cast<int>(AndroidMotionAction::Down) == AMOTION_EVENT_ACTION_DOWN);
static_assert(static_cast<int>(AndroidMotionAction::Up) == AMOTION_EVENT_ACTION_UP);
static_assert(static_cast<int>(AndroidMotionAction::Move) == AMOTION_EVENT_ACTION_MOVE);
static_assert(static_cast<int>(AndroidMotionAction::Cancel) == AMOTION_EVENT_ACTION_CANCEL);
static_assert(static_cast<int>(AndroidMotionAction::PointerDown) ==
              AMOTION_EVENT_ACTION_POINTER_DOWN);
static_assert(static_cast<int>(AndroidMotionAction::PointerUp) == AMOTION_EVENT_ACTION_POINTER_UP);
static_assert(static_cast<int>(AndroidMotionAction::HoverExit) == AMOTION_EVENT_ACTION_HOVER_EXIT);
static_assert(AMOTION_EVENT_ACTION_MASK == 0xff && AMOTION_EVENT_ACTION_POINTER_INDEX_SHIFT == 8);

const std::string bundled_folders[] = {"models", "fonts"};

// GL_TEXTURE_EXTERNAL_OES (OES_EGL_image_external), the texture target ARCore renders into.
constexpr GLenum texture_external_oes = 0x8D65;

double now_seconds() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void log_line(const std::string& text) {
  __android_log_print(ANDROID_LOG_INFO, "posable", "%s", text.c_str());
}

// A picked document, copied into the app's folder off the glue's thread.
struct Copied {
  std::string path;
  std::string error;
};

class Shell {
 public:
  explicit Shell(android_app* glue);
  ~Shell();
  Shell(const Shell&) = delete;
  Shell& operator=(const Shell&) = delete;

  void command(std::int32_t cmd);
  bool input(const AInputEvent* event);
  /// Once per turn of the loop: the activity's answers, a due availability check, a frame.
  void turn();
  /// How long the loop may sleep waiting for events (ms; -1: until one comes).
  [[nodiscard]] int wait_ms() const;

 private:
  void run(const mobile::Steps& steps);
  void run_one(const mobile::Step& step);
  void create_app();
  void draw();
  void make_camera_texture();
  void save_state();
  void share_last_export();
  void take_messages();
  void touch(const std::vector<posing::TouchEvent>& events);
  void tell(const std::string& message);

  android_app* glue_;
  mobile::Inbox<ActivityMessage> inbox_;
  mobile::Inbox<Copied> copies_;
  JniActivity jni_;
  mobile::AndroidLifecycle lifecycle_;
  ArcoreSteps arcore_;
  EglWindow egl_;
  mobile::AndroidTouches touches_;
  mobile::PhoneFolders folders_;
  std::string start_problem_;  // told once the app can show it
  std::unique_ptr<app::App> app_;
  ar::ArcoreSource* camera_ = nullptr;  // owned by app_
  GLuint camera_texture_ = 0;
  float pixels_per_mm_ = 4.0f;
  int surface_rotation_ = 0;
  glm::ivec3 geometry_{-1};  // rotation, width, height as last told to ARCore
  double availability_at_ = -1.0;
  bool ar_requested_ = false;
  std::vector<std::string> to_open_;  // copied models waiting for the app
  std::thread copier_;
};

std::vector<std::uint8_t> saved_bytes(const android_app* glue) {
  if (glue->savedState == nullptr) return {};
  const auto* bytes = static_cast<const std::uint8_t*>(glue->savedState);
  return std::vector<std::uint8_t>(bytes, bytes + glue->savedStateSize);
}

Shell::Shell(android_app* glue)
    : glue_(glue),
      jni_(glue->activity, glue->looper, &inbox_),
      lifecycle_(saved_bytes(glue)),
      arcore_(jni_.env(), jni_.activity()),
      folders_(mobile::folders_under(glue->activity->internalDataPath)) {
  // The bundled models and font, out of the APK once per install; a few hundred kilobytes.
  ApkAssets apk(glue->activity->assetManager);
  start_problem_ = mobile::make_folders(folders_);
  if (std::string e =
          mobile::extract_assets(apk, bundled_folders, folders_.assets, jni_.apk_stamp());
      !e.empty()) {
    start_problem_ = e;
  }
  pixels_per_mm_ = mobile::android_pixels_per_mm(jni_.density());
  surface_rotation_ = jni_.display_rotation();
}

Shell::~Shell() {
  run(lifecycle_.destroy());
  if (copier_.joinable()) copier_.join();
}

void Shell::command(std::int32_t cmd) {
  switch (cmd) {
    case APP_CMD_START:
      run(lifecycle_.start());
      break;
    case APP_CMD_RESUME:
      run(lifecycle_.resume());
      break;
    case APP_CMD_PAUSE:
      run(lifecycle_.pause());
      break;
    case APP_CMD_STOP:
      run(lifecycle_.stop());
      break;
    case APP_CMD_INIT_WINDOW:
      run(lifecycle_.window_created());
      break;
    case APP_CMD_TERM_WINDOW: {
      std::vector<posing::TouchEvent> cancelled;
      touches_.cancel_all(now_seconds(), cancelled);
      touch(cancelled);
      run(lifecycle_.window_destroyed());
      break;
    }
    case APP_CMD_GAINED_FOCUS:
      run(lifecycle_.focus_changed(true));
      break;
    case APP_CMD_LOST_FOCUS:
      run(lifecycle_.focus_changed(false));
      break;
    case APP_CMD_SAVE_STATE:
      run(lifecycle_.save_state());
      break;
    case APP_CMD_DESTROY:
      run(lifecycle_.destroy());
      break;
    case APP_CMD_CONFIG_CHANGED:
      // A turn of the phone or a new density (display size setting, another screen).
      surface_rotation_ = jni_.display_rotation();
      pixels_per_mm_ = mobile::android_pixels_per_mm(jni_.density());
      break;
    case APP_CMD_LOW_MEMORY:
      log_line("the system is low on memory");
      break;
    default:
      break;  // window resized or redrawn, content rect: read at every frame
  }
}

void Shell::run(const mobile::Steps& steps) {
  for (const mobile::Step& step : steps) run_one(step);
}

void Shell::run_one(const mobile::Step& step) {
  mobile::Steps next;
  if (arcore_.run(step, lifecycle_, next)) {
    run(next);
    return;
  }
  switch (step.action) {
    case Action::MakeContext: {
      std::string error;
      const bool ok = glue_->window != nullptr && egl_.make(glue_->window, error);
      run(lifecycle_.context_made(ok, error));
      break;
    }
    case Action::DropContext:
      egl_.drop();
      camera_texture_ = 0;
      break;
    case Action::CreateApp:
      create_app();
      break;
    case Action::SurfaceCreated: {
      const std::string error = app_->surface_created(&EglWindow::get_proc);
      run(lifecycle_.app_ready(error.empty(), error));
      break;
    }
    case Action::SurfaceLost:
      app_->surface_lost();
      camera_texture_ = 0;  // went with the context
      break;
    case Action::PauseApp: {
      std::vector<posing::TouchEvent> cancelled;
      touches_.cancel_all(now_seconds(), cancelled);
      touch(cancelled);
      app_->pause();
      break;
    }
    case Action::ResumeApp:
      app_->resume();
      break;
    case Action::Shutdown:
      app_->shutdown();
      app_.reset();
      camera_ = nullptr;
      break;
    case Action::SaveState:
      save_state();
      break;
    case Action::HideSystemBars:
      jni_.hide_system_bars();
      break;
    case Action::CheckPermission:
      run(lifecycle_.permission(jni_.has_camera_permission()));
      break;
    case Action::RequestPermission:
      jni_.request_camera_permission();
      break;
    case Action::CheckAvailabilityLater:
      availability_at_ = now_seconds() + 0.2;
      break;
    case Action::BindCameraTexture:
      make_camera_texture();
      break;
    case Action::AttachSource: {
      // The camera texture ARCore writes, at the display's resolution, sampled by the renderer
      // with nothing copied; where the context cannot sample external textures, the CPU image's
      // YCbCr planes (smaller), which the renderer turns into RGB in its shader.
      const bool texture =
          app_->renderer() != nullptr && app_->renderer()->can_draw_camera_texture();
      std::unique_ptr<ar::ArcoreSource> source =
          arcore_.make_source(texture ? ar::ImageDelivery::None : ar::ImageDelivery::Yuv);
      camera_ = source.get();
      app_->set_source(std::move(source));
      geometry_ = glm::ivec3(-1);
      break;
    }
    case Action::ShowMessage:
      tell(step.message);
      break;
    default:
      break;  // ARCore's, done above
  }
}

void Shell::create_app() {
  app::Host host = mobile::phone_host(folders_, &EglWindow::get_proc);
  mobile::PhonePanel panel;
  panel.pick_model = [this] { jni_.pick_model(); };
  panel.share_last_export = [this] { share_last_export(); };
  panel.offer_ar = [this] { return lifecycle_.offer_ar(); };
  // Not from inside the frame: the lifecycle may hand the core its camera.
  panel.use_camera = [this] { ar_requested_ = true; };
  host.extra_panel = mobile::phone_panel(std::move(panel));
  std::string error;
  app_ = app::App::create(std::move(host), mobile::phone_options(folders_), error);
  run(lifecycle_.app_ready(app_ != nullptr, "Posable cannot start: " + error));
  if (app_ && !start_problem_.empty()) tell(start_problem_);
}

void Shell::make_camera_texture() {
  if (arcore_.session() == nullptr) return;
  glGenTextures(1, &camera_texture_);
  glBindTexture(texture_external_oes, camera_texture_);
  glTexParameteri(texture_external_oes, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(texture_external_oes, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(texture_external_oes, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(texture_external_oes, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(texture_external_oes, 0);
  arcore_.session()->set_camera_texture(camera_texture_);
}

void Shell::save_state() {
  const std::vector<std::uint8_t> state = lifecycle_.saved_state();
  // The glue frees it with free() once the activity has it.
  void* copy = std::malloc(state.size());
  if (copy == nullptr) return;
  std::memcpy(copy, state.data(), state.size());
  glue_->savedState = copy;
  glue_->savedStateSize = state.size();
}

void Shell::share_last_export() {
  const std::string path = mobile::newest_export(folders_.exports);
  if (path.empty()) {
    tell("Nothing to share yet: export the model or take a screenshot first.");
    return;
  }
  jni_.share(path, mobile::mime_type(path));
}

void Shell::tell(const std::string& message) {
  log_line(message);
  if (app_) {
    app_->show_message(message);
  } else {
    jni_.show_message(message);
  }
}

void Shell::touch(const std::vector<posing::TouchEvent>& events) {
  if (!app_) return;
  for (const posing::TouchEvent& e : events) app_->touch(e);
}

bool Shell::input(const AInputEvent* event) {
  if (AInputEvent_getType(event) != AINPUT_EVENT_TYPE_MOTION) return false;  // keys: the system's
  mobile::AndroidMotion motion;
  motion.action = AMotionEvent_getAction(event);
  motion.event_time_ns = AMotionEvent_getEventTime(event);
  const std::size_t count = AMotionEvent_getPointerCount(event);
  motion.pointers.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    motion.pointers.push_back({AMotionEvent_getPointerId(event, i),
                               {AMotionEvent_getX(event, i), AMotionEvent_getY(event, i)},
                               AMotionEvent_getTouchMajor(event, i)});
  }
  std::vector<posing::TouchEvent> events;
  const bool fingers = touches_.convert(motion, events);
  touch(events);
  return fingers;
}

void Shell::take_messages() {
  for (ActivityMessage& message : inbox_.take()) {
    if (const auto* answer = std::get_if<PermissionAnswer>(&message)) {
      run(lifecycle_.permission(answer->granted));
    } else if (auto* picked = std::get_if<ModelPicked>(&message)) {
      // A model can be large: copied off this thread, opened when it is in.
      if (copier_.joinable()) copier_.join();
      copier_ = std::thread([this, fd = picked->fd, name = picked->name] {
        Copied copied;
        if (fd < 0) {
          copied.error = "cannot open " + name;
        } else {
          copied.error = mobile::copy_picked_file(fd, name, folders_.picked, copied.path);
          ::close(fd);
        }
        copies_.post(std::move(copied));
        ALooper_wake(glue_->looper);
      });
      tell("copying " + mobile::picked_file_name(picked->name));
    }
  }
  for (Copied& copied : copies_.take()) {
    if (!copied.error.empty()) {
      tell(copied.error);
    } else {
      to_open_.push_back(std::move(copied.path));
    }
  }
  if (app_) {
    for (const std::string& path : to_open_) (void)app_->command(app::command::OpenModel{path});
    to_open_.clear();
  }
}

void Shell::draw() {
  const glm::ivec2 size = egl_.size();
  if (size.x <= 0 || size.y <= 0) return;
  if (ar::ArcoreSession* session = arcore_.session()) {
    const glm::ivec3 geometry(surface_rotation_, size.x, size.y);
    if (geometry != geometry_) {
      session->set_display_geometry(surface_rotation_, size.x, size.y);
      geometry_ = geometry;
    }
  }
  app::FrameInput input;
  input.view_size = size;
  input.time = now_seconds();
  input.pixels_per_mm = pixels_per_mm_;
  input.display_rotation = camera_ != nullptr ? camera_->display_rotation() : 0;
  input.camera_texture = camera_texture_;
  const ARect& r = glue_->contentRect;
  input.safe_area = mobile::android_safe_area(size, {r.left, r.top, r.right, r.bottom});
  app_->frame(input);
  switch (egl_.swap()) {
    case EglWindow::Swap::Shown:
      break;
    case EglWindow::Swap::ContextLost:
      run(lifecycle_.context_lost());
      break;
    case EglWindow::Swap::Failed:
      log_line("eglSwapBuffers failed");
      break;
  }
}

void Shell::turn() {
  take_messages();
  if (availability_at_ >= 0.0 && now_seconds() >= availability_at_) {
    availability_at_ = -1.0;
    run_one({Action::CheckAvailability, {}});
  }
  if (ar_requested_) {
    ar_requested_ = false;
    run(lifecycle_.ar_requested());
  }
  if (lifecycle_.drawing()) draw();
}

int Shell::wait_ms() const {
  if (lifecycle_.drawing()) return 0;
  if (availability_at_ >= 0.0) {
    return std::max(0, static_cast<int>(1000.0 * (availability_at_ - now_seconds())));
  }
  return -1;
}

}  // namespace
}  // namespace posable::android

void android_main(android_app* glue) {
  using posable::android::Shell;
  Shell shell(glue);
  glue->userData = &shell;
  glue->onAppCmd = [](android_app* app, std::int32_t cmd) {
    static_cast<Shell*>(app->userData)->command(cmd);
  };
  glue->onInputEvent = [](android_app* app, AInputEvent* event) -> std::int32_t {
    return static_cast<Shell*>(app->userData)->input(event) ? 1 : 0;
  };
  while (glue->destroyRequested == 0) {
    // Every event that is in, waiting only as long as nothing needs drawing.
    int timeout = shell.wait_ms();
    for (;;) {
      android_poll_source* source = nullptr;
      const int ident =
          ALooper_pollOnce(timeout, nullptr, nullptr, reinterpret_cast<void**>(&source));
      if (ident < 0) break;  // timed out or woken
      if (source != nullptr) source->process(glue, source);
      if (glue->destroyRequested != 0) break;
      timeout = 0;
    }
    if (glue->destroyRequested != 0) break;
    shell.turn();
  }
  glue->userData = nullptr;
}
