#include <ar/yuv.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace posable::ar {
namespace {

// A YCbCr image held in vectors, in one of the layouts devices use.
enum class Layout { Nv12, Nv21, I420 };

struct OwnedYuv {
  std::vector<std::uint8_t> y, chroma, cb, cr;
  YuvImage image;
};

// Each luma sample from `luma(x, y)`, each chroma pair from `chroma(i, j)`; rows padded with 0xEE.
template <class Luma, class Chroma>
OwnedYuv make(int w, int h, Layout layout, int pad, Luma luma, Chroma chroma) {
  OwnedYuv o;
  const int cw = (w + 1) / 2;
  const int ch = (h + 1) / 2;
  const int ys = w + pad;
  o.y.assign(static_cast<std::size_t>(ys) * h, 0xEE);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) o.y[static_cast<std::size_t>(y * ys + x)] = luma(x, y);
  }
  o.image.width = w;
  o.image.height = h;
  o.image.y = {o.y.data(), w, h, ys, 1};
  if (layout == Layout::I420) {
    const int cs = cw + pad;
    o.cb.assign(static_cast<std::size_t>(cs) * ch, 0xEE);
    o.cr.assign(static_cast<std::size_t>(cs) * ch, 0xEE);
    for (int j = 0; j < ch; ++j) {
      for (int i = 0; i < cw; ++i) {
        const auto [u, v] = chroma(i, j);
        o.cb[static_cast<std::size_t>(j * cs + i)] = u;
        o.cr[static_cast<std::size_t>(j * cs + i)] = v;
      }
    }
    o.image.cb = {o.cb.data(), cw, ch, cs, 1};
    o.image.cr = {o.cr.data(), cw, ch, cs, 1};
  } else {
    const int cs = 2 * cw + pad;
    o.chroma.assign(static_cast<std::size_t>(cs) * ch, 0xEE);
    const int first = layout == Layout::Nv12 ? 0 : 1;
    for (int j = 0; j < ch; ++j) {
      for (int i = 0; i < cw; ++i) {
        const auto [u, v] = chroma(i, j);
        o.chroma[static_cast<std::size_t>(j * cs + 2 * i + first)] = u;
        o.chroma[static_cast<std::size_t>(j * cs + 2 * i + 1 - first)] = v;
      }
    }
    o.image.cb = {o.chroma.data() + first, cw, ch, cs, 2};
    o.image.cr = {o.chroma.data() + 1 - first, cw, ch, cs, 2};
  }
  return o;
}

// The conversion written out in floating point, as the standards give it.
glm::vec3 reference_rgb(float y, float cb, float cr, YuvRange range, YuvMatrix matrix) {
  const float kr = matrix == YuvMatrix::Bt709 ? 0.2126f : 0.299f;
  const float kb = matrix == YuvMatrix::Bt709 ? 0.0722f : 0.114f;
  const float kg = 1.0f - kr - kb;
  float l = y;
  float u = cb - 128.0f;
  float v = cr - 128.0f;
  if (range == YuvRange::Video) {
    l = (y - 16.0f) * 255.0f / 219.0f;
    u *= 255.0f / 224.0f;
    v *= 255.0f / 224.0f;
  }
  const float r = l + 2.0f * (1.0f - kr) * v;
  const float b = l + 2.0f * (1.0f - kb) * u;
  const float g = (l - kr * r - kb * b) / kg;
  return glm::clamp(glm::vec3(r, g, b), 0.0f, 255.0f);
}

TEST(Yuv, MatchesTheStandardsFormulasForEveryRangeAndMatrix) {
  for (const YuvRange range : {YuvRange::Full, YuvRange::Video}) {
    for (const YuvMatrix matrix : {YuvMatrix::Bt601, YuvMatrix::Bt709}) {
      // A 16x16 image whose 8x8 chroma samples sweep Cb and Cr over their whole range.
      auto luma = [](int x, int y) { return static_cast<std::uint8_t>((x * 16 + y) & 0xff); };
      auto chroma = [](int i, int j) {
        return std::pair<std::uint8_t, std::uint8_t>(static_cast<std::uint8_t>(i * 36),
                                                     static_cast<std::uint8_t>(255 - j * 36));
      };
      OwnedYuv o = make(16, 16, Layout::Nv12, 0, luma, chroma);
      o.image.range = range;
      o.image.matrix = matrix;
      const CpuImage rgba = yuv_to_rgba(o.image);
      ASSERT_FALSE(rgba.empty());
      for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
          const auto [u, v] = chroma(x / 2, y / 2);
          const glm::vec3 want = reference_rgb(luma(x, y), u, v, range, matrix);
          const std::uint8_t* px = rgba.data() + y * rgba.stride + 4 * x;
          for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(px[c], want[c], 0.51f) << "pixel " << x << "," << y << " channel " << c;
          }
          EXPECT_EQ(px[3], 255);
        }
      }
    }
  }
}

