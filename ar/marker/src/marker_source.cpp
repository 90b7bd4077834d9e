#include <ar/conventions.h>
#include <ar/marker_source.h>
#include <ar/pose_track.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>

#include "image_convert.h"

namespace posable::ar {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double pi = 3.14159265358979323846;
constexpr double normal_max_error = 3.0;        // px RMS for Normal tracking
constexpr double max_speed = 4.0;               // m/s beyond which motion counts as excessive
constexpr double max_angular_speed = 4.0 * pi;  // rad/s
constexpr double relocalize_seconds = 1.0;
constexpr int full_resolution_width = 960;  // wider frames are searched at half size

double smoothing_alpha(double cutoff_hz, double dt) {
  const double tau = 1.0 / (2.0 * pi * cutoff_hz);
  return 1.0 / (1.0 + tau / dt);
}

// An adaptive low-pass on a rigid pose (the 1-euro filter of Casiez et al. on translation and on
// rotation): the cutoff rises with speed, so jitter at rest is removed and motion is followed.
class PoseSmoother {
 public:
  void reset() { have_ = false; }

  glm::dmat4 filter(const glm::dmat4& raw, double dt) {
    const glm::dvec3 p = translation_of(raw);
    glm::dquat q = rotation_of(raw);
    if (!have_ || dt <= 0.0) {
      p_ = p;
      q_ = q;
      speed_ = 0.0;
      angular_speed_ = 0.0;
      have_ = true;
      return raw;
    }
    if (glm::dot(q, q_) < 0.0) q = -q;
    const double a_d = smoothing_alpha(derivative_cutoff, dt);
    speed_ += a_d * (glm::length(p - p_) / dt - speed_);
    const double angle = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(q, q_))));
    angular_speed_ += a_d * (angle / dt - angular_speed_);

    const double a_p = smoothing_alpha(min_cutoff + beta_translation * speed_, dt);
    const double a_q = smoothing_alpha(min_cutoff + beta_rotation * angular_speed_, dt);
    p_ = glm::mix(p_, p, a_p);
    q_ = glm::normalize(glm::slerp(q_, q, a_q));
    return pose_from(p_, q_);
  }

 private:
  static constexpr double min_cutoff = 3.0;         // Hz at rest
  static constexpr double derivative_cutoff = 3.0;  // Hz for the speed estimate
  static constexpr double beta_translation = 80.0;  // Hz per m/s
  static constexpr double beta_rotation = 40.0;     // Hz per rad/s
  bool have_ = false;
  glm::dvec3 p_{0.0};
  glm::dquat q_{1, 0, 0, 0};
  double speed_ = 0.0;
  double angular_speed_ = 0.0;
};

double rotation_angle(const glm::dmat4& a, const glm::dmat4& b) {
  const double d = std::abs(glm::dot(rotation_of(a), rotation_of(b)));
  return 2.0 * std::acos(std::min(1.0, d));
}

}  // namespace

struct MarkerSource::Impl {
  MarkerOptions options;
  std::string name;
  bool live = false;
  cv::VideoCapture capture;
  double fps = 30.0;
  Clock::time_point opened = Clock::now();

  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::Board> board;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
  cv::Ptr<cv::aruco::DetectorParameters> half_parameters;
  cv::Matx33d camera;
  cv::Matx33d half_camera;
  cv::Mat half;
  cv::Mat distortion;
  cv::Mat map1, map2;
  glm::dmat4 board_to_world{1.0};

  std::int64_t index = 0;
  cv::Mat bgr, gray, undistorted;

  // Pose state.
  bool ever_tracked = false;
  double last_seen = 0.0;
  glm::dmat4 last_raw{1.0};
  cv::Vec3d last_rvec, last_tvec;
  bool have_guess = false;
  glm::dmat4 last_output{1.0};
  double last_time = 0.0;
  PoseSmoother smoother;
  int marker_count = 0;
  double reprojection_error = 0.0;

