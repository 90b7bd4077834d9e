#pragma once
// BGR OpenCV images <-> the module's CPU images.

#include <ar/frame.h>

#include <opencv2/core.hpp>

namespace posable::ar {

/// Copies a BGR (CV_8UC3) image into a new RGB8 or RGBA8 CPU image with tight rows.
CpuImage to_cpu_image(const cv::Mat& bgr, PixelFormat format);

/// A BGR copy of a CPU image.
cv::Mat to_bgr(const CpuImage& image);

}  // namespace posable::ar
