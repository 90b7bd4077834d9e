#pragma once
// A camera of the tests' own, neither a replay nor a marker board: a plain image and a camera
// that walks around a table top on a script (one pose and tracking state per frame), with the
// table as a detected plane. It shows that a platform can hand the app core any PoseSource.

#include <ar/pose_source.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <string>
#include <vector>

namespace posable::test {

struct ScriptedFrame {
  glm::mat4 camera_to_world{1.0f};
  ar::Tracking tracking{ar::TrackingState::Normal, ar::TrackingReason::None};
};

class ScriptedSource final : public ar::PoseSource {
 public:
  /// A camera `distance` metres from the table's centre, circling it by `degrees_per_frame`.
  static std::vector<ScriptedFrame> orbit(int frames, float distance, float degrees_per_frame) {
    std::vector<ScriptedFrame> out;
    for (int f = 0; f < frames; ++f) {
      const float a = glm::radians(degrees_per_frame * static_cast<float>(f));
      const glm::vec3 eye(distance * std::sin(a), 0.6f * distance, distance * std::cos(a));
      ScriptedFrame frame;
      frame.camera_to_world =
          glm::inverse(glm::lookAt(eye, glm::vec3(0.0f, 0.05f, 0.0f), glm::vec3(0, 1, 0)));
      out.push_back(frame);
    }
    return out;
  }

  explicit ScriptedSource(std::vector<ScriptedFrame> frames, glm::vec3 table = {0.0f, 0.0f, 0.0f})
      : frames_(std::move(frames)), table_(table) {
    auto pixels = std::make_shared<std::vector<std::uint8_t>>(640 * 480 * 4);
    for (std::size_t i = 0; i < pixels->size(); i += 4) {
      (*pixels)[i] = 90;
      (*pixels)[i + 1] = 70;
      (*pixels)[i + 2] = 50;
      (*pixels)[i + 3] = 255;
    }
    image_.format = ar::PixelFormat::Rgba8;
    image_.width = 640;
    image_.height = 480;
    image_.stride = 640 * 4;
    image_.pixels = std::move(pixels);
  }

  [[nodiscard]] ar::SourceInfo info() const override {
    return {"scripted", intrinsics(), 30.0, true};
  }

  ar::Update update(ar::CameraFrame& frame) override {
    if (next_ >= frames_.size()) return {ar::FrameStatus::Waiting, {}};
    const ScriptedFrame& s = frames_[next_];
    frame = ar::CameraFrame{};
    frame.index = static_cast<std::int64_t>(next_);
    frame.timestamp = static_cast<double>(next_) / 30.0;
    frame.image = image_;
    frame.intrinsics = intrinsics();
    frame.camera_to_world = s.camera_to_world;
    frame.tracking = s.tracking;
    ar::Plane plane;
    plane.id = 7;
    plane.center_to_world = glm::translate(glm::mat4(1.0f), table_);
    plane.extent = {1.2f, 0.8f};
    frame.planes.push_back(plane);
    ++next_;
    ++updates_;
    return {ar::FrameStatus::NewFrame, {}};
  }

  [[nodiscard]] int updates() const { return updates_; }

 private:
  static camera::Intrinsics intrinsics() { return {520.0f, 520.0f, 319.5f, 239.5f, 640, 480}; }

  std::vector<ScriptedFrame> frames_;
  glm::vec3 table_;
  std::size_t next_ = 0;
  int updates_ = 0;
  ar::CpuImage image_;
};

}  // namespace posable::test
