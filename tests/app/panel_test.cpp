// The app's panel as a finger meets it: every control at least 9 mm on a phone in portrait and
// landscape, inside the safe area; a touch that lands on it works the control and never poses,
// and one that lands beside it poses as before.
#include <gtest/gtest.h>

#include "app_fixture.h"

using namespace posable;
using test::AppRun;

namespace {

constexpr float phone_ppm = 460.0f / 25.4f;

void phone(AppRun& run, glm::ivec2 size) {
  run.input.view_size = size;
  run.input.pixels_per_mm = phone_ppm;
  run.input.show_ui = true;
  run.input.safe_area = size.y > size.x ? app::SafeArea{141.0f, 0.0f, 102.0f, 0.0f}
                                        : app::SafeArea{0.0f, 141.0f, 63.0f, 141.0f};
  ASSERT_EQ(run.app->renderer()->bind_offscreen(size), "");
}

}  // namespace

TEST(Panel, EveryControlIsAFingertipAndStaysInTheSafeArea) {
  AppRun run;
  ASSERT_TRUE(run.start("sizes"));
  ASSERT_TRUE(run.settle());
  for (const glm::ivec2 size : {glm::ivec2(1170, 2532), glm::ivec2(2532, 1170)}) {
    SCOPED_TRACE(std::to_string(size.x) + "x" + std::to_string(size.y));
    phone(run, size);
    run.frame();
    run.frame();
    const app::FrameReport& report = run.app->report();
    ASSERT_GE(report.ui_controls.size(), 15u);
    const float target = app::touch_target_mm * phone_ppm;
    for (const app::UiControl& c : report.ui_controls) {
      EXPECT_GE(c.rect.z - c.rect.x, target - 0.5f) << c.label;
      EXPECT_GE(c.rect.w - c.rect.y, target - 0.5f) << c.label;
    }
    ASSERT_FALSE(report.ui_windows.empty());
    const app::SafeArea& safe = run.input.safe_area;
    for (const glm::vec4& w : report.ui_windows) {
      EXPECT_GE(w.x, safe.left);
      EXPECT_GE(w.y, safe.top);
      EXPECT_LE(w.z, static_cast<float>(size.x) - safe.right);
      EXPECT_LE(w.w, static_cast<float>(size.y) - safe.bottom);
    }
  }
}

TEST(Panel, ATouchOnAControlWorksItAndNeverPoses) {
  AppRun run;
  ASSERT_TRUE(run.start("routing"));
  ASSERT_TRUE(run.settle());
  run.app->command(app::command::Pause{});
  phone(run, {2532, 1170});
  run.frame();
  run.frame();
  const app::UiControl* turn = run.control("Turn");
  ASSERT_NE(turn, nullptr);
  const std::uint64_t version = run.app->report().pose_version;
  run.tap(test::centre(turn->rect));
  EXPECT_EQ(run.app->session().poser().mode(), posing::DragMode::Rotate);
  EXPECT_EQ(run.app->report().selected, -1) << "the tap reached posing";
  EXPECT_EQ(run.app->report().pose_version, version);

  // A drag along the handle slider changes the count and touches no handle.
  const app::UiControl* slider = run.control("handles");
  ASSERT_NE(slider, nullptr);
  const glm::vec2 from(slider->rect.x + 0.1f * (slider->rect.z - slider->rect.x),
                       test::centre(slider->rect).y);
  const glm::vec2 to(slider->rect.x + 0.9f * (slider->rect.z - slider->rect.x), from.y);
  run.app->touch({4, posing::TouchPhase::Began, from, run.time});
  run.frame();
  for (int i = 1; i <= 5; ++i) {
    run.app->touch({4, posing::TouchPhase::Moved, from + (to - from) * (i / 5.0f), run.time});
    run.frame();
  }
  run.app->touch({4, posing::TouchPhase::Ended, to, run.time});
  run.frame();
  EXPECT_GT(run.app->session().handle_count(), 60);
  EXPECT_EQ(run.app->report().selected, -1) << "the drag reached posing";

  // Beside the panel, a touch on a handle selects it as before.
  ASSERT_TRUE(run.settle());
  run.frame();
  const app::FrameReport& report = run.app->report();
  int outside = -1;
  for (std::size_t j = 0; j < report.handle_pixels.size() && outside < 0; ++j) {
    const glm::vec2 p = report.handle_pixels[j];
    bool on_panel = false;
    for (const glm::vec4& w : report.ui_windows) {
      on_panel |= p.x >= w.x - 60 && p.x < w.z + 60 && p.y >= w.y - 60 && p.y < w.w + 60;
    }
    if (!on_panel && p.x > 0 && p.y > 0 && p.x < 2532 && p.y < 1170) outside = int(j);
  }
  ASSERT_GE(outside, 0);
  run.tap(report.handle_pixels[static_cast<std::size_t>(outside)]);
  EXPECT_GE(run.app->report().selected, 0);
}

TEST(Panel, FoldsAwayToItsFirstRow) {
  AppRun run;
  ASSERT_TRUE(run.start("fold"));
  ASSERT_TRUE(run.settle());
  phone(run, {1170, 2532});
  run.frame();
  run.frame();
  const float open_height =
      run.app->report().ui_windows.front().w - run.app->report().ui_windows.front().y;
  const app::UiControl* hide = run.control("Hide");
  ASSERT_NE(hide, nullptr);
  run.tap(test::centre(hide->rect));
  run.frame();
  ASSERT_NE(run.control("Menu"), nullptr);
  EXPECT_EQ(run.control("handles"), nullptr);
  const float folded =
      run.app->report().ui_windows.front().w - run.app->report().ui_windows.front().y;
  EXPECT_LT(folded, 0.5f * open_height);
}

TEST(Panel, ANewModelStandsWhereThePanelLeavesTheViewFree) {
  // In portrait the open sheet covers the lower half: the model is stood in the upper one.
  AppRun run;
  ASSERT_TRUE(run.start("free_view", {1170, 2532}));
  phone(run, {1170, 2532});
  ASSERT_TRUE(run.settle());
  run.frame();
  const app::FrameReport& report = run.app->report();
  ASSERT_TRUE(report.model_shown);
  ASSERT_FALSE(report.ui_windows.empty());
  const float sheet_top = report.ui_windows.front().y;
  ASSERT_GT(sheet_top, 0.3f * 2532.0f) << "the sheet is not along the bottom";
  const glm::vec4 r = report.model_rect;
  EXPECT_GT(r.x, 0.0f);
  EXPECT_LT(r.z, 1170.0f);
  EXPECT_GT(r.y, run.input.safe_area.top);
  EXPECT_LT(r.w, sheet_top) << "the model stands under the panel";
}
