#include <ar/yuv.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace posable::ar {
namespace {

// The conversion in 16.16 fixed point: R = ys (Y - y0) + rv (Cr - 128), G = ys (Y - y0) - gu (Cb -
// 128) - gv (Cr - 128), B = ys (Y - y0) + bu (Cb - 128).
struct Coefficients {
  int y0 = 0;
  std::int32_t ys = 0;
  std::int32_t rv = 0;
  std::int32_t gu = 0;
  std::int32_t gv = 0;
  std::int32_t bu = 0;
};

std::int32_t fixed(double v) { return static_cast<std::int32_t>(std::lround(v * 65536.0)); }

Coefficients coefficients(YuvRange range, YuvMatrix matrix) {
  // Luma weights (Kr, Kb) of the matrix; the chroma factors follow from them.
  const double kr = matrix == YuvMatrix::Bt709 ? 0.2126 : 0.299;
  const double kb = matrix == YuvMatrix::Bt709 ? 0.0722 : 0.114;
  const double kg = 1.0 - kr - kb;
  const double y_scale = range == YuvRange::Video ? 255.0 / 219.0 : 1.0;
  const double c_scale = range == YuvRange::Video ? 255.0 / 224.0 : 1.0;
  Coefficients c;
  c.y0 = range == YuvRange::Video ? 16 : 0;
  c.ys = fixed(y_scale);
  c.rv = fixed(c_scale * 2.0 * (1.0 - kr));
  c.bu = fixed(c_scale * 2.0 * (1.0 - kb));
  c.gu = fixed(c_scale * 2.0 * (1.0 - kb) * kb / kg);
  c.gv = fixed(c_scale * 2.0 * (1.0 - kr) * kr / kg);
  return c;
}

std::uint8_t clamp_byte(std::int32_t v) {
  return static_cast<std::uint8_t>(std::clamp((v + 32768) >> 16, 0, 255));
}

Status check_plane(const ImagePlane& p, const char* name, int width, int height) {
  const std::string n = name;
  if (p.data == nullptr) return Status::failure("YUV image: the " + n + " plane has no data");
  if (p.width < width || p.height < height) {
    return Status::failure("YUV image: the " + n + " plane is " + std::to_string(p.width) + "x" +
                           std::to_string(p.height) + " but needs " + std::to_string(width) + "x" +
                           std::to_string(height));
  }
  if (p.pixel_stride < 1 || p.row_stride < (width - 1) * p.pixel_stride + 1) {
    return Status::failure("YUV image: the " + n + " plane's strides (row " +
                           std::to_string(p.row_stride) + ", pixel " +
                           std::to_string(p.pixel_stride) + ") do not cover a row of " +
                           std::to_string(width) + " samples");
  }
  return {};
}

}  // namespace

Status check_yuv(const YuvImage& image) {
  if (image.width <= 0 || image.height <= 0) {
    return Status::failure("YUV image: size " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + " is empty");
  }
  const int cw = (image.width + 1) / 2;
  const int ch = (image.height + 1) / 2;
  if (Status s = check_plane(image.y, "Y", image.width, image.height); !s) return s;
  if (Status s = check_plane(image.cb, "Cb", cw, ch); !s) return s;
  return check_plane(image.cr, "Cr", cw, ch);
}

void yuv_to_rgba(const YuvImage& image, std::uint8_t* rgba, int rgba_stride) {
  const Coefficients k = coefficients(image.range, image.matrix);
  const int cw = (image.width + 1) / 2;
  // One row of chroma terms serves two rows of luma.
  std::vector<std::int32_t> red(static_cast<std::size_t>(cw));
  std::vector<std::int32_t> green(static_cast<std::size_t>(cw));
  std::vector<std::int32_t> blue(static_cast<std::size_t>(cw));
  for (int row = 0; row < image.height; ++row) {
    if (row % 2 == 0) {
      const std::uint8_t* cb =
          image.cb.data + static_cast<std::ptrdiff_t>(row / 2) * image.cb.row_stride;
      const std::uint8_t* cr =
          image.cr.data + static_cast<std::ptrdiff_t>(row / 2) * image.cr.row_stride;
      for (int i = 0; i < cw; ++i) {
        const std::int32_t u = cb[static_cast<std::ptrdiff_t>(i) * image.cb.pixel_stride] - 128;
        const std::int32_t v = cr[static_cast<std::ptrdiff_t>(i) * image.cr.pixel_stride] - 128;
        red[static_cast<std::size_t>(i)] = k.rv * v;
        green[static_cast<std::size_t>(i)] = -k.gu * u - k.gv * v;
        blue[static_cast<std::size_t>(i)] = k.bu * u;
      }
    }
    const std::uint8_t* y = image.y.data + static_cast<std::ptrdiff_t>(row) * image.y.row_stride;
    std::uint8_t* out = rgba + static_cast<std::ptrdiff_t>(row) * rgba_stride;
    for (int x = 0; x < image.width; ++x) {
      const std::int32_t l =
          k.ys * (y[static_cast<std::ptrdiff_t>(x) * image.y.pixel_stride] - k.y0);
      const auto c = static_cast<std::size_t>(x / 2);
      out[4 * x + 0] = clamp_byte(l + red[c]);
      out[4 * x + 1] = clamp_byte(l + green[c]);
      out[4 * x + 2] = clamp_byte(l + blue[c]);
      out[4 * x + 3] = 255;
    }
  }
}

CpuImage yuv_to_rgba(const YuvImage& image, std::string* error) {
  if (Status s = check_yuv(image); !s) {
    if (error != nullptr) *error = s.message();
    return {};
  }
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
  yuv_to_rgba(image, pixels->data(), image.width * 4);
  CpuImage out;
  out.format = PixelFormat::Rgba8;
  out.width = image.width;
  out.height = image.height;
  out.stride = image.width * 4;
  out.pixels = std::move(pixels);
  return out;
}

}  // namespace posable::ar
