#include <ar/recorder.h>
#include <ar/session.h>
#include <unistd.h>

#include <chrono>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>
#include <thread>
#include <vector>

#include "image_convert.h"

namespace posable::ar {
namespace {

namespace fs = std::filesystem;

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

std::string number6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6f", v);
  return buf;
}

}  // namespace

Result<RecordSummary> record_session(PoseSource& source, const fs::path& folder,
                                     const RecordOptions& options) {
  using R = Result<RecordSummary>;
  const fs::path target = folder.has_filename() ? folder : folder.parent_path();
  const fs::path temp = target.string() + ".tmp-" + std::to_string(::getpid());
  try {
    std::error_code ec;
    remove_quietly(temp);
    if (!fs::create_directories(temp, ec) || ec) {
      return R::failure(temp.string() + ": cannot create the session folder (" + ec.message() +
                        ")");
    }
    if (Playback* playback = source.playback()) {
      playback->set_real_time(false);
      playback->set_loop(false);
    }
    const SourceInfo info = source.info();
    const double fps = options.fps > 0.0 ? options.fps : info.nominal_fps;

    const bool mpeg4 = options.codec == VideoCodec::Mpeg4;
    const std::string video_name = mpeg4 ? "video.mp4" : "video.avi";
    cv::VideoWriter writer;
    SessionDescription d;
    std::vector<TimedPose> poses;
    std::string times = "# timestamp of each video frame, seconds\n";
    RecordSummary summary;
    glm::vec3 light_sum(0.0f);
    float intensity_sum = 0.0f;
    int light_count = 0;
    int failures_in_a_row = 0;

    CameraFrame frame;
    while (options.max_frames < 0 || summary.frames < options.max_frames) {
      const Update u = source.update(frame);
      if (u.status == FrameStatus::Ended) break;
      if (u.status == FrameStatus::Waiting) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      if (u.status == FrameStatus::Failed) {
        if (++failures_in_a_row > 30) {
          remove_quietly(temp);
          return R::failure("recording stopped: " + u.message);
        }
        continue;
      }
      failures_in_a_row = 0;
      if (frame.image.empty()) continue;
      if (summary.frames == 0) {
        d.intrinsics = frame.intrinsics;
        d.intrinsics.width = frame.image.width;
        d.intrinsics.height = frame.image.height;
        d.start_time = frame.timestamp;
        const int fourcc = mpeg4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                 : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
        const int api = cv::CAP_FFMPEG;
        writer.open((temp / video_name).string(), api, fourcc, fps,
                    cv::Size(frame.image.width, frame.image.height));
        if (!writer.isOpened()) {
          remove_quietly(temp);
          return R::failure((temp / video_name).string() + ": cannot open a video writer");
        }
        if (!mpeg4) writer.set(cv::VIDEOWRITER_PROP_QUALITY, options.jpeg_quality);
      } else if (frame.image.width != d.intrinsics.width ||
                 frame.image.height != d.intrinsics.height) {
        remove_quietly(temp);
        return R::failure("recording stopped: frame " + std::to_string(summary.frames) + " is " +
                          std::to_string(frame.image.width) + "x" +
                          std::to_string(frame.image.height) + " but the session started at " +
                          std::to_string(d.intrinsics.width) + "x" +
                          std::to_string(d.intrinsics.height));
      }
      writer.write(to_bgr(frame.image));
      times += number6(frame.timestamp) + "\n";
      if (frame.tracking.has_pose() && frame.tracking.reason != TrackingReason::Initializing) {
        if (poses.empty() || frame.timestamp > poses.back().timestamp) {
          poses.push_back({frame.timestamp, glm::dmat4(frame.camera_to_world)});
          ++summary.frames_with_pose;
        }
      }
      if (!frame.planes.empty()) d.planes = frame.planes;
      if (frame.light.valid) {
        light_sum += frame.light.color;
        intensity_sum += frame.light.ambient_intensity;
        ++light_count;
      }
      ++summary.frames;
      if (options.progress && !options.progress(frame)) break;
    }
    writer.release();
    if (summary.frames == 0) {
      remove_quietly(temp);
      return R::failure(info.name + ": the source gave no frames to record");
    }
    if (poses.empty()) {
      remove_quietly(temp);
      return R::failure(info.name + ": no frame had a camera pose; nothing to record");
    }

    d.fps = fps;
    d.video = video_name;
    d.frame_times = "times.txt";
    d.poses = "poses.txt";
    if (light_count > 0) {
      d.light.valid = true;
      d.light.ambient_intensity = intensity_sum / static_cast<float>(light_count);
      const glm::vec3 c = light_sum / static_cast<float>(light_count);
      const float top = std::max(c.x, std::max(c.y, c.z));
      d.light.color = top > 0.0f ? c / top : glm::vec3(1.0f);
    }
    for (const auto& [name, text] :
         {std::pair<const char*, std::string>{"times.txt", times},
          {"poses.txt", pose_file_text(poses, CameraAxes::Gl, WorldAxes::YUp)},
          {"session.json", session_json(d)}}) {
      if (Status s = write_file_atomic(temp / name, text); !s) {
        remove_quietly(temp);
        return R::failure(s.message());
      }
    }

    // Everything on the disk before the folder is renamed in, so that a crash leaves the old
    // session or the new one, whole (the text files are flushed as they are written).
    const bool has_video = fs::exists(temp / video_name, ec);
    for (const Status& s :
         {has_video ? sync_file(temp / video_name) : Status(), sync_folder(temp)}) {
      if (!s) {
        remove_quietly(temp);
        return R::failure(s.message());
      }
    }

    // Swap the finished folder in; an older session there goes only after the new one is in place.
    const fs::path old = target.string() + ".old-" + std::to_string(::getpid());
    const bool replacing = fs::exists(target, ec);
    if (replacing) {
      fs::rename(target, old, ec);
      if (ec) {
        remove_quietly(temp);
        return R::failure(target.string() + ": cannot move the existing session aside (" +
                          ec.message() + ")");
      }
    }
    fs::rename(temp, target, ec);
    if (ec) {
      if (replacing) fs::rename(old, target, ec);
      remove_quietly(temp);
      return R::failure(target.string() + ": cannot put the new session in place");
    }
    if (replacing) remove_quietly(old);
    if (Status s = sync_folder(target.parent_path().empty() ? fs::path(".") : target.parent_path());
        !s) {
      return R::failure(target.string() + ": recorded, but " + s.message());
    }
    return summary;
  } catch (const std::exception& e) {
    remove_quietly(temp);
    return R::failure(target.string() + ": " + e.what());
  }
}

}  // namespace posable::ar
