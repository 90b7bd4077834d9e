#include <ar/conventions.h>
#include <ar/marker_source.h>
#include <gtest/gtest.h>

#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/videoio.hpp>

#include "session_generator.h"

namespace posable::ar {
namespace {

TEST(Generator, SessionReproducesItsOwnVideo) {
  // The board's corners projected with the recorded pose and intrinsics are where a detector
  // finds them in the frame.
  const auto& g = testing::shared_generated_session();
  const glm::dmat4 to_world = board_to_world(g.board);
  std::map<int, std::size_t> index_of;
  for (std::size_t i = 0; i < g.board.ids.size(); ++i) index_of[g.board.ids[i]] = i;
  cv::VideoCapture video((g.folder / "video.avi").string());
  ASSERT_TRUE(video.isOpened());
  auto dictionary = cv::aruco::getPredefinedDictionary(g.board.dictionary);
  auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  parameters->cornerRefinementWinSize = 3;  // inside the one-bit black border
  double worst = 0.0;
  double sum = 0.0;
  int corners_checked = 0;
  int frames_with_markers = 0;
  for (const TimedPose& truth : g.poses) {
    cv::Mat frame;
    ASSERT_TRUE(video.read(frame));
    std::vector<int> ids;
    std::vector<std::vector<cv::Point2f>> found;
    cv::aruco::detectMarkers(frame, dictionary, found, ids, parameters);
    if (ids.size() >= 10) ++frames_with_markers;
    const glm::dmat4 world_to_camera = glm::inverse(truth.camera_to_world);
    for (std::size_t m = 0; m < ids.size(); ++m) {
      ASSERT_TRUE(index_of.count(ids[m])) << "unknown marker " << ids[m];
      const auto& corners = g.board.corners[index_of[ids[m]]];
      for (std::size_t c = 0; c < 4; ++c) {
        const glm::dvec4 world = to_world * glm::dvec4(glm::dvec3(corners[c]), 1.0);
        const glm::vec2 expected =
            camera::project(g.calibration.intrinsics, glm::vec3(world_to_camera * world));
        const double e = std::hypot(found[m][c].x - expected.x, found[m][c].y - expected.y);
        worst = std::max(worst, e);
        sum += e;
        ++corners_checked;
      }
    }
  }
  std::printf("  corners checked %d, mean error %.3f px, worst %.3f px\n", corners_checked,
              sum / corners_checked, worst);
  EXPECT_EQ(frames_with_markers, static_cast<int>(g.poses.size()));
  EXPECT_LE(worst, 1.0);
}

TEST(Generator, PathIsSmoothWithQuickMoves) {
  // Hand-held: mostly slow, with a few fast moments, and no jumps.
  testing::GeneratorOptions o;
  double fastest = 0.0;
  int fast_frames = 0;
  for (int i = 1; i < 120; ++i) {
    const glm::dvec3 a = translation_of(testing::generated_pose((i - 1) / 30.0, o));
    const glm::dvec3 b = translation_of(testing::generated_pose(i / 30.0, o));
    const double speed = glm::length(b - a) * 30.0;
    fastest = std::max(fastest, speed);
    if (speed > 0.3) ++fast_frames;
  }
  EXPECT_GT(fastest, 0.4);
  EXPECT_LT(fastest, 1.5);
  EXPECT_GE(fast_frames, 2);
  EXPECT_LE(fast_frames, 20);
}

}  // namespace
}  // namespace posable::ar
