// posable-record: records a desktop camera source into the session format (ar/README.md).
//
//   posable-record --marker VIDEO|CAMERA_INDEX --calibration intrinsics.yml --board board.yml
//                  [--dictionary DICT_ARUCO_ORIGINAL] [--frames N] [--mjpeg] --out SESSION_DIR
//   posable-record --replay SESSION_DIR [--frames N] [--mjpeg] --out SESSION_DIR
#include <ar/marker_source.h>
#include <ar/recorder.h>
#include <ar/replay_source.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: posable-record --marker VIDEO|CAMERA_INDEX --calibration FILE.yml "
               "--board FILE.yml [--dictionary NAME] [--frames N] [--mjpeg] --out DIR\n"
               "       posable-record --replay SESSION_DIR [--frames N] [--mjpeg] --out DIR\n");
  return 2;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace posable::ar;
  std::string marker, replay, calibration, board, out, dictionary = "DICT_ARUCO_ORIGINAL";
  RecordOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& target) {
      if (i + 1 >= argc) return false;
      target = argv[++i];
      return true;
    };
    bool ok = true;
    if (arg == "--marker") {
      ok = value(marker);
    } else if (arg == "--replay") {
      ok = value(replay);
    } else if (arg == "--calibration") {
      ok = value(calibration);
    } else if (arg == "--board") {
      ok = value(board);
    } else if (arg == "--dictionary") {
      ok = value(dictionary);
    } else if (arg == "--out") {
      ok = value(out);
    } else if (arg == "--frames") {
      std::string n;
      ok = value(n) && is_index(n);
      if (ok) options.max_frames = std::atoll(n.c_str());
    } else if (arg == "--mjpeg") {
      options.codec = VideoCodec::Mjpeg;
    } else {
      ok = false;
    }
    if (!ok) return usage();
  }
  if (out.empty() || marker.empty() == replay.empty()) return usage();

  std::unique_ptr<PoseSource> source;
  if (!replay.empty()) {
    auto r = ReplaySource::open(replay, {PixelFormat::Rgb8, false, false});
    if (!r) {
      std::fprintf(stderr, "posable-record: %s\n", r.message().c_str());
      return 1;
    }
    source = std::move(r.value());
  } else {
    if (calibration.empty() || board.empty()) return usage();
    const int dict = dictionary_from_name(dictionary);
    if (dict < 0) {
      std::fprintf(stderr, "posable-record: unknown dictionary %s\n", dictionary.c_str());
      return 1;
    }
    auto c = read_calibration(calibration);
    auto b = read_marker_board(board, dict);
    if (!c || !b) {
      std::fprintf(stderr, "posable-record: %s\n", (!c ? c.message() : b.message()).c_str());
      return 1;
    }
    MarkerOptions mo;
    mo.calibration = c.value();
    mo.board = b.value();
    mo.format = PixelFormat::Rgb8;
    auto m = is_index(marker) ? MarkerSource::open_camera(std::atoi(marker.c_str()), mo)
                              : MarkerSource::open_video(marker, mo);
    if (!m) {
      std::fprintf(stderr, "posable-record: %s\n", m.message().c_str());
      return 1;
    }
    if (is_index(marker) && options.max_frames < 0) options.max_frames = 300;
    source = std::move(m.value());
  }
  auto summary = record_session(*source, out, options);
  if (!summary) {
    std::fprintf(stderr, "posable-record: %s\n", summary.message().c_str());
    return 1;
  }
  std::printf("recorded %lld frames (%lld with a camera pose) into %s\n",
              static_cast<long long>(summary.value().frames),
              static_cast<long long>(summary.value().frames_with_pose), out.c_str());
  return 0;
}
