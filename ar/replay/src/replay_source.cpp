#include <ar/replay_source.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>
#include <vector>

#include "image_convert.h"

namespace posable::ar {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct ReplaySource::Impl {
  SessionDescription description;
  fs::path folder;
  ReplayOptions options;
  PoseTrack track;

  // Frames: a video, or image files; one time per frame.
  fs::path video_path;
  cv::VideoCapture video;
  std::int64_t video_next = 0;  // index of the frame the capture returns next
  std::vector<fs::path> image_files;
  std::vector<double> times;

  cv::Mat map1, map2;  // undistortion maps, empty for pinhole sessions
  cv::Mat decoded, undistorted;

  std::int64_t next = 0;  // the frame update() considers next
  double last_time = 0.0;
  bool paused = false;
  bool have_last_pose = false;
  glm::mat4 last_pose{1.0f};
  bool clock_started = false;  // real time starts with the first update, not at open
  Clock::time_point wall_origin;
  double stream_origin = 0.0;

  [[nodiscard]] std::int64_t count() const { return static_cast<std::int64_t>(times.size()); }

  void restart_clock(double stream_time) {
    clock_started = true;
    wall_origin = Clock::now();
    stream_origin = stream_time;
  }

  [[nodiscard]] double stream_now() const {
    return stream_origin + std::chrono::duration<double>(Clock::now() - wall_origin).count();
  }

  // Reads frame `index` into `decoded` (BGR). Returns an empty string or the failure.
  std::string decode(std::int64_t index) {
    if (!image_files.empty()) {
      const fs::path& file = image_files[static_cast<std::size_t>(index)];
      decoded = cv::imread(file.string(), cv::IMREAD_COLOR);
      if (decoded.empty()) return file.string() + ": cannot be decoded as an image";
    } else {
      if (index < video_next || index > video_next + 60) {
        video.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index));
        video_next = index;
      }
      while (video_next < index) {
        if (!video.grab()) break;
        ++video_next;
      }
      const bool ok = video_next == index && video.read(decoded);
      if (ok) ++video_next;
      if (!ok || decoded.empty()) {
        video_next = -1000;  // force a seek next time
        return video_path.string() + ": frame " + std::to_string(index) + " of " +
               std::to_string(count()) + " cannot be decoded";
      }
    }
    const camera::Intrinsics& k = description.intrinsics;
    if (decoded.cols != k.width || decoded.rows != k.height) {
      return frame_name(index) + ": frame is " + std::to_string(decoded.cols) + "x" +
             std::to_string(decoded.rows) + " but session.json says " + std::to_string(k.width) +
             "x" + std::to_string(k.height);
    }
    return {};
  }

  [[nodiscard]] std::string frame_name(std::int64_t index) const {
    return image_files.empty() ? video_path.string()
                               : image_files[static_cast<std::size_t>(index)].string();
  }

  void fill(std::int64_t index, CameraFrame& frame) {
    const cv::Mat* src = &decoded;
    if (!map1.empty()) {
      cv::remap(decoded, undistorted, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
      src = &undistorted;
    }
    frame.index = index;
    frame.timestamp = times[static_cast<std::size_t>(index)];
    frame.image = to_cpu_image(*src, options.format);
    frame.intrinsics = description.intrinsics;
    frame.light = description.light;
    frame.planes = description.planes;
    const auto pose = track.sample(frame.timestamp);
    if (pose) {
      frame.camera_to_world = glm::mat4(*pose);
      frame.tracking = {TrackingState::Normal, TrackingReason::None};
      last_pose = frame.camera_to_world;
      have_last_pose = true;
    } else if (!have_last_pose && frame.timestamp < track.poses().front().timestamp) {
      // Before the first pose, as a device session starting up.
      frame.camera_to_world = glm::mat4(1.0f);
      frame.tracking = {TrackingState::Limited, TrackingReason::Initializing};
    } else {
      frame.camera_to_world = last_pose;
      frame.tracking = {TrackingState::NotAvailable, TrackingReason::None};
    }
    last_time = frame.timestamp;
  }
};

namespace {

bool is_image_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff" || ext == ".ppm" || ext == ".pgm" || ext == ".webp";
}

