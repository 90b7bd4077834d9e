#include "session_generator.h"

#include <ar/conventions.h>
#include <ar/session.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <system_error>

namespace posable::ar::testing {
namespace {

namespace fs = std::filesystem;

constexpr double pi = 3.14159265358979323846;
// Texture scale: 2560 texels per metre keeps marker corners on whole texels.
constexpr double texels_per_metre = 2560.0;
constexpr int texture_side = 3072;  // texels, so the ground is 1.2 m square
constexpr double marker_side = 0.05;
constexpr double marker_gap = 0.0125;
constexpr int markers_x = 5;
constexpr int markers_y = 4;

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

struct Shake {
  double frequency;
  double phase;
};

std::vector<Shake> shakes(unsigned seed, int n, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> f(lo, hi);
  std::uniform_real_distribution<double> p(0.0, 2.0 * pi);
  std::vector<Shake> s;
  s.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) s.push_back({f(rng), p(rng)});
  return s;
}

double shake(const std::vector<Shake>& s, std::size_t first, double t) {
  double v = 0.0;
  for (std::size_t i = first; i < first + 3; ++i) {
    v += std::sin(2.0 * pi * s[i].frequency * t + s[i].phase) / 3.0;
  }
  return v;
}

}  // namespace

glm::dmat4 generated_pose(double t, const GeneratorOptions& o) {
  const std::vector<Shake> s = shakes(o.seed, 18, 3.0, 11.0);
  // The walk: a slow arc around the board with the height and distance breathing.
  const double angle = 0.4 + 0.45 * t + 0.1 * std::sin(0.8 * t);
  const double r = o.distance * (0.82 + 0.06 * std::sin(0.9 * t));
  const double h = o.distance * (0.58 + 0.06 * std::sin(0.6 * t + 0.5));
  glm::dvec3 eye(r * std::cos(angle), h, r * std::sin(angle));
  glm::dvec3 target(0.02 * std::sin(0.7 * t), 0.0, 0.02 * std::cos(0.5 * t));
  // Quick moves: a sideways step with a glance, each over 0.15 s.
  const double step1 = smoothstep((t - 1.3) / 0.15);
  const double step2 = smoothstep((t - 2.6) / 0.15);
  eye += glm::dvec3(0.05, -0.02, -0.03) * (step1 - 0.6 * step2);
  target += glm::dvec3(-0.03, 0.0, 0.03) * (step1 - step2);
  // Hand shake: a few millimetres and a few tenths of a degree.
  eye += 0.0015 * glm::dvec3(shake(s, 0, t), shake(s, 3, t), shake(s, 6, t));

  const glm::dvec3 forward = glm::normalize(target - eye);
  const glm::dvec3 x = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
  const glm::dvec3 y = glm::cross(x, forward);
  glm::dmat4 pose(1.0);
  pose[0] = glm::dvec4(x, 0.0);
  pose[1] = glm::dvec4(y, 0.0);
  pose[2] = glm::dvec4(-forward, 0.0);
  pose[3] = glm::dvec4(eye, 1.0);
  const double deg = pi / 180.0;
  const glm::dquat jitter =
      glm::angleAxis(0.3 * deg * shake(s, 9, t), glm::dvec3(1, 0, 0)) *
      glm::angleAxis(0.3 * deg * shake(s, 12, t), glm::dvec3(0, 1, 0)) *
      glm::angleAxis((2.0 * std::sin(0.4 * t) + 0.4 * shake(s, 15, t)) * deg, glm::dvec3(0, 0, 1));
  return pose * glm::dmat4(glm::mat4_cast(jitter));
}

