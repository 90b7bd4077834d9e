#pragma once
// YCbCr 4:2:0 camera images (ar/yuv_image.h) to RGBA8 on the CPU, for sources whose consumer wants
// RGBA (the desktop renderer's background, the recorder). Thread-safe: pure functions over
// caller-owned memory.

#include <ar/frame.h>
#include <ar/result.h>
#include <ar/yuv_image.h>

#include <cstdint>
#include <string>

namespace posable::ar {

/// Checks that the planes are present and large enough for the image size (chroma planes
/// (width + 1) / 2 by (height + 1) / 2) and that strides are positive and cover a row. The message
/// names the plane and the problem.
Status check_yuv(const YuvImage& image);

/// Converts to RGBA8 (alpha 255) into `rgba`, rows `rgba_stride` bytes apart. Each chroma sample
/// serves its 2x2 block of luma samples. Precondition: check_yuv(image) succeeded.
void yuv_to_rgba(const YuvImage& image, std::uint8_t* rgba, int rgba_stride);

/// The same into a new, tightly packed CpuImage; an empty image (and `error` set) when the planes
/// fail check_yuv.
CpuImage yuv_to_rgba(const YuvImage& image, std::string* error = nullptr);

}  // namespace posable::ar
