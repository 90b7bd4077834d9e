// The app core driven as a phone shell drives it, over a camera of the tests' own: it places the
// model on the detected plane, rigs it off the frame thread, poses it by touch, saves on pause,
// survives losing its GL surface and never waits for a file in a frame.
#include <camera/camera.h>
#include <editor/session_file.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <future>

#include "app_fixture.h"

namespace fs = std::filesystem;
using namespace posable;
using test::AppRun;

namespace {

// The handle furthest on screen from every other one, inside the view.
int lonely_handle(const app::FrameReport& report, glm::ivec2 view) {
  int best = -1;
  float best_gap = 0.0f;
  for (std::size_t j = 0; j < report.handle_pixels.size(); ++j) {
    const glm::vec2 p = report.handle_pixels[j];
    if (p.x < 40 || p.y < 40 || p.x > view.x - 40 || p.y > view.y - 40) continue;
    float gap = 1e9f;
    for (std::size_t k = 0; k < report.handle_pixels.size(); ++k) {
      if (k != j) gap = std::min(gap, glm::length(p - report.handle_pixels[k]));
    }
    if (gap > best_gap) {
      best_gap = gap;
      best = static_cast<int>(j);
    }
  }
  return best;
}

// Drags handle `joint` by `delta` pixels over a few frames.
void drag(AppRun& run, int joint, glm::vec2 delta) {
  const glm::vec2 start = run.app->report().handle_pixels[static_cast<std::size_t>(joint)];
  run.app->touch({1, posing::TouchPhase::Began, start, run.time});
  run.frame();
  for (int i = 1; i <= 4; ++i) {
    run.app->touch({1, posing::TouchPhase::Moved, start + delta * (i / 4.0f), run.time});
    run.frame();
  }
  run.app->touch({1, posing::TouchPhase::Ended, start + delta, run.time});
  run.frame();
}

}  // namespace

TEST(App, RunsOnACameraOfThePlatformsOwnAndStandsTheModelOnItsPlane) {
  AppRun run;
  ASSERT_TRUE(run.start("own_source"));
  ASSERT_TRUE(run.settle()) << run.app->session().rig_status().message;
  for (int f = 0; f < 5; ++f) run.frame();
  const app::FrameReport& report = run.app->report();
  EXPECT_EQ(report.tracking, "normal");
  EXPECT_TRUE(report.rigged);
  EXPECT_GE(run.source->updates(), 6);
  EXPECT_EQ(report.source_frame, run.source->updates() - 1);
  // Stood on the table where the middle of the view meets it. The orbiting camera (0.55 m out,
  // 0.33 m up) looks at a point 5 cm above the orbit's axis, so its central ray meets the table
  // that far past the axis, whatever the frame.
  const glm::vec3 standing = run.app->session().placement().position;
  const float out = 0.55f;
  const float up = 0.6f * out;
  const float past_axis = out * up / (up - 0.05f) - out;
  EXPECT_NEAR(standing.y, 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(glm::vec2(standing.x, standing.z)), past_axis, 2e-3f);
  // Every handle lands in the view.
  ASSERT_EQ(report.handle_pixels.size(), run.app->session().model().skeleton.joints.size());
  for (const glm::vec2& p : report.handle_pixels) {
    EXPECT_GT(p.x, 0.0f);
    EXPECT_LT(p.x, 640.0f);
    EXPECT_GT(p.y, 0.0f);
    EXPECT_LT(p.y, 480.0f);
  }
}

TEST(App, PosesByTouchAndSavesWhenItGoesToTheBackground) {
  AppRun run;
  ASSERT_TRUE(run.start("pause"));
  ASSERT_TRUE(run.settle());
  run.app->command(app::command::Pause{});  // still camera while dragging
  const int joint = lonely_handle(run.app->report(), run.input.view_size);
  ASSERT_GE(joint, 0);
  const std::uint64_t version = run.app->report().pose_version;
  drag(run, joint, {30.0f, -20.0f});
  EXPECT_GT(run.app->report().pose_version, version);
  EXPECT_EQ(run.app->report().selected, joint);
  run.app->pause();
  editor::SessionState saved;
  ASSERT_EQ(editor::load_session_file(run.app->state_file(), saved), "");
  EXPECT_EQ(saved.pose, run.app->session().pose());
  const scene::Pose posed = run.app->session().pose();
  run.app->resume();
  run.app->shutdown();
  run.app.reset();

  // The next start resumes the saved session where it was.
  AppRun again;
  app::Options options;
  options.resume = true;
  ASSERT_TRUE(again.start("pause", {640, 480}, options, true));
  ASSERT_TRUE(again.settle());
  EXPECT_EQ(again.app->session().pose(), posed);
}

