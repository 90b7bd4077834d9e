#pragma once
// Calls into the app's activity (app/src/main/java/org/posable/PosableActivity.java, a
// NativeActivity with the few things native code cannot do alone: the permission dialog and its
// answer, the document picker, the share sheet, immersive full screen, a toast) and the answers
// it sends back. Every call checks for and clears a Java exception, so none unwinds into C++.
//
// Thread: the glue's thread (attached to the VM here), except the answers, which Java delivers on
// its UI thread into the inbox the glue's thread takes them from.

#include <jni.h>
#include <mobile/inbox.h>
#include <mobile/screen_density.h>

#include <string>
#include <variant>

struct ANativeActivity;
struct ALooper;

namespace posable::android {

/// The activity's answers, from its UI thread.
struct PermissionAnswer {
  bool granted = false;
};
struct ModelPicked {
  int fd = -1;  // open for reading, owned by the receiver; -1: it could not be opened
  std::string name;
};
using ActivityMessage = std::variant<PermissionAnswer, ModelPicked>;

class JniActivity {
 public:
  /// Attaches the calling thread to the VM and registers the activity's native methods, whose
  /// calls are posted to `inbox` and wake `looper`.
  JniActivity(ANativeActivity* activity, ALooper* looper, mobile::Inbox<ActivityMessage>* inbox);
  ~JniActivity();
  JniActivity(const JniActivity&) = delete;
  JniActivity& operator=(const JniActivity&) = delete;

  [[nodiscard]] JNIEnv* env() const { return env_; }
  [[nodiscard]] jobject activity() const { return activity_; }

  bool has_camera_permission();
  void request_camera_permission();
  void pick_model();
  void share(const std::string& path, const char* mime_type);
  void hide_system_bars();
  void show_message(const std::string& text);
  /// Display.getRotation(): android.view.Surface ROTATION_0..270 as 0..3.
  int display_rotation();
  mobile::AndroidDensity density();
  /// The APK's size and time ("size-mtime"): new with each install or update.
  std::string apk_stamp();

 private:
  jmethodID method(const char* name, const char* signature);
  bool cleared();  // true when a Java exception was pending (it is logged and cleared)

  ANativeActivity* native_ = nullptr;
  JNIEnv* env_ = nullptr;
  jobject activity_ = nullptr;
  jclass class_ = nullptr;
};

}  // namespace posable::android
