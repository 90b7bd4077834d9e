// The Android lifecycle carried out through the ARCore bridge on the fake ARCore API, as the
// shell does it: ARCore installed through the Play Store round trip, the session resumed and
// paused with the activity, frames reaching the camera the core is given, everything released.
#include <ar/arcore_source.h>
#include <arcore_steps.h>
#include <fake_arcore.h>
#include <gtest/gtest.h>
#include <mobile/android_lifecycle.h>

#include <memory>
#include <vector>

using namespace posable;
namespace fa = fake_arcore;
using mobile::Action;
using mobile::ArStage;

namespace {

fa::Device device() {
  fa::Device d;
  d.image = {150.0f, 150.0f, 79.5f, 59.5f, 160, 120};
  d.texture = {600.0f, 600.0f, 319.5f, 239.5f, 640, 480};
  for (int i = 0; i < 8; ++i) {
    fa::Frame f;
    f.timestamp_ns = 5'000'000'000 + i * 33'333'333;
    f.camera_to_world[3] = glm::vec4(0.0f, 1.5f, 0.01f * static_cast<float>(i), 1.0f);
    auto rgba = std::make_shared<std::vector<std::uint8_t>>(160 * 120 * 4, std::uint8_t{128});
    f.rgba = rgba;
    d.frames.push_back(f);
  }
  return d;
}

// The shell's loop: ARCore's steps through the bridge, the core's simulated, the permission as
// the device has it.
struct Shell {
  mobile::AndroidLifecycle lifecycle;
  android::ArcoreSteps arcore{nullptr, nullptr};
  std::unique_ptr<ar::ArcoreSource> camera;  // what the core would hold
  std::vector<std::string> log;
  std::vector<std::string> messages;

  void run(const mobile::Steps& steps) {
    for (const mobile::Step& step : steps) {
      log.emplace_back(mobile::to_string(step.action));
      mobile::Steps next;
      if (arcore.run(step, lifecycle, next)) {
        run(next);
        continue;
      }
      switch (step.action) {
        case Action::MakeContext:
          run(lifecycle.context_made(true));
          break;
        case Action::CreateApp:
        case Action::SurfaceCreated:
          run(lifecycle.app_ready(true));
          break;
        case Action::CheckPermission:
          run(lifecycle.permission(fa::device().camera_permission));
          break;
        case Action::CheckAvailabilityLater:
          run({{Action::CheckAvailability, {}}});
          break;
        case Action::AttachSource:
          camera = arcore.make_source(ar::ImageDelivery::Rgba);
          break;
        case Action::BindCameraTexture:
          arcore.session()->set_camera_texture(7);
          arcore.session()->set_display_geometry(0, 480, 640);
          break;
        case Action::Shutdown:
          camera.reset();
          break;
        case Action::ShowMessage:
          messages.push_back(step.message);
          break;
        default:
          break;
      }
    }
  }
  void launch() {
    run(lifecycle.start());
    run(lifecycle.resume());
    run(lifecycle.window_created());
  }
  void pause_resume() {
    run(lifecycle.pause());
    run(lifecycle.resume());
  }
  // The next new frame from the core's camera, past the camera's start.
  bool frame(ar::CameraFrame& out) {
    for (int i = 0; i < 4 && camera; ++i) {
      if (camera->update(out).status == ar::FrameStatus::NewFrame) return true;
    }
    return false;
  }
};

}  // namespace