// The image a frame-time line names: relative to the image folder, or, as TUM's rgb.txt writes
// them (`rgb/<time>.png`), relative to the folder of the frame-time file. A name from a file may
// not reach outside the session.
Result<fs::path> named_image(const fs::path& images, const fs::path& times_file,
                             const std::string& name) {
  using R = Result<fs::path>;
  const fs::path rel(name);
  if (rel.is_absolute() || rel.has_root_name()) {
    return R::failure(times_file.string() + ": image name '" + name +
                      "' is absolute (names are relative to the session)");
  }
  for (const fs::path& part : rel) {
    if (part == "..") {
      return R::failure(times_file.string() + ": image name '" + name +
                        "' leaves the session folder");
    }
  }
  std::error_code ec;
  const fs::path in_images = images / rel;
  if (fs::is_regular_file(in_images, ec)) return in_images;
  const fs::path beside_times = times_file.parent_path() / rel;
  if (fs::is_regular_file(beside_times, ec)) return beside_times;
  return R::failure(in_images.string() + ": image named by " + times_file.string() +
                    " not found (nor " + beside_times.string() + ")");
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f s", s);
  return buf;
}

}  // namespace

Result<std::unique_ptr<ReplaySource>> ReplaySource::open(const fs::path& folder,
                                                         const ReplayOptions& options) {
  using R = Result<std::unique_ptr<ReplaySource>>;
  try {
    auto description = read_session_description(folder);
    if (!description) return R::failure(description.message());
    auto impl = std::make_unique<Impl>();
    impl->description = description.value();
    impl->folder = folder;
    impl->options = options;
    const SessionDescription& d = impl->description;
    const std::string json_name = (folder / "session.json").string();

    auto poses = read_pose_file(folder / d.poses, d.pose_camera_axes, d.pose_world_axes);
    if (!poses) return R::failure(poses.message());

    std::vector<FrameTime> listed;
    if (!d.frame_times.empty()) {
      auto t = read_frame_times(folder / d.frame_times);
      if (!t) return R::failure(t.message());
      listed = std::move(t.value());
    }

    std::error_code ec;
    std::int64_t count = 0;
    if (!d.video.empty()) {
      impl->video_path = folder / d.video;
      if (!fs::is_regular_file(impl->video_path, ec)) {
        return R::failure(impl->video_path.string() + ": video file not found (named by " +
                          json_name + ")");
      }
      if (!impl->video.open(impl->video_path.string(), cv::CAP_FFMPEG) || !impl->video.isOpened()) {
        return R::failure(impl->video_path.string() +
                          ": cannot be opened as a video (corrupt, or a format FFmpeg does not "
                          "read)");
      }
      count = static_cast<std::int64_t>(impl->video.get(cv::CAP_PROP_FRAME_COUNT));
      if (count <= 0) {
        // Containers without an index: count by decoding once.
        while (impl->video.grab()) ++count;
        impl->video.open(impl->video_path.string(), cv::CAP_FFMPEG);
      }
      if (count <= 0) return R::failure(impl->video_path.string() + ": the video has no frames");
    } else {
      const fs::path dir = folder / d.images;
      if (!fs::is_directory(dir, ec)) {
        return R::failure(dir.string() + ": image folder not found (named by " + json_name + ")");
      }
      if (!listed.empty() && !listed.front().name.empty()) {
        for (const FrameTime& t : listed) {
          if (t.name.empty()) {
            return R::failure((folder / d.frame_times).string() +
                              ": every line needs a file name when any has one");
          }
          auto p = named_image(dir, folder / d.frame_times, t.name);
          if (!p) return R::failure(p.message());
          impl->image_files.push_back(p.value());
        }
      } else {
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
          if (entry.is_regular_file() && is_image_file(entry.path())) {
            impl->image_files.push_back(entry.path());
          }
        }
        std::sort(impl->image_files.begin(), impl->image_files.end());
      }
      if (impl->image_files.empty()) {
        return R::failure(dir.string() + ": the image folder holds no images");
      }
      count = static_cast<std::int64_t>(impl->image_files.size());
    }

    if (!listed.empty()) {
      if (static_cast<std::int64_t>(listed.size()) != count) {
        return R::failure((folder / d.frame_times).string() + " has " +
                          std::to_string(listed.size()) + " frame times but there are " +
                          std::to_string(count) + " frames");
      }
      for (const FrameTime& t : listed) impl->times.push_back(t.timestamp);
    } else {
      for (std::int64_t i = 0; i < count; ++i) {
        impl->times.push_back(d.start_time + static_cast<double>(i) / d.fps);
      }
    }

    // The first frame must decode and match the size the session states.
    if (const std::string err = impl->decode(0); !err.empty()) return R::failure(err);

    const std::vector<TimedPose>& p = poses.value();
    const double frame_first = impl->times.front();
    const double frame_last = impl->times.back();
    const double slack = 1.0 / d.fps;
    if (p.back().timestamp < frame_first - slack || p.front().timestamp > frame_last + slack) {
      return R::failure((folder / d.poses).string() + " covers " + seconds(p.front().timestamp) +
                        " to " + seconds(p.back().timestamp) + " but the frames cover " +
                        seconds(frame_first) + " to " + seconds(frame_last) +
                        ": the pose file does not belong to these frames");
    }
    const double gap = d.max_pose_gap > 0.0 ? d.max_pose_gap : 1.5 / d.fps;
    impl->track = PoseTrack(std::move(poses.value()), gap);

    if (!d.distortion.is_zero()) {
      const camera::Intrinsics& k = d.intrinsics;
      const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
      const cv::Matx<double, 1, 5> dist(d.distortion.k1, d.distortion.k2, d.distortion.p1,
                                        d.distortion.p2, d.distortion.k3);
      cv::initUndistortRectifyMap(camera, dist, cv::noArray(), camera, cv::Size(k.width, k.height),
                                  CV_16SC2, impl->map1, impl->map2);
    }
    return std::unique_ptr<ReplaySource>(new ReplaySource(std::move(impl)));
  } catch (const std::exception& e) {
    return R::failure(folder.string() + ": " + e.what());
  }
}