  Status init() {
    const Calibration& c = options.calibration;
    const camera::Intrinsics& k = c.intrinsics;
    if (k.fx <= 0.0f || k.fy <= 0.0f || k.width <= 0 || k.height <= 0) {
      return Status::failure("marker source: the calibration has no valid intrinsics");
    }
    if (options.board.ids.empty() || options.board.ids.size() != options.board.corners.size()) {
      return Status::failure("marker source: the marker board has no markers");
    }
    if (options.board.dictionary < 0 || options.board.dictionary > cv::aruco::DICT_APRILTAG_36h11) {
      return Status::failure("marker source: unknown ArUco dictionary " +
                             std::to_string(options.board.dictionary));
    }
    dictionary = cv::aruco::getPredefinedDictionary(options.board.dictionary);
    std::vector<std::vector<cv::Point3f>> object_points;
    object_points.reserve(options.board.corners.size());
    for (const auto& marker : options.board.corners) {
      std::vector<cv::Point3f> pts;
      pts.reserve(marker.size());
      for (const glm::vec3& p : marker) pts.emplace_back(p.x, p.y, p.z);
      object_points.push_back(pts);
    }
    board = cv::aruco::Board::create(object_points, dictionary, options.board.ids);
    parameters = cv::aruco::DetectorParameters::create();
    parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    parameters->cornerRefinementWinSize = 3;  // stays inside the one-bit black border
    half_parameters = cv::aruco::DetectorParameters::create();
    half_parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
    camera = cv::Matx33d(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    half_camera = cv::Matx33d(0.5 * k.fx, 0, 0.5 * (k.cx + 0.5) - 0.5, 0, 0.5 * k.fy,
                              0.5 * (k.cy + 0.5) - 0.5, 0, 0, 1);
    distortion = cv::Mat(cv::Matx<double, 1, 5>(c.distortion.k1, c.distortion.k2, c.distortion.p1,
                                                c.distortion.p2, c.distortion.k3))
                     .clone();
    if (!c.distortion.is_zero()) {
      cv::initUndistortRectifyMap(camera, distortion, cv::noArray(), camera,
                                  cv::Size(k.width, k.height), CV_16SC2, map1, map2);
    }
    board_to_world = ar::board_to_world(options.board);
    return {};
  }

  // RMS reprojection error of each marker (4 consecutive points) for a pose.
  std::vector<double> reprojection_errors(const cv::Mat& object, const cv::Mat& image,
                                          const cv::Mat& rvec, const cv::Mat& tvec) const {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object, rvec, tvec, camera, distortion, projected);
    std::vector<double> errors;
    for (int m = 0; m + 3 < image.rows; m += 4) {
      double sum = 0.0;
      for (int i = m; i < m + 4; ++i) {
        const cv::Point2f d = projected[static_cast<std::size_t>(i)] - image.at<cv::Point2f>(i);
        sum += static_cast<double>(d.dot(d));
      }
      errors.push_back(std::sqrt(sum / 4.0));
    }
    return errors;
  }