TEST(App, DrawsAgainAfterItsSurfaceIsLostAndMadeAnew) {
  AppRun run;
  ASSERT_TRUE(run.start("surface"));
  ASSERT_TRUE(run.settle());
  std::vector<std::uint8_t> before;
  ASSERT_EQ(run.app->renderer()->read_offscreen(before), "");

  run.app->surface_lost();
  EXPECT_EQ(run.app->renderer(), nullptr);
  run.frame();  // nothing to draw with, and nothing breaks
  run.context.reset();
  std::string error;
  run.context = render::OffscreenContext::create(render::ContextApi::Gles3, error);
  ASSERT_TRUE(run.context) << error;
  ASSERT_EQ(run.app->surface_created(&render::OffscreenContext::get_proc_address), "");
  ASSERT_EQ(run.app->renderer()->bind_offscreen(run.input.view_size), "");
  run.app->command(app::command::Pause{});
  run.frame();
  std::vector<std::uint8_t> after;
  ASSERT_EQ(run.app->renderer()->read_offscreen(after), "");
  ASSERT_EQ(after.size(), before.size());
  // The model is drawn again: the frame is not just the camera image.
  std::size_t model_pixels = 0;
  for (std::size_t i = 0; i < after.size(); i += 4) {
    if (std::abs(after[i] - 90) > 12 || std::abs(after[i + 1] - 70) > 12) ++model_pixels;
  }
  EXPECT_GT(model_pixels, 2000u);
}

TEST(App, FramesGoOnWhileTheDiskIsStuck) {
  AppRun run;
  ASSERT_TRUE(run.start("stuck"));
  ASSERT_TRUE(run.settle());
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  run.app->session().io().post([gate]() -> editor::IoWorker::Completion {
    gate.wait();
    return nullptr;
  });
  const fs::path exported = run.dir / "exports" / "held.glb";
  ASSERT_EQ(run.app->command(app::command::Export{exported.string(), false}), "");
  ASSERT_EQ(run.app->command(app::command::Screenshot{(run.dir / "held.png").string(), true}), "");
  ASSERT_EQ(run.app->command(app::command::SetTurn{0.5f}), "");  // asks for an autosave
  for (int f = 0; f < 10; ++f) run.frame();  // would hang here if a frame waited for the disk
  EXPECT_FALSE(fs::exists(exported));
  release.set_value();
  run.app->session().io().wait_idle();
  EXPECT_TRUE(fs::exists(exported));
  EXPECT_TRUE(fs::exists(run.dir / "held.png"));
  editor::SessionState saved;
  ASSERT_EQ(editor::load_session_file(run.app->state_file(), saved), "");
  ASSERT_TRUE(saved.placement.has_value());
  EXPECT_FLOAT_EQ(saved.placement->yaw, 0.5f);
}

TEST(App, ReplacesItsCameraAndRefusesAHostWithoutFolders) {
  AppRun run;
  ASSERT_TRUE(run.start("replace"));
  ASSERT_TRUE(run.settle());
  auto other = std::make_unique<test::ScriptedSource>(test::ScriptedSource::orbit(50, 0.8f, 1.0f));
  test::ScriptedSource* raw = other.get();
  run.app->set_source(std::move(other));
  run.frame();
  run.frame();
  EXPECT_EQ(raw->updates(), 2);

  std::string error;
  app::Host host;
  host.get_proc = &render::OffscreenContext::get_proc_address;
  EXPECT_EQ(app::App::create(std::move(host), {}, error), nullptr);
  EXPECT_NE(error.find("folder"), std::string::npos) << error;
}