ReplaySource::ReplaySource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ReplaySource::~ReplaySource() = default;

SourceInfo ReplaySource::info() const {
  return {impl_->folder.filename().string(), impl_->description.intrinsics, impl_->description.fps,
          false};
}

Update ReplaySource::update(CameraFrame& frame) {
  Impl& m = *impl_;
  try {
    std::int64_t index = m.next;
    if (m.options.real_time) {
      if (m.paused) return {FrameStatus::Waiting, {}};
      if (!m.clock_started && m.next < m.count()) {
        m.restart_clock(m.times[static_cast<std::size_t>(m.next)]);
      }
      const double now = m.stream_now();
      // The latest frame that is due; frames already late are skipped.
      const auto due = std::upper_bound(m.times.begin(), m.times.end(), now) - m.times.begin() - 1;
      if (m.next >= m.count()) {
        if (!m.options.loop) return {FrameStatus::Ended, {}};
        m.next = 0;
        m.restart_clock(m.times.front());
        index = 0;
      } else if (due < m.next) {
        return {FrameStatus::Waiting, {}};
      } else {
        index = due;
      }
    } else if (m.next >= m.count()) {
      if (!m.options.loop) return {FrameStatus::Ended, {}};
      m.next = 0;
      index = 0;
    }
    m.next = index + 1;
    if (std::string err = m.decode(index); !err.empty()) return {FrameStatus::Failed, err};
    m.fill(index, frame);
    return {FrameStatus::NewFrame, {}};
  } catch (const std::exception& e) {
    ++m.next;
    return {FrameStatus::Failed, m.folder.string() + ": " + e.what()};
  }
}

double ReplaySource::duration() const {
  return impl_->times.back() - impl_->times.front() + 1.0 / impl_->description.fps;
}

double ReplaySource::position() const { return impl_->last_time - impl_->times.front(); }

void ReplaySource::seek(double seconds) {
  Impl& m = *impl_;
  const double t = m.times.front() + std::clamp(seconds, 0.0, duration());
  auto it = std::lower_bound(m.times.begin(), m.times.end(), t - 1e-6);
  m.next = std::min<std::int64_t>(it - m.times.begin(), m.count() - 1);
  m.have_last_pose = false;
  m.restart_clock(m.times[static_cast<std::size_t>(m.next)]);
}

void ReplaySource::set_paused(bool paused) {
  Impl& m = *impl_;
  if (m.paused && !paused && m.next < m.count()) {
    m.restart_clock(m.times[static_cast<std::size_t>(m.next)]);
  }
  m.paused = paused;
}

bool ReplaySource::paused() const { return impl_->paused; }
void ReplaySource::set_loop(bool loop) { impl_->options.loop = loop; }

void ReplaySource::set_real_time(bool real_time) {
  Impl& m = *impl_;
  if (real_time && !m.options.real_time && m.next < m.count()) {
    m.restart_clock(m.times[static_cast<std::size_t>(m.next)]);
  }
  m.options.real_time = real_time;
}

const SessionDescription& ReplaySource::description() const { return impl_->description; }
const PoseTrack& ReplaySource::poses() const { return impl_->track; }
std::int64_t ReplaySource::frame_count() const { return impl_->count(); }

}  // namespace posable::ar
