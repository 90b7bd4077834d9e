#include "image_convert.h"

#include <opencv2/imgproc.hpp>

namespace posable::ar {

CpuImage to_cpu_image(const cv::Mat& bgr, PixelFormat format) {
  CpuImage image;
  image.format = format;
  image.width = bgr.cols;
  image.height = bgr.rows;
  const int channels = image.channels();
  image.stride = bgr.cols * channels;
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(static_cast<std::size_t>(image.stride) *
                                                            static_cast<std::size_t>(bgr.rows));
  cv::Mat out(bgr.rows, bgr.cols, CV_8UC(channels), pixels->data());
  cv::cvtColor(bgr, out, channels == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGR2RGBA);
  image.pixels = std::move(pixels);
  return image;
}

cv::Mat to_bgr(const CpuImage& image) {
  cv::Mat bgr;
  if (image.empty()) return bgr;
  // OpenCV wants a non-const pointer for a header; the data is only read.
  const cv::Mat in(image.height, image.width, CV_8UC(image.channels()),
                   const_cast<std::uint8_t*>(image.data()), static_cast<std::size_t>(image.stride));
  cv::cvtColor(in, bgr, image.format == PixelFormat::Rgb8 ? cv::COLOR_RGB2BGR : cv::COLOR_RGBA2BGR);
  return bgr;
}

}  // namespace posable::ar
