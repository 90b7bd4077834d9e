#pragma once
// ARCore as a PoseSource: reads each ArFrame of the app's ArSession (see arcore_session.h) into a
// DeviceFrame and hands it to the shared FrameAssembler (ar/device_frame.h). Which ARCore call
// fills which CameraFrame field is listed in ar/README.md.
//
// The camera image: ARCore writes every frame into the GL_TEXTURE_EXTERNAL_OES texture given to
// ArcoreSession::set_camera_texture, on the GPU, at the display resolution; the CPU image
// (ArFrame_acquireCameraImage) is a separate, smaller YUV_420_888 stream. With
// ImageDelivery::None the frames carry the texture's intrinsics and no CPU image, and the renderer
// samples the external texture: nothing is copied. With Yuv the frames carry the CPU image's
// planes as ARCore holds them (the ArImage is released when the last copy of the frame goes);
// with Rgba they are converted on the CPU.
//
// Threading: update() and hit_test() on the GL thread, as ArSession_update requires.

#include <ar/device_frame.h>
#include <ar/hit_test.h>
#include <ar/pose_source.h>

#include <glm/glm.hpp>
#include <memory>
#include <optional>

struct ArSession_;

namespace posable::ar {

class ArcoreSource final : public PoseSource {
 public:
  /// `session` is the app's ArSession* (ArcoreSession::handle()); the source does not own it and
  /// must be destroyed before it.
  static std::unique_ptr<ArcoreSource> create(ArSession_* session,
                                              ImageDelivery image = ImageDelivery::Rgba);
  ~ArcoreSource() override;

  [[nodiscard]] SourceInfo info() const override;
  /// NewFrame when ARCore has a new camera frame; Waiting while the session is paused, the camera
  /// is starting (timestamp 0) or no new image has arrived; Failed with a message otherwise.
  Update update(CameraFrame& frame) override;

  /// The clockwise rotation (0, 90, 180, 270) with which ARCore shows the delivered image in the
  /// view set by ArcoreSession::set_display_geometry, read from ArFrame_transformCoordinates2d
  /// (so it holds for any sensor orientation). Pass it to the display transform. 0 before the
  /// first frame.
  [[nodiscard]] int display_rotation() const;

  /// ARCore's hit test (ArFrame_hitTest) from a view pixel on the latest frame: the nearest hit on
  /// a tracked plane inside its polygon, with the plane id the frames use. Nothing when not
  /// tracking or nothing is hit.
  [[nodiscard]] std::optional<HitResult> hit_test(glm::vec2 view_pixel) const;

  struct Impl;

 private:
  explicit ArcoreSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::ar
