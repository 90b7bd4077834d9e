#include "arcore_steps.h"

#include <utility>

namespace posable::android {

using mobile::Action;
using mobile::InstallOutcome;

mobile::ArcoreCheck to_check(ar::ArcoreAvailability availability) {
  switch (availability) {
    case ar::ArcoreAvailability::Supported:
      return mobile::ArcoreCheck::Supported;
    case ar::ArcoreAvailability::NeedsInstall:
      return mobile::ArcoreCheck::NeedsInstall;
    case ar::ArcoreAvailability::Checking:
      return mobile::ArcoreCheck::Checking;
    case ar::ArcoreAvailability::Unsupported:
      return mobile::ArcoreCheck::Unsupported;
    case ar::ArcoreAvailability::Unknown:
      return mobile::ArcoreCheck::Unknown;
  }
  return mobile::ArcoreCheck::Unknown;
}

bool ArcoreSteps::run(const mobile::Step& step, mobile::AndroidLifecycle& lifecycle,
                      mobile::Steps& next) {
  const auto append = [&next](mobile::Steps more) {
    for (mobile::Step& s : more) next.push_back(std::move(s));
  };
  switch (step.action) {
    case Action::CheckAvailability:
      append(lifecycle.availability(to_check(ar::arcore_availability(env_, activity_))));
      return true;
    case Action::RequestInstall:
    case Action::ConfirmInstall: {
      const auto install =
          ar::request_arcore_install(env_, activity_, step.action == Action::RequestInstall);
      if (!install) {
        append(lifecycle.install(InstallOutcome::Failed, install.message()));
      } else {
        append(lifecycle.install(install.value() == ar::ArcoreInstall::Installed
                                     ? InstallOutcome::Installed
                                     : InstallOutcome::Requested));
      }
      return true;
    }
    case Action::CreateSession: {
      auto created = ar::ArcoreSession::create(env_, activity_);
      if (created) session_ = std::move(created.value());
      append(lifecycle.session_created(created.ok(), created.message()));
      return true;
    }
    case Action::ResumeSession: {
      const ar::Status status =
          session_ ? session_->resume() : ar::Status::failure("ARCore resume: no session");
      append(lifecycle.session_resumed(status.ok(), status.message()));
      return true;
    }
    case Action::PauseSession:
      if (session_) (void)session_->pause();
      return true;
    case Action::DestroySession:
      session_.reset();
      return true;
    default:
      return false;
  }
}

std::unique_ptr<ar::ArcoreSource> ArcoreSteps::make_source(ar::ImageDelivery image) const {
  if (!session_) return nullptr;
  return ar::ArcoreSource::create(session_->handle(), image);
}

}  // namespace posable::android