  // Solves the board pose in the current frame; false when too little was seen.
  bool solve(double time, glm::dmat4& camera_to_world) {
    std::vector<int> ids;
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<std::vector<cv::Point2f>> rejected;
    if (gray.cols > full_resolution_width) {
      // Large frames: find the markers at half size, where they are still tens of pixels wide,
      // then place their corners to sub-pixel accuracy in the full image.
      cv::pyrDown(gray, half);
      cv::aruco::detectMarkers(half, dictionary, corners, ids, half_parameters, rejected);
      if (!rejected.empty() && ids.size() < options.board.ids.size()) {
        cv::aruco::refineDetectedMarkers(half, board, corners, ids, rejected, half_camera,
                                         distortion);
      }
      std::vector<cv::Point2f> all;
      for (auto& marker : corners) {
        for (cv::Point2f& c : marker) {
          c = c * 2.0f + cv::Point2f(0.5f, 0.5f);  // half-size pixel centres to full size
          all.push_back(c);
        }
      }
      if (!all.empty()) {
        cv::cornerSubPix(
            gray, all, cv::Size(3, 3), cv::Size(-1, -1),
            cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
        std::size_t k = 0;
        for (auto& marker : corners) {
          for (cv::Point2f& c : marker) c = all[k++];
        }
      }
    } else {
      cv::aruco::detectMarkers(gray, dictionary, corners, ids, parameters, rejected);
      if (!rejected.empty() && ids.size() < options.board.ids.size()) {
        cv::aruco::refineDetectedMarkers(gray, board, corners, ids, rejected, camera, distortion);
      }
    }
    marker_count = 0;
    if (ids.empty()) return false;
    cv::Mat object;
    cv::Mat image;
    cv::aruco::getBoardObjectAndImagePoints(board, corners, ids, object, image);
    marker_count = object.rows / 4;
    if (marker_count < 1) return false;

    // Planar PnP has two minima; IPPE gives both, the previous pose breaks near-ties.
    std::vector<cv::Mat> rvecs;
    std::vector<cv::Mat> tvecs;
    std::vector<double> errors;
    cv::solvePnPGeneric(object, image, camera, distortion, rvecs, tvecs, false, cv::SOLVEPNP_IPPE,
                        cv::noArray(), cv::noArray(), errors);
    if (rvecs.empty()) return false;
    const bool recent = have_guess && time - last_seen < 0.5;
    std::size_t best = 0;
    double best_score = 1e300;
    for (std::size_t i = 0; i < rvecs.size(); ++i) {
      cv::Vec3d r(rvecs[i]);
      double score = errors.size() > i ? errors[i] : 0.0;
      if (recent) {
        const glm::dmat4 pose = pose_from_opencv_extrinsics({r[0], r[1], r[2]}, {0, 0, 0});
        const glm::dmat4 prev =
            pose_from_opencv_extrinsics({last_rvec[0], last_rvec[1], last_rvec[2]}, {0, 0, 0});
        score += 2.0 * rotation_angle(pose, prev);  // radians weighed against pixels
      }
      if (score < best_score) {
        best_score = score;
        best = i;
      }
    }
    cv::Mat rvec = rvecs[best];
    cv::Mat tvec = tvecs[best];
    cv::solvePnPRefineLM(object, image, camera, distortion, rvec, tvec);

    // A misread marker (wrong id or corner order) shows as one marker far off the others' fit:
    // drop such markers and solve again from the rest.
    for (int round = 0; round < 2; ++round) {
      std::vector<double> marker_error = reprojection_errors(object, image, rvec, tvec);
      std::vector<double> sorted = marker_error;
      std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                       sorted.end());
      const double limit = std::max(4.0, 4.0 * sorted[sorted.size() / 2]);
      cv::Mat kept_object;
      cv::Mat kept_image;
      for (std::size_t i = 0; i < marker_error.size(); ++i) {
        if (marker_error[i] <= limit) {
          kept_object.push_back(
              object.rowRange(static_cast<int>(4 * i), static_cast<int>(4 * i + 4)));
          kept_image.push_back(
              image.rowRange(static_cast<int>(4 * i), static_cast<int>(4 * i + 4)));
        }
      }
      if (kept_object.rows == object.rows || kept_object.rows < 4) break;
      object = kept_object;
      image = kept_image;
      cv::solvePnPRefineLM(object, image, camera, distortion, rvec, tvec);
    }
    marker_count = object.rows / 4;
    double sum = 0.0;
    for (const double e : reprojection_errors(object, image, rvec, tvec)) sum += e * e;
    reprojection_error = std::sqrt(sum / std::max(1, marker_count));
    last_rvec = cv::Vec3d(rvec);
    last_tvec = cv::Vec3d(tvec);
    have_guess = true;
    camera_to_world =
        board_to_world * pose_from_opencv_extrinsics({last_rvec[0], last_rvec[1], last_rvec[2]},
                                                     {last_tvec[0], last_tvec[1], last_tvec[2]});
    return true;
  }