TEST(ArcoreSteps, InstallsThroughThePlayStoreThenFramesReachTheCore) {
  fa::Device d = device();
  d.availability = AR_AVAILABILITY_SUPPORTED_NOT_INSTALLED;
  d.checks_before_known = 3;
  fa::install(d);
  {
    Shell shell;
    shell.launch();
    EXPECT_EQ(shell.lifecycle.ar_stage(), ArStage::Installing);
    EXPECT_EQ(fa::observed().install_requests, 1);
    EXPECT_FALSE(shell.camera);
    shell.pause_resume();  // back from the Play Store
    EXPECT_EQ(fa::observed().install_requests, 2);
    ASSERT_EQ(shell.lifecycle.ar_stage(), ArStage::Ready) << shell.messages.size();
    ASSERT_TRUE(shell.camera);
    EXPECT_EQ(fa::observed().sessions_open, 1);
    EXPECT_TRUE(fa::observed().configured);
    EXPECT_EQ(fa::observed().texture_name, 7u);
    EXPECT_TRUE(shell.lifecycle.session_running());

    ar::CameraFrame frame;
    ASSERT_TRUE(shell.frame(frame));
    EXPECT_EQ(frame.image.width, 160);
    EXPECT_EQ(shell.camera->display_rotation(), fa::image_rotation(0));

    // Paused with the activity: no frames; resumed: frames again.
    shell.run(shell.lifecycle.pause());
    EXPECT_FALSE(shell.lifecycle.session_running());
    EXPECT_FALSE(shell.frame(frame));
    shell.run(shell.lifecycle.resume());
    EXPECT_TRUE(shell.frame(frame));

    shell.run(shell.lifecycle.pause());
    shell.run(shell.lifecycle.window_destroyed());
    shell.run(shell.lifecycle.destroy());
    EXPECT_FALSE(shell.camera);
    EXPECT_EQ(shell.arcore.session(), nullptr);
  }
  const fa::Observed& o = fa::observed();
  EXPECT_EQ(o.sessions_open, 0);
  EXPECT_EQ(o.images_held, 0);
  EXPECT_EQ(o.objects_open, 0);
}

TEST(ArcoreSteps, ADeclinedInstallOrABusyCameraIsToldAndTheAppGoesOn) {
  fa::Device d = device();
  d.availability = AR_AVAILABILITY_SUPPORTED_NOT_INSTALLED;
  d.user_declines_install = true;
  fa::install(d);
  {
    Shell shell;
    shell.launch();
    shell.pause_resume();
    EXPECT_EQ(shell.lifecycle.ar_stage(), ArStage::Off);
    ASSERT_EQ(shell.messages.size(), 1u);
    EXPECT_NE(shell.messages[0].find("not installed"), std::string::npos) << shell.messages[0];
    EXPECT_FALSE(shell.camera);
    EXPECT_EQ(fa::observed().sessions_open, 0);
  }

  d = device();
  d.camera_in_use = true;
  fa::install(d);
  Shell shell;
  shell.launch();
  EXPECT_EQ(shell.lifecycle.ar_stage(), ArStage::Ready);
  EXPECT_FALSE(shell.lifecycle.session_running());
  ASSERT_EQ(shell.messages.size(), 1u);
  EXPECT_NE(shell.messages[0].find("camera"), std::string::npos) << shell.messages[0];
  fa::device().camera_in_use = false;
  shell.pause_resume();
  EXPECT_TRUE(shell.lifecycle.session_running());
  shell.run(shell.lifecycle.destroy());
  EXPECT_EQ(fa::observed().sessions_open, 0);
}

TEST(ArcoreSteps, WithoutTheCameraPermissionNoSessionIsMade) {
  fa::Device d = device();
  d.camera_permission = false;
  fa::install(d);
  Shell shell;
  shell.launch();
  // The shell would show the dialog; the person refuses.
  EXPECT_EQ(shell.lifecycle.ar_stage(), ArStage::AskingPermission);
  shell.run(shell.lifecycle.permission(false));
  EXPECT_EQ(shell.lifecycle.ar_stage(), ArStage::Off);
  EXPECT_EQ(fa::observed().sessions_open, 0);
  // Allowed later in the settings: the next resume makes the session.
  fa::device().camera_permission = true;
  shell.pause_resume();
  EXPECT_EQ(shell.lifecycle.ar_stage(), ArStage::Ready);
  EXPECT_TRUE(shell.camera);
  shell.run(shell.lifecycle.destroy());
}
