#pragma once
// ARCore as a PoseSource: a thin adapter of the app's ArSession (the ARCore C API), which the app
// creates, configures (plane finding horizontal, light estimation ambient intensity), resumes and
// gives a camera texture name. Which ARCore call fills which CameraFrame field is listed in
// ar/README.md. Threading: call update() on the GL thread, as ArSession_update requires.

#include <ar/pose_source.h>

#include <memory>

struct ArSession_;

namespace posable::ar {

class ArcoreSource final : public PoseSource {
 public:
  /// `session` is the app's ArSession*; the source does not own it. With `cpu_image` false,
  /// frames carry no CPU image (the renderer draws the camera texture itself).
  static std::unique_ptr<ArcoreSource> create(ArSession_* session, bool cpu_image = true);
  ~ArcoreSource() override;

  [[nodiscard]] SourceInfo info() const override;
  Update update(CameraFrame& frame) override;

  struct Impl;

 private:
  explicit ArcoreSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::ar
