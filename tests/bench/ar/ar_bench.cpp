// Replay and marker tracking speed on one core, printed as a table of medians.
//
//   ar_bench [frames]
//
// Generates its clips at start (a 1080p and a 720p hand-held session over the table photo with
// the board), so nothing large is stored. Targets: replay of 1080p stays ahead of 30 fps (decode,
// colour conversion into an RGBA8 upload-ready buffer); marker tracking at 720p reaches 30 fps.
#include <ar/marker_source.h>
#include <ar/replay_source.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "session_generator.h"

namespace {

namespace fs = std::filesystem;
using namespace posable::ar;
using Clock = std::chrono::steady_clock;

struct Row {
  std::string name;
  std::size_t frames = 0;
  double median_ms = 0.0;
  double target_fps = 0.0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Milliseconds per update() that delivered a new frame.
std::vector<double> time_updates(PoseSource& source) {
  std::vector<double> ms;
  CameraFrame frame;
  for (;;) {
    const auto start = Clock::now();
    const Update u = source.update(frame);
    const auto end = Clock::now();
    if (u.status != FrameStatus::NewFrame) break;
    ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
  }
  return ms;
}

testing::GeneratedSession generate(const std::string& name, int width, int height, float focal,
                                   int frames, bool mjpeg) {
  testing::GeneratorOptions o;
  o.width = width;
  o.height = height;
  o.focal = focal;
  o.frames = frames;
  o.mjpeg = mjpeg;
  o.supersample = 1;
  auto g =
      testing::generate_session(testing::fresh_temp_folder(name),
                                fs::path(POSABLE_TEST_DATA) / "wood_table_worn_diff_1k.jpg", o);
  if (!g) {
    std::fprintf(stderr, "ar_bench: %s\n", g.message().c_str());
    std::exit(1);
  }
  return g.value();
}

Row replay_row(const std::string& name, const fs::path& folder, PixelFormat format) {
  auto source = ReplaySource::open(folder, {format, false, false});
  if (!source) {
    std::fprintf(stderr, "ar_bench: %s\n", source.message().c_str());
    std::exit(1);
  }
  const auto ms = time_updates(*source.value());
  return {name, ms.size(), median(ms), 30.0};
}

Row marker_row(const std::string& name, const fs::path& video, const MarkerOptions& options) {
  auto source = MarkerSource::open_video(video, options);
  if (!source) {
    std::fprintf(stderr, "ar_bench: %s\n", source.message().c_str());
    std::exit(1);
  }
  const auto ms = time_updates(*source.value());
  return {name, ms.size(), median(ms), 30.0};
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 90;
  // One core: pin the process (FFmpeg's decoder threads included) and OpenCV's own pool.
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(sched_getcpu(), &one);
  const bool pinned = sched_setaffinity(0, sizeof(one), &one) == 0;
  cv::setNumThreads(1);

  std::printf("generating clips (%d frames each)...\n", frames);
  const auto hd = generate("bench_1080p", 1920, 1080, 1500.0f, frames, false);
  const auto hd_mjpeg = generate("bench_1080p_mjpeg", 1920, 1080, 1500.0f, frames, true);
  const auto p720 = generate("bench_720p", 1280, 720, 1000.0f, frames, false);

  std::vector<Row> rows;
  rows.push_back(replay_row("replay 1080p MPEG-4 -> RGBA8", hd.folder, PixelFormat::Rgba8));
  rows.push_back(replay_row("replay 1080p MPEG-4 -> RGB8", hd.folder, PixelFormat::Rgb8));
  rows.push_back(replay_row("replay 1080p MJPEG -> RGBA8", hd_mjpeg.folder, PixelFormat::Rgba8));

  MarkerOptions marker;
  marker.board = p720.board;
  marker.calibration = p720.calibration;
  rows.push_back(marker_row("marker 720p (detect+PnP+RGBA8)", p720.folder / "video.mp4", marker));
  marker.smoothing = false;
  rows.push_back(marker_row("marker 720p, no smoothing", p720.folder / "video.mp4", marker));

  const fs::path real = fs::path(POSABLE_TEST_DATA) / "sessions" / "aruco_chessboard";
  auto calibration = read_calibration(real / "intrinsics.yml");
  auto board = read_marker_board(real / "chessboardinfo_meters.yml",
                                 dictionary_from_name("DICT_ARUCO_ORIGINAL"));
  if (calibration && board) {
    MarkerOptions o;
    o.calibration = calibration.value();
    o.board = board.value();
    rows.push_back(marker_row("marker 480p real video (+undistort)", real / "chessboard.avi", o));
  }

  std::printf("\n%s, one core%s\n", "ar_bench", pinned ? "" : " (pinning failed: all cores)");
  std::printf("| %-36s | %6s | %9s | %8s | %6s |\n", "case", "frames", "median ms", "fps",
              "target");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(38, '-').c_str(), std::string(8, '-').c_str(),
              std::string(11, '-').c_str(), std::string(10, '-').c_str(),
              std::string(8, '-').c_str());
  for (const Row& r : rows) {
    const double fps = r.median_ms > 0.0 ? 1000.0 / r.median_ms : 0.0;
    std::printf("| %-36s | %6zu | %9.2f | %8.1f | %4s%2.0f |\n", r.name.c_str(), r.frames,
                r.median_ms, fps, fps >= r.target_fps ? "ok " : "LOW", r.target_fps);
  }
  return 0;
}
