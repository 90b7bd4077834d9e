// What the panel says about a rig: words a person can act on, not the solver's counts.
#include "advice.h"

#include <gtest/gtest.h>

using namespace posable;

TEST(Advice, SaysWhatToDoAboutAPoorlyReachedSurface) {
  editor::RigStatus status;
  status.phase = editor::RigPhase::Ready;
  status.welded_vertices = 6000;
  status.report.requested_handles = 24;
  status.report.handles = 24;
  status.report.weights.unseen_vertices = 228;
  const std::string advice = app::rig_advice(status);
  EXPECT_NE(advice.find("4% of the surface"), std::string::npos) << advice;
  EXPECT_NE(advice.find("more handles may help"), std::string::npos) << advice;
  EXPECT_EQ(advice.find("vertices"), std::string::npos) << "internals leaked: " << advice;

  status.report.weights.unseen_vertices = 3;  // too few to mention
  EXPECT_EQ(app::rig_advice(status), "");
  status.report.handles = 11;
  EXPECT_EQ(app::rig_advice(status), "This model takes 11 handles at most. ");
}

TEST(Advice, PassesFailuresOnAndSaysNothingWhileWorking) {
  editor::RigStatus status;
  status.phase = editor::RigPhase::Failed;
  status.message = "model.obj: the model has no triangles";
  EXPECT_EQ(app::rig_advice(status), status.message);
  status.phase = editor::RigPhase::Rigging;
  EXPECT_EQ(app::rig_advice(status), "");
  status.phase = editor::RigPhase::Cancelled;
  EXPECT_NE(app::rig_advice(status).find("last rig stays"), std::string::npos);
}
