#pragma once
// ARKit as a PoseSource: a thin adapter of the app's running ARSession (world tracking with
// horizontal plane detection). Which ARKit property fills which CameraFrame field is listed in
// ar/README.md. Threading: call update() on the frame loop thread, as for every PoseSource.

#include <ar/pose_source.h>

#include <memory>

namespace posable::ar {

class ArkitSource final : public PoseSource {
 public:
  /// `ar_session` is the app's `ARSession*` (bridged as a plain pointer to keep Objective-C out of
  /// C++ headers); the source does not own it. With `cpu_image` false, frames carry no CPU image
  /// (the renderer then draws the captured pixel buffer as a texture itself).
  static std::unique_ptr<ArkitSource> create(void* ar_session, bool cpu_image = true);
  ~ArkitSource() override;

  [[nodiscard]] SourceInfo info() const override;
  Update update(CameraFrame& frame) override;

  struct Impl;

 private:
  explicit ArkitSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::ar