  void track(double time, CameraFrame& frame) {
    glm::dmat4 raw(1.0);
    const bool seen = solve(time, raw);
    if (seen) {
      TrackingReason reason = TrackingReason::None;
      const double dt = time - last_time;
      bool jump = false;
      if (ever_tracked && dt > 0.0 && time - last_seen < 0.2) {
        const double speed = glm::length(translation_of(raw) - translation_of(last_raw)) / dt;
        const double turn = rotation_angle(raw, last_raw) / dt;
        jump = speed > max_speed || turn > max_angular_speed;
      }
      if (jump) {
        reason = TrackingReason::ExcessiveMotion;
      } else if (marker_count < 2 || reprojection_error > normal_max_error) {
        reason = TrackingReason::InsufficientFeatures;
      }
      if (jump || time - last_seen > 0.2) smoother.reset();
      const glm::dmat4 out = options.smoothing ? smoother.filter(raw, dt) : raw;
      frame.camera_to_world = glm::mat4(out);
      frame.tracking = {
          reason == TrackingReason::None ? TrackingState::Normal : TrackingState::Limited, reason};
      last_raw = raw;
      last_output = out;
      last_seen = time;
      ever_tracked = true;
    } else if (!ever_tracked) {
      frame.camera_to_world = glm::mat4(1.0f);
      frame.tracking = {TrackingState::Limited, TrackingReason::Initializing};
    } else if (time - last_seen <= relocalize_seconds) {
      frame.camera_to_world = glm::mat4(last_output);
      frame.tracking = {TrackingState::Limited, TrackingReason::Relocalizing};
    } else {
      frame.camera_to_world = glm::mat4(last_output);
      frame.tracking = {TrackingState::NotAvailable, TrackingReason::None};
    }
    last_time = time;
  }

  void fill_light(CameraFrame& frame) const {
    // The image's mean colour: 0.5 mean luma reads as neutral light (intensity 1).
    const cv::Scalar mean = cv::mean(bgr);
    const double b = mean[0] / 255.0;
    const double g = mean[1] / 255.0;
    const double r = mean[2] / 255.0;
    const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const double top = std::max({r, g, b, 1e-6});
    frame.light.valid = true;
    frame.light.ambient_intensity = static_cast<float>(luma / 0.5);
    frame.light.color = glm::vec3(static_cast<float>(r / top), static_cast<float>(g / top),
                                  static_cast<float>(b / top));
  }
};

Result<std::unique_ptr<MarkerSource>> MarkerSource::open_video(const fs::path& video,
                                                               const MarkerOptions& options) {
  using R = Result<std::unique_ptr<MarkerSource>>;
  try {
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    impl->name = video.filename().string();
    if (Status s = impl->init(); !s) return R::failure(s.message());
    std::error_code ec;
    if (!fs::is_regular_file(video, ec)) return R::failure(video.string() + ": video not found");
    if (!impl->capture.open(video.string(), cv::CAP_ANY) || !impl->capture.isOpened()) {
      return R::failure(video.string() + ": cannot be opened as a video");
    }
    const double fps = impl->capture.get(cv::CAP_PROP_FPS);
    impl->fps = fps > 0.0 && fps < 1000.0 ? fps : 30.0;
    const int w = static_cast<int>(impl->capture.get(cv::CAP_PROP_FRAME_WIDTH));
    const int h = static_cast<int>(impl->capture.get(cv::CAP_PROP_FRAME_HEIGHT));
    const camera::Intrinsics& k = options.calibration.intrinsics;
    if (w > 0 && h > 0 && (w != k.width || h != k.height)) {
      return R::failure(video.string() + ": frames are " + std::to_string(w) + "x" +
                        std::to_string(h) + " but the calibration is for " +
                        std::to_string(k.width) + "x" + std::to_string(k.height));
    }
    return std::unique_ptr<MarkerSource>(new MarkerSource(std::move(impl)));
  } catch (const cv::Exception& e) {
    return R::failure(video.string() + ": " + e.msg);
  }
}

