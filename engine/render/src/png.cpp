#include <base/atomic_file.h>
#include <render/renderer.h>
#include <stb/stb_image_write.h>

#include <string_view>

namespace posable::render {
namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::string write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
                      int height) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    return "cannot write " + path + ": the image is not " + std::to_string(width) + "x" +
           std::to_string(height) + " RGBA8";
  }
  std::vector<std::uint8_t> encoded;
  if (stbi_write_png_to_func(append_bytes, &encoded, width, height, 4, rgba.data(), width * 4) ==
      0) {
    return "cannot encode " + path + " as PNG";
  }
  return write_file_atomic(
             path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()))
      .message();
}

}  // namespace posable::render
