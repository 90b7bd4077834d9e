#pragma once
// ARKit as a PoseSource: a thin adapter of the app's running ARSession (world tracking with
// horizontal plane detection and light estimation). arkit_source.mm only copies each new ARFrame
// into an ArkitFrameData; ArkitFrames (arkit_frames.h, plain C++) makes the frame. Which ARKit
// property fills which CameraFrame field is listed in ar/README.md.
//
// The camera image: ARFrame.capturedImage is an IOSurface-backed bi-planar YCbCr CVPixelBuffer.
// With ImageDelivery::Yuv the frame's `yuv` points into that buffer, retained and locked for
// reading until the last copy of the frame goes: nothing is copied on the CPU, and the renderer
// uploads the two planes (or maps them with a CVOpenGLESTextureCache, which needs no upload at
// all). With Rgba it is converted on the CPU; with None the frame carries no image.
//
// Threading: update() on the frame-loop thread, as for every PoseSource.

#include <ar/arkit_frames.h>
#include <ar/pose_source.h>

#include <memory>

#ifdef __OBJC__
@class ARSession;
#endif

namespace posable::ar {

class ArkitSource final : public PoseSource {
 public:
#ifdef __OBJC__
  /// `session` is the app's running ARSession; the source keeps a strong reference to it.
  static std::unique_ptr<ArkitSource> create(ARSession* session,
                                             ImageDelivery image = ImageDelivery::Rgba);
#endif
  ~ArkitSource() override;

  [[nodiscard]] SourceInfo info() const override;
  Update update(CameraFrame& frame) override;

  struct Impl;

 private:
  explicit ArkitSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posable::ar