Result<std::unique_ptr<MarkerSource>> MarkerSource::open_camera(int index,
                                                                const MarkerOptions& options) {
  using R = Result<std::unique_ptr<MarkerSource>>;
  const std::string name = "camera " + std::to_string(index);
  try {
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    impl->name = name;
    impl->live = true;
    if (Status s = impl->init(); !s) return R::failure(s.message());
    if (!impl->capture.open(index) || !impl->capture.isOpened()) {
      return R::failure(name + ": cannot be opened (not connected, or in use)");
    }
    const camera::Intrinsics& k = options.calibration.intrinsics;
    impl->capture.set(cv::CAP_PROP_FRAME_WIDTH, k.width);
    impl->capture.set(cv::CAP_PROP_FRAME_HEIGHT, k.height);
    return std::unique_ptr<MarkerSource>(new MarkerSource(std::move(impl)));
  } catch (const cv::Exception& e) {
    return R::failure(name + ": " + e.msg);
  }
}

MarkerSource::MarkerSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MarkerSource::~MarkerSource() = default;

SourceInfo MarkerSource::info() const {
  return {impl_->name, impl_->options.calibration.intrinsics, impl_->fps, impl_->live};
}

Update MarkerSource::update(CameraFrame& frame) {
  Impl& m = *impl_;
  try {
    const double elapsed = std::chrono::duration<double>(Clock::now() - m.opened).count();
    if (!m.live && m.options.real_time && elapsed < static_cast<double>(m.index) / m.fps) {
      return {FrameStatus::Waiting, {}};
    }
    if (!m.capture.read(m.bgr) || m.bgr.empty()) {
      if (m.live) return {FrameStatus::Failed, m.name + ": no frame from the camera"};
      if (!m.options.loop || m.index == 0) return {FrameStatus::Ended, {}};
      m.capture.set(cv::CAP_PROP_POS_FRAMES, 0);
      m.index = 0;
      m.opened = Clock::now();
      m.ever_tracked = false;
      m.have_guess = false;
      m.smoother.reset();
      if (!m.capture.read(m.bgr) || m.bgr.empty()) return {FrameStatus::Ended, {}};
    }
    const camera::Intrinsics& k = m.options.calibration.intrinsics;
    if (m.bgr.cols != k.width || m.bgr.rows != k.height || m.bgr.type() != CV_8UC3) {
      ++m.index;
      return {FrameStatus::Failed, m.name + ": frame is " + std::to_string(m.bgr.cols) + "x" +
                                       std::to_string(m.bgr.rows) + " but the calibration is for " +
                                       std::to_string(k.width) + "x" + std::to_string(k.height)};
    }
    const double time = m.live ? elapsed : static_cast<double>(m.index) / m.fps;
    cv::cvtColor(m.bgr, m.gray, cv::COLOR_BGR2GRAY);
    frame.index = m.index;
    frame.timestamp = time;
    m.track(time, frame);
    if (!m.map1.empty()) {
      cv::remap(m.bgr, m.undistorted, m.map1, m.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
      frame.image = to_cpu_image(m.undistorted, m.options.format);
    } else {
      frame.image = to_cpu_image(m.bgr, m.options.format);
    }
    frame.intrinsics = k;
    m.fill_light(frame);
    Plane ground;
    ground.id = 0;
    ground.extent = glm::vec2(m.options.plane_extent);
    frame.planes = {ground};
    ++m.index;
    return {FrameStatus::NewFrame, {}};
  } catch (const cv::Exception& e) {
    ++m.index;
    return {FrameStatus::Failed, m.name + ": " + e.msg};
  }
}

int MarkerSource::last_marker_count() const { return impl_->marker_count; }
double MarkerSource::last_reprojection_error() const { return impl_->reprojection_error; }

}  // namespace posable::ar
