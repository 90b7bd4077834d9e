#pragma once
// Carries out the Android lifecycle's ARCore steps (mobile/android_lifecycle.h) with the ARCore
// bridge (ar/arcore) and gives the lifecycle the answers. Plain C++ over the bridge: built for
// Android and, with the tests, on the desktop against the fake ARCore API, where tests/mobile
// drives it through the install round trip as the shell does.
//
// Thread: the glue's thread (which has the JNIEnv and the GL context), as the bridge asks.

#include <ar/arcore_session.h>
#include <ar/arcore_source.h>
#include <mobile/android_lifecycle.h>
#include <mobile/lifecycle_step.h>

#include <memory>

namespace posable::android {

class ArcoreSteps {
 public:
  /// `env`: the glue thread's JNIEnv*; `activity`: the activity (a jobject Context).
  ArcoreSteps(void* env, void* activity) : env_(env), activity_(activity) {}

  /// When `step` is one of ARCore's (CheckAvailability, RequestInstall, ConfirmInstall,
  /// CreateSession, ResumeSession, PauseSession, DestroySession), carries it out, appends the
  /// lifecycle's next steps to `next` and returns true; otherwise does nothing and returns false.
  bool run(const mobile::Step& step, mobile::AndroidLifecycle& lifecycle, mobile::Steps& next);

  /// The camera for the core (AttachSource): frames of the session, or null without one. It must
  /// go before the session does (the lifecycle's Shutdown comes before DestroySession).
  [[nodiscard]] std::unique_ptr<ar::ArcoreSource> make_source(ar::ImageDelivery image) const;
  /// Null until CreateSession succeeded and after DestroySession.
  [[nodiscard]] ar::ArcoreSession* session() const { return session_.get(); }

 private:
  void* env_ = nullptr;
  void* activity_ = nullptr;
  std::unique_ptr<ar::ArcoreSession> session_;
};

/// The bridge's availability in the lifecycle's terms.
mobile::ArcoreCheck to_check(ar::ArcoreAvailability availability);

}  // namespace posable::android