Result<GeneratedSession> generate_session(const fs::path& folder, const fs::path& ground_photo,
                                          const GeneratorOptions& o) {
  using R = Result<GeneratedSession>;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return R::failure(folder.string() + ": cannot create (" + ec.message() + ")");
  const cv::Mat photo = cv::imread(ground_photo.string(), cv::IMREAD_COLOR);
  if (photo.empty()) return R::failure(ground_photo.string() + ": cannot read the photo");

  GeneratedSession g;
  g.folder = folder;
  g.ground_size = static_cast<float>(texture_side / texels_per_metre);
  const double size = g.ground_size;
  cv::Mat texture;
  cv::resize(photo, texture, cv::Size(texture_side, texture_side), 0, 0, cv::INTER_CUBIC);

  // The board, printed on white paper, centred; board coordinates run x right, y towards +Z.
  g.board.dictionary = cv::aruco::DICT_4X4_50;
  const auto dictionary = cv::aruco::getPredefinedDictionary(g.board.dictionary);
  const double board_w = markers_x * marker_side + (markers_x - 1) * marker_gap;
  const double board_h = markers_y * marker_side + (markers_y - 1) * marker_gap;
  auto texel = [&](double metres) {
    return static_cast<int>(std::lround((metres + 0.5 * size) * texels_per_metre));
  };
  if (o.with_board) {
    const double margin = 0.05;  // white paper around the markers, as printed
    cv::rectangle(texture,
                  cv::Point(texel(-0.5 * board_w - margin), texel(-0.5 * board_h - margin)),
                  cv::Point(texel(0.5 * board_w + margin) - 1, texel(0.5 * board_h + margin) - 1),
                  cv::Scalar(235, 238, 240), cv::FILLED);
  }
  const int side = static_cast<int>(std::lround(marker_side * texels_per_metre));
  for (int j = 0; j < markers_y; ++j) {
    for (int i = 0; i < markers_x; ++i) {
      const int id = j * markers_x + i;
      const double x0 = -0.5 * board_w + i * (marker_side + marker_gap);
      const double y0 = -0.5 * board_h + j * (marker_side + marker_gap);
      const auto s = static_cast<float>(marker_side);
      const auto fx0 = static_cast<float>(x0);
      const auto fy0 = static_cast<float>(y0);
      g.board.ids.push_back(id);
      g.board.corners.push_back({glm::vec3(fx0, fy0, 0), glm::vec3(fx0 + s, fy0, 0),
                                 glm::vec3(fx0 + s, fy0 + s, 0), glm::vec3(fx0, fy0 + s, 0)});
      if (o.with_board) {
        cv::Mat marker;
        dictionary->drawMarker(id, side, marker, 1);
        cv::Mat bgr;
        cv::cvtColor(marker, bgr, cv::COLOR_GRAY2BGR);
        bgr.copyTo(texture(cv::Rect(texel(x0), texel(y0), side, side)));
      }
    }
  }

  camera::Intrinsics k;
  k.width = o.width;
  k.height = o.height;
  k.fx = k.fy = o.focal;
  k.cx = 0.5f * static_cast<float>(o.width - 1) + 3.0f;
  k.cy = 0.5f * static_cast<float>(o.height - 1) - 2.0f;
  g.calibration.intrinsics = k;

  const double ss = o.supersample;
  const cv::Matx33d k_ss(k.fx * ss, 0, (k.cx + 0.5) * ss - 0.5, 0, k.fy * ss,
                         (k.cy + 0.5) * ss - 0.5, 0, 0, 1);
  const std::string video_name = o.mjpeg ? "video.avi" : "video.mp4";
  cv::VideoWriter writer;
  const int api = cv::CAP_FFMPEG;
  const int fourcc = o.mjpeg ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                             : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  if (!writer.open((folder / video_name).string(), api, fourcc, o.fps,
                   cv::Size(k.width, k.height))) {
    return R::failure((folder / video_name).string() + ": cannot open a video writer");
  }
  if (o.mjpeg) writer.set(cv::VIDEOWRITER_PROP_QUALITY, 95);

  const double a = 1.0 / texels_per_metre;
  const double b = 0.5 * a - 0.5 * size;
  cv::Mat big;
  cv::Mat frame;
  for (int i = 0; i < o.frames; ++i) {
    const double t = i / o.fps;
    const glm::dmat4 pose = generated_pose(t, o);
    g.poses.push_back({t, pose});
    const glm::dmat4 world_to_cv = glm::inverse(gl_to_opencv_camera(pose));
    const glm::dvec3 r0(world_to_cv[0]);
    const glm::dvec3 r2(world_to_cv[2]);
    const glm::dvec3 tr(world_to_cv[3]);
    const glm::dvec3 c0 = a * r0;
    const glm::dvec3 c1 = a * r2;
    const glm::dvec3 c2 = b * r0 + b * r2 + tr;
    const cv::Matx33d m(c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z);
    cv::warpPerspective(texture, big, k_ss * m,
                        cv::Size(static_cast<int>(k.width * ss), static_cast<int>(k.height * ss)),
                        cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(70, 75, 80));
    cv::resize(big, frame, cv::Size(k.width, k.height), 0, 0, cv::INTER_AREA);
    writer.write(frame);
  }
  writer.release();

  SessionDescription d;
  d.intrinsics = k;
  d.fps = o.fps;
  d.video = video_name;
  Plane ground;
  ground.extent = glm::vec2(g.ground_size);
  d.planes = {ground};
  d.light.valid = true;
  for (const auto& [name, text] :
       {std::pair<const char*, std::string>{"session.json", session_json(d)},
        {"poses.txt", pose_file_text(g.poses, CameraAxes::Gl, WorldAxes::YUp)}}) {
    if (Status s = write_file_atomic(folder / name, text); !s) return R::failure(s.message());
  }
  if (Status s = write_marker_board(g.board, folder / "board.yml"); !s) {
    return R::failure(s.message());
  }
  if (Status s = write_calibration(g.calibration, folder / "calibration.yml"); !s) {
    return R::failure(s.message());
  }
  return g;
}

}  // namespace posable::ar::testing

namespace posable::ar::testing {

namespace {

std::vector<std::filesystem::path>& temp_folders() {
  static std::vector<std::filesystem::path> folders;
  return folders;
}

void remove_temp_folders() {
  std::error_code ec;
  for (const auto& p : temp_folders()) std::filesystem::remove_all(p, ec);
}

}  // namespace

std::filesystem::path fresh_temp_folder(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() /
           ("posable_ar_" + name + "_" + std::to_string(::getpid()));
  if (temp_folders().empty()) std::atexit(remove_temp_folders);
  temp_folders().push_back(p);
  std::error_code ec;
  std::filesystem::remove_all(p, ec);
  std::filesystem::create_directories(p, ec);
  return p;
}

const GeneratedSession& shared_generated_session() {
  static const GeneratedSession session = [] {
    auto r =
        generate_session(fresh_temp_folder("generated"),
                         std::filesystem::path(POSABLE_TEST_DATA) / "wood_table_worn_diff_1k.jpg");
    if (!r) {
      std::fprintf(stderr, "cannot generate the test session: %s\n", r.message().c_str());
      std::abort();
    }
    return r.value();
  }();
  return session;
}

}  // namespace posable::ar::testing
