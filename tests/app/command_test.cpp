// The one list of commands: every name leads back to its command, and each command does what the
// panel's button or the script line says, reporting what it cannot do.
#include <gtest/gtest.h>
#include <scene/import.h>

#include <filesystem>
#include <set>
#include <string>

#include "app_fixture.h"

namespace fs = std::filesystem;
using namespace posable;
using test::AppRun;

namespace {

template <std::size_t I = 0>
void check_names(std::set<std::string>& seen) {
  if constexpr (I < std::variant_size_v<app::Command>) {
    const app::Command command = std::variant_alternative_t<I, app::Command>{};
    const std::string name = app::name_of(command);
    EXPECT_TRUE(seen.insert(name).second) << "two commands are called " << name;
    app::Command found;
    ASSERT_TRUE(app::command_named(name, found)) << name;
    EXPECT_EQ(found.index(), I) << name;
    check_names<I + 1>(seen);
  }
}

float largest_side(const scene::Model& model, float scale) {
  const auto [lo, hi] = model.bounds();
  const glm::vec3 d = (hi - lo) * scale;
  return std::max({d.x, d.y, d.z});
}

}  // namespace

TEST(Commands, EveryNameLeadsBackToItsCommand) {
  std::set<std::string> seen;
  check_names(seen);
  app::Command none;
  EXPECT_FALSE(app::command_named("frobnicate", none));
}

TEST(Commands, ExportsAndScreenshotsGoToNewFilesInTheExportFolder) {
  AppRun run;
  ASSERT_TRUE(run.start("exports"));
  ASSERT_TRUE(run.settle());
  ASSERT_EQ(run.app->command(app::command::Export{}), "");
  ASSERT_EQ(run.app->command(app::command::Export{}), "");
  ASSERT_EQ(run.app->command(app::command::Export{{}, true}), "");
  run.app->session().io().wait_idle();
  const fs::path exports = run.dir / "exports";
  for (const char* name : {"trex-posed.glb", "trex-posed-2.glb", "trex-baked.glb"}) {
    ASSERT_TRUE(fs::exists(exports / name)) << name;
    const scene::LoadResult back = scene::load_model((exports / name).string());
    EXPECT_TRUE(back.ok()) << back.error;
  }
  EXPECT_NE(run.app->message().find("exported"), std::string::npos) << run.app->message();

  // A screenshot with the panel differs from one without it where the panel is.
  run.input.show_ui = true;
  run.frame();
  ASSERT_EQ(run.app->command(app::command::Screenshot{(run.dir / "ui.png").string(), true}), "");
  run.frame();
  ASSERT_EQ(run.app->command(app::command::Screenshot{(run.dir / "bare.png").string(), false}), "");
  run.frame();
  ASSERT_EQ(run.app->command(app::command::Screenshot{}), "");
  run.frame();
  run.app->session().io().wait_idle();
  EXPECT_TRUE(fs::exists(run.dir / "ui.png"));
  EXPECT_TRUE(fs::exists(run.dir / "bare.png"));
  EXPECT_TRUE(fs::exists(exports / "trex.png"));
  EXPECT_NE(fs::file_size(run.dir / "ui.png"), fs::file_size(run.dir / "bare.png"));
}

TEST(Commands, PlaceSizeAndTurnTheModel) {
  AppRun run;
  ASSERT_TRUE(run.start("placement"));
  ASSERT_TRUE(run.settle());
  ASSERT_EQ(run.app->command(app::command::SetSize{0.4f}), "");
  EXPECT_NEAR(largest_side(run.app->session().model(), run.app->session().placement().scale), 0.4f,
              1e-5f);
  ASSERT_EQ(run.app->command(app::command::SetTurn{1.25f}), "");
  EXPECT_FLOAT_EQ(run.app->session().placement().yaw, 1.25f);
  EXPECT_NE(run.app->command(app::command::SetSize{-1.0f}), "");
  // The centre of the view looks at the table: placing there moves the model onto it.
  run.app->command(app::command::Pause{});
  run.frame();
  EXPECT_EQ(run.app->command(app::command::PlaceAt{{320.0f, 240.0f}}), "");
  EXPECT_NEAR(run.app->session().placement().position.y, 0.0f, 1e-5f);
  EXPECT_NE(run.app->command(app::command::PlaceAt{{320.0f, -4000.0f}}), "");
}

TEST(Commands, SayWhatTheyCannotDo) {
  AppRun run;
  ASSERT_TRUE(run.start("refusals"));
  ASSERT_TRUE(run.settle());
  EXPECT_NE(run.app->command(app::command::Seek{2.0}).find("no recorded session"),
            std::string::npos);
  EXPECT_NE(run.app->command(app::command::SetHandleCount{0}), "");
  EXPECT_NE(run.app->command(app::command::OpenModel{}), "");
  // A model that cannot be read leaves the rigged one and says why.
  ASSERT_EQ(run.app->command(app::command::OpenModel{(run.dir / "nothing.glb").string()}), "");
  run.app->session().wait_for_rig(60.0);
  run.frame();
  EXPECT_TRUE(run.app->session().rigged());
  EXPECT_NE(run.app->session().rig_status().message.find("nothing.glb"), std::string::npos);
}
