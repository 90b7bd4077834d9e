#include "jni_activity.h"

#include <android/log.h>
#include <android/looper.h>
#include <android/native_activity.h>
#include <unistd.h>

#include <mutex>

namespace posable::android {
namespace {

// Where the activity's native methods deliver, while a shell is there to take them.
std::mutex g_mutex;
mobile::Inbox<ActivityMessage>* g_inbox = nullptr;
ALooper* g_looper = nullptr;

void deliver(ActivityMessage message) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_inbox == nullptr) {
    if (const auto* picked = std::get_if<ModelPicked>(&message); picked && picked->fd >= 0) {
      ::close(picked->fd);
    }
    return;
  }
  g_inbox->post(std::move(message));
  ALooper_wake(g_looper);
}

void native_permission_result(JNIEnv* /*env*/, jobject /*activity*/, jboolean granted) {
  deliver(PermissionAnswer{granted == JNI_TRUE});
}

void native_model_picked(JNIEnv* env, jobject /*activity*/, jint fd, jstring name) {
  ModelPicked picked;
  picked.fd = fd;
  if (name != nullptr) {
    const char* chars = env->GetStringUTFChars(name, nullptr);
    if (chars != nullptr) {
      picked.name = chars;
      env->ReleaseStringUTFChars(name, chars);
    }
  }
  deliver(std::move(picked));
}

std::string to_string(JNIEnv* env, jstring s) {
  if (s == nullptr) return {};
  std::string out;
  if (const char* chars = env->GetStringUTFChars(s, nullptr)) {
    out = chars;
    env->ReleaseStringUTFChars(s, chars);
  }
  env->DeleteLocalRef(s);
  return out;
}

}  // namespace

JniActivity::JniActivity(ANativeActivity* activity, ALooper* looper,
                         mobile::Inbox<ActivityMessage>* inbox)
    : native_(activity), activity_(activity->clazz) {
  activity->vm->AttachCurrentThread(&env_, nullptr);
  // The activity's own class: FindClass on this thread would search the system's class loader.
  class_ = static_cast<jclass>(env_->NewGlobalRef(env_->GetObjectClass(activity_)));
  const JNINativeMethod natives[] = {
      {"nativePermissionResult", "(Z)V", reinterpret_cast<void*>(&native_permission_result)},
      {"nativeModelPicked", "(ILjava/lang/String;)V",
       reinterpret_cast<void*>(&native_model_picked)},
  };
  env_->RegisterNatives(class_, natives, 2);
  cleared();
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_inbox = inbox;
  g_looper = looper;
}

JniActivity::~JniActivity() {
  {
    const std::lock_guard<std::mutex> lock(g_mutex);
    g_inbox = nullptr;
    g_looper = nullptr;
  }
  env_->DeleteGlobalRef(class_);
  native_->vm->DetachCurrentThread();
}

bool JniActivity::cleared() {
  if (env_->ExceptionCheck() != JNI_TRUE) return false;
  env_->ExceptionDescribe();
  env_->ExceptionClear();
  return true;
}

jmethodID JniActivity::method(const char* name, const char* signature) {
  jmethodID id = env_->GetMethodID(class_, name, signature);
  if (cleared() || id == nullptr) {
    __android_log_print(ANDROID_LOG_ERROR, "posable", "the activity has no %s%s", name, signature);
    return nullptr;
  }
  return id;
}

bool JniActivity::has_camera_permission() {
  jmethodID m = method("hasCameraPermission", "()Z");
  if (m == nullptr) return false;
  const jboolean granted = env_->CallBooleanMethod(activity_, m);
  return !cleared() && granted == JNI_TRUE;
}

void JniActivity::request_camera_permission() {
  if (jmethodID m = method("requestCameraPermission", "()V")) {
    env_->CallVoidMethod(activity_, m);
    cleared();
  }
}

void JniActivity::pick_model() {
  if (jmethodID m = method("pickModel", "()V")) {
    env_->CallVoidMethod(activity_, m);
    cleared();
  }
}

void JniActivity::share(const std::string& path, const char* mime_type) {
  jmethodID m = method("share", "(Ljava/lang/String;Ljava/lang/String;)V");
  if (m == nullptr) return;
  jstring p = env_->NewStringUTF(path.c_str());
  jstring t = env_->NewStringUTF(mime_type);
  env_->CallVoidMethod(activity_, m, p, t);
  cleared();
  env_->DeleteLocalRef(p);
  env_->DeleteLocalRef(t);
}

void JniActivity::hide_system_bars() {
  if (jmethodID m = method("hideSystemBars", "()V")) {
    env_->CallVoidMethod(activity_, m);
    cleared();
  }
}

void JniActivity::show_message(const std::string& text) {
  jmethodID m = method("showMessage", "(Ljava/lang/String;)V");
  if (m == nullptr) return;
  jstring s = env_->NewStringUTF(text.c_str());
  env_->CallVoidMethod(activity_, m, s);
  cleared();
  env_->DeleteLocalRef(s);
}

int JniActivity::display_rotation() {
  jmethodID m = method("displayRotation", "()I");
  if (m == nullptr) return 0;
  const jint rotation = env_->CallIntMethod(activity_, m);
  return cleared() ? 0 : rotation;
}

mobile::AndroidDensity JniActivity::density() {
  mobile::AndroidDensity d;
  jmethodID m = method("displayDensity", "()[F");
  if (m == nullptr) return d;
  auto values = static_cast<jfloatArray>(env_->CallObjectMethod(activity_, m));
  if (cleared() || values == nullptr) return d;
  jfloat v[4] = {};
  if (env_->GetArrayLength(values) == 4) env_->GetFloatArrayRegion(values, 0, 4, v);
  env_->DeleteLocalRef(values);
  d.xdpi = v[0];
  d.ydpi = v[1];
  d.density_dpi = static_cast<int>(v[2]);
  d.stable_density_dpi = static_cast<int>(v[3]);
  return d;
}

std::string JniActivity::apk_stamp() {
  jmethodID m = method("apkStamp", "()Ljava/lang/String;");
  if (m == nullptr) return {};
  auto s = static_cast<jstring>(env_->CallObjectMethod(activity_, m));
  if (cleared()) return {};
  return to_string(env_, s);
}

}  // namespace posable::android
