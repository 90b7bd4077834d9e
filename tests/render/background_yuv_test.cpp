// The camera image from its YCbCr planes, as phones hand it over: every layout the renderer takes
// (NV12, NV21, planar; padded rows; full and video range; BT.601 and 709) draws what the CPU
// conversion of the same planes gives, and layouts it cannot take are refused.

#include <gtest/gtest.h>

#include <ar/yuv.h>

#include "render_test_support.h"

namespace posable::render {
namespace {

enum class Layout { Nv12, Nv21, Planar };

struct Case {
  Layout layout;
  bool full_range;
  bool bt709;
  int padding;  // extra bytes at the end of every row
};

// A test card: smooth luma ramps and chroma that turns around the colour wheel, in code values
// that stay inside video range so every case can use them.
struct Planes {
  int w = 96;
  int h = 64;
  std::vector<std::uint8_t> y, chroma_a, chroma_b;
  ar::YuvImage ar_image;
  YuvView view;
};

Planes make_planes(const Case& c) {
  Planes p;
  const int cw = p.w / 2;
  const int ch = p.h / 2;
  const int y_stride = p.w + c.padding;
  const int c_pixel = c.layout == Layout::Planar ? 1 : 2;
  const int c_stride = cw * c_pixel + c.padding * c_pixel;
  p.y.assign(static_cast<std::size_t>(y_stride) * p.h, 0);
  p.chroma_a.assign(static_cast<std::size_t>(c_stride) * ch, 0);
  p.chroma_b.assign(static_cast<std::size_t>(c_stride) * ch, 0);
  for (int r = 0; r < p.h; ++r) {
    for (int x = 0; x < p.w; ++x) p.y[r * y_stride + x] = std::uint8_t(20 + (x * 2 + r) % 200);
  }
  for (int r = 0; r < ch; ++r) {
    for (int x = 0; x < cw; ++x) {
      const double a = 0.06 * x + 0.05 * r;  // slowly: neighbouring blocks differ little
      const auto cb = std::uint8_t(128 + 90 * std::cos(a));
      const auto cr = std::uint8_t(128 + 90 * std::sin(a));
      if (c.layout == Layout::Planar) {
        p.chroma_a[r * c_stride + x] = cb;
        p.chroma_b[r * c_stride + x] = cr;
      } else {
        const bool cb_first = c.layout == Layout::Nv12;
        p.chroma_a[r * c_stride + 2 * x] = cb_first ? cb : cr;
        p.chroma_a[r * c_stride + 2 * x + 1] = cb_first ? cr : cb;
      }
    }
  }
  ar::YuvImage& a = p.ar_image;
  a.width = p.w;
  a.height = p.h;
  a.y = {p.y.data(), p.w, p.h, y_stride, 1};
  const std::uint8_t* base = p.chroma_a.data();
  if (c.layout == Layout::Planar) {
    a.cb = {base, cw, ch, c_stride, 1};
    a.cr = {p.chroma_b.data(), cw, ch, c_stride, 1};
  } else {
    a.cb = {c.layout == Layout::Nv12 ? base : base + 1, cw, ch, c_stride, 2};
    a.cr = {c.layout == Layout::Nv12 ? base + 1 : base, cw, ch, c_stride, 2};
  }
  a.range = c.full_range ? ar::YuvRange::Full : ar::YuvRange::Video;
  a.matrix = c.bt709 ? ar::YuvMatrix::Bt709 : ar::YuvMatrix::Bt601;
  auto plane = [](const ar::ImagePlane& q) {
    return YuvView::Plane{q.data, q.width, q.height, q.row_stride, q.pixel_stride};
  };
  p.view = {plane(a.y), plane(a.cb), plane(a.cr), c.full_range, c.bt709};
  return p;
}

class BackgroundYuv : public ::testing::TestWithParam<Case> {};

TEST_P(BackgroundYuv, DrawsWhatTheCpuConversionGives) {
  testing::Gpu gpu = testing::make_gpu(ContextApi::Gles3);
  ASSERT_TRUE(gpu.renderer) << gpu.error;
  const Planes p = make_planes(GetParam());
  ASSERT_TRUE(can_draw_yuv(p.view));
  std::string error;
  const ar::CpuImage reference = ar::yuv_to_rgba(p.ar_image, &error);
  ASSERT_TRUE(error.empty()) << error;

  // The view is the image's own size, so every view pixel is one image pixel. The CPU gives each
  // pixel its 2x2 block's chroma; the GPU filters chroma between neighbouring blocks, which here
  // differ by about 5 code values in each direction (up to half of each blends in, about 7 levels
  // of RGB), and a swapped or misread chroma plane would be off by tens.
  FrameParams params;
  params.camera.intrinsics = {100.0f, 100.0f, 47.5f, 31.5f, p.w, p.h};
  params.camera.display = {{p.w, p.h}, 0};
  params.background_yuv = p.view;
  params.draw_model = false;
  std::vector<std::uint8_t> out;
  ASSERT_EQ(gpu.renderer->draw_to_image(params, out), "");
  EXPECT_EQ(gpu.renderer->take_gl_error(), "");
  ASSERT_EQ(out.size(), static_cast<std::size_t>(p.w) * p.h * 4);
  int worst = 0;
  for (int r = 1; r < p.h - 1; ++r) {
    for (int x = 1; x < p.w - 1; ++x) {
      for (int k = 0; k < 3; ++k) {
        const int got = out[(static_cast<std::size_t>(r) * p.w + x) * 4 + k];
        const int want =
            reference.data()[static_cast<std::size_t>(r) * reference.stride + x * 4 + k];
        worst = std::max(worst, std::abs(got - want));
      }
    }
  }
  EXPECT_LE(worst, 8);
}

INSTANTIATE_TEST_SUITE_P(Layouts, BackgroundYuv,
                         ::testing::Values(Case{Layout::Nv12, true, false, 0},
                                           Case{Layout::Nv21, true, false, 6},
                                           Case{Layout::Planar, false, true, 3},
                                           Case{Layout::Nv12, false, true, 10}));

TEST(BackgroundYuv, RefusesLayoutsItCannotTake) {
  Planes p = make_planes({Layout::Nv12, true, false, 0});
  EXPECT_TRUE(can_draw_yuv(p.view));
  YuvView odd = p.view;
  odd.cb.row_stride += 1;  // CbCr pairs would straddle rows
  odd.cr.row_stride += 1;
  EXPECT_FALSE(can_draw_yuv(odd));
  YuvView apart = p.view;
  apart.cr.data += 8;  // pixel stride 2 but not one interleaved buffer
  EXPECT_FALSE(can_draw_yuv(apart));
  YuvView small = p.view;
  small.cb.height = 3;
  EXPECT_FALSE(can_draw_yuv(small));
  YuvView none = p.view;
  none.y.data = nullptr;
  EXPECT_FALSE(can_draw_yuv(none));
}

}  // namespace
}  // namespace posable::render