TEST(Yuv, GreyAndTheVideoRangeEndsMapToTheirColours) {
  auto flat = [](std::uint8_t y, std::uint8_t u, std::uint8_t v, YuvRange range) {
    OwnedYuv o = make(
        2, 2, Layout::I420, 0, [=](int, int) { return y; },
        [=](int, int) { return std::pair<std::uint8_t, std::uint8_t>(u, v); });
    o.image.range = range;
    const CpuImage rgba = yuv_to_rgba(o.image);
    return glm::ivec3(rgba.data()[0], rgba.data()[1], rgba.data()[2]);
  };
  EXPECT_EQ(flat(128, 128, 128, YuvRange::Full), glm::ivec3(128));
  EXPECT_EQ(flat(16, 128, 128, YuvRange::Video), glm::ivec3(0));
  EXPECT_EQ(flat(235, 128, 128, YuvRange::Video), glm::ivec3(255));
  // Full-range red (R 255, G 0, B 0) is Y 76, Cb 85, Cr 255.
  const glm::ivec3 red = flat(76, 85, 255, YuvRange::Full);
  EXPECT_GE(red.x, 250);
  EXPECT_LE(red.y, 3);
  EXPECT_LE(red.z, 3);
}

TEST(Yuv, EveryLayoutStrideAndOddSizeGivesTheSamePixels) {
  auto luma = [](int x, int y) { return static_cast<std::uint8_t>((x * 7 + y * 13) & 0xff); };
  auto chroma = [](int i, int j) {
    return std::pair<std::uint8_t, std::uint8_t>(static_cast<std::uint8_t>((i * 29 + j) & 0xff),
                                                 static_cast<std::uint8_t>((j * 31 + i) & 0xff));
  };
  for (const glm::ivec2 size : {glm::ivec2(33, 17), glm::ivec2(64, 48), glm::ivec2(1, 1)}) {
    const OwnedYuv nv12 = make(size.x, size.y, Layout::Nv12, 0, luma, chroma);
    const CpuImage want = yuv_to_rgba(nv12.image);
    ASSERT_EQ(want.width, size.x);
    ASSERT_EQ(want.height, size.y);
    for (const Layout layout : {Layout::Nv12, Layout::Nv21, Layout::I420}) {
      for (const int pad : {0, 3, 64}) {
        const OwnedYuv o = make(size.x, size.y, layout, pad, luma, chroma);
        EXPECT_EQ(o.image.chroma_interleaved_cb_first(), layout == Layout::Nv12);
        const CpuImage got = yuv_to_rgba(o.image);
        ASSERT_EQ(got.stride, size.x * 4);
        EXPECT_EQ(*got.pixels, *want.pixels)
            << "layout " << static_cast<int>(layout) << " pad " << pad;
      }
    }
  }
}

TEST(Yuv, UnusablePlanesAreRejectedWithAMessage) {
  auto luma = [](int, int) { return std::uint8_t{100}; };
  auto chroma = [](int, int) { return std::pair<std::uint8_t, std::uint8_t>(128, 128); };
  OwnedYuv o = make(8, 8, Layout::Nv21, 0, luma, chroma);
  EXPECT_TRUE(check_yuv(o.image).ok());

  YuvImage no_chroma = o.image;
  no_chroma.cr.data = nullptr;
  std::string error;
  EXPECT_TRUE(yuv_to_rgba(no_chroma, &error).empty());
  EXPECT_NE(error.find("Cr plane has no data"), std::string::npos) << error;

  YuvImage short_rows = o.image;
  short_rows.cb.row_stride = 4;  // 4 Cb samples with a pixel stride of 2 need 7 bytes
  EXPECT_NE(check_yuv(short_rows).message().find("Cb plane's strides"), std::string::npos);

  YuvImage small = o.image;
  small.y.height = 7;
  EXPECT_NE(check_yuv(small).message().find("Y plane is 8x7 but needs 8x8"), std::string::npos)
      << check_yuv(small).message();

  EXPECT_FALSE(check_yuv(YuvImage{}).ok());
}

}  // namespace
}  // namespace posable::ar
