#pragma once
// A camera image as the phones deliver it: 4:2:0 YCbCr in two or three planes with their own row
// and pixel strides. ARKit's captured CVPixelBuffer is bi-planar (a Y plane and one plane of
// interleaved Cb, Cr: NV12); ARCore's CPU image is Android's YUV_420_888 (three planes; on most
// devices U and V are interleaved views of one buffer with a pixel stride of 2, on some they are
// separate with a pixel stride of 1). One description covers all of them, so the renderer can
// take the planes as they are and the CPU conversion to RGBA (ar/yuv.h) is written once.

#include <cstdint>
#include <memory>

namespace posable::ar {

/// One plane: sample (column c, row r) is at data[r * row_stride + c * pixel_stride].
struct ImagePlane {
  const std::uint8_t* data = nullptr;
  int width = 0;         // samples per row
  int height = 0;        // rows
  int row_stride = 0;    // bytes from one row to the next (at least (width - 1) * pixel_stride + 1)
  int pixel_stride = 1;  // bytes from one sample to the next in a row (1 planar, 2 interleaved)
};

/// How the codes map to colour. Full range (JPEG, ARKit's 420f, Android's camera YUV_420_888):
/// Y, Cb, Cr in 0..255. Video range (420v): Y in 16..235, Cb and Cr in 16..240.
enum class YuvRange { Full, Video };
enum class YuvMatrix { Bt601, Bt709 };

/// A 4:2:0 YCbCr image: a full-size Y plane and Cb, Cr planes of half the size (rounded up), row 0
/// at the top. `owner` keeps the planes' memory alive (a locked pixel buffer, an acquired ArImage,
/// a vector), so the image may be handed to the renderer and released when the last copy goes.
struct YuvImage {
  int width = 0;
  int height = 0;
  ImagePlane y;
  ImagePlane cb;
  ImagePlane cr;
  YuvRange range = YuvRange::Full;
  YuvMatrix matrix = YuvMatrix::Bt601;
  std::shared_ptr<const void> owner;

  [[nodiscard]] bool empty() const { return y.data == nullptr || width <= 0 || height <= 0; }

  /// True when Cb and Cr are one interleaved plane, Cb first (NV12: ARKit, many Android devices
  /// report YUV_420_888 this way with V = U + 1). The renderer can then upload one two-channel
  /// texture for the chroma instead of two.
  [[nodiscard]] bool chroma_interleaved_cb_first() const {
    return cb.pixel_stride == 2 && cr.pixel_stride == 2 && cr.data == cb.data + 1 &&
           cb.row_stride == cr.row_stride;
  }
};

}  // namespace posable::ar