// In placement mode a finger drags the model over the table, and two pinch it to twice its size
// and twist it; one autosave follows each gesture, none comes during it.
TEST(App, PlacesScalesAndTurnsTheModelByHand) {
  AppRun run;
  ASSERT_TRUE(run.start("placing"));
  ASSERT_TRUE(run.settle());
  run.app->command(app::command::Pause{});
  run.frame();
  ASSERT_EQ(run.app->command(app::command::SetPlacementTool{true}), "");
  const editor::Placement before = run.app->session().placement();
  run.app->session().io().wait_idle();
  const std::uint64_t saves = run.app->session().autosave_count();

  // Drag: the model follows the ground under the finger.
  camera::Camera cam;  // the paused frame's, as the scripted source gives it
  cam.camera_to_world = run.app->session().view_state().camera_to_world;
  cam.intrinsics = {520.0f, 520.0f, 319.5f, 239.5f, 640, 480};
  cam.display.view_size = run.input.view_size;
  const glm::vec2 from = glm::vec2(camera::project_to_view(cam, before.position));
  const glm::vec2 to = from + glm::vec2(60.0f, 25.0f);
  run.app->touch({1, posing::TouchPhase::Began, from, run.time});
  run.frame();
  for (int i = 1; i <= 3; ++i) {
    run.app->touch({1, posing::TouchPhase::Moved, from + (to - from) * (i / 3.0f), run.time});
    run.frame();
  }
  run.app->session().io().wait_idle();
  EXPECT_EQ(run.app->session().autosave_count(), saves) << "saved during the gesture";
  run.app->touch({1, posing::TouchPhase::Ended, to, run.time});
  run.frame();
  run.app->session().io().wait_idle();
  EXPECT_EQ(run.app->session().autosave_count(), saves + 1);
  const glm::vec3 moved = run.app->session().placement().position;
  EXPECT_LT(glm::length(glm::vec2(camera::project_to_view(cam, moved)) - to), 0.5f);
  EXPECT_NEAR(moved.y, before.position.y, 1e-5f);

  // Pinch out to twice the fingers' distance and twist them 40 degrees counter-clockwise.
  const glm::vec2 c(320.0f, 240.0f);
  const float a = glm::radians(40.0f);
  run.app->touch({2, posing::TouchPhase::Began, c - glm::vec2(50, 0), run.time});
  run.app->touch({3, posing::TouchPhase::Began, c + glm::vec2(50, 0), run.time});
  run.frame();
  const glm::vec2 arm = 100.0f * glm::vec2(std::cos(a), -std::sin(a));
  run.app->touch({2, posing::TouchPhase::Moved, c - arm, run.time});
  run.app->touch({3, posing::TouchPhase::Moved, c + arm, run.time});
  run.frame();
  run.app->touch({2, posing::TouchPhase::Ended, c - arm, run.time});
  run.app->touch({3, posing::TouchPhase::Ended, c + arm, run.time});
  run.frame();
  const editor::Placement after = run.app->session().placement();
  EXPECT_NEAR(after.scale / before.scale, 2.0f, 1e-4f);
  // The camera looks down at the table, so counter-clockwise on screen is so from above too.
  EXPECT_NEAR(after.yaw - before.yaw, a, 1e-4f);
  EXPECT_EQ(after.position, moved);
}

// The bundled model over a camera 55 cm away stands at a size that leaves room around it.
TEST(App, FirstPlacementFitsTheModelToTheView) {
  AppRun run;
  ASSERT_TRUE(run.start("fit"));
  ASSERT_TRUE(run.settle());
  for (int f = 0; f < 3; ++f) run.frame();
  const glm::vec4 r = run.app->report().model_rect;
  ASSERT_TRUE(run.app->report().model_shown);
  EXPECT_GT(r.x, 0.0f);
  EXPECT_GT(r.y, 0.0f);
  EXPECT_LT(r.z, 640.0f);
  EXPECT_LT(r.w, 480.0f);
  const float longest = std::max(r.z - r.x, r.w - r.y);
  EXPECT_GT(longest, 0.15f * 480.0f) << "too small to see";
  EXPECT_LT(longest, 0.7f * 480.0f) << "no room around it";
}
