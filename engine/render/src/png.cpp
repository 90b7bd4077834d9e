#include <render/renderer.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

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
  const std::string temp = path + ".tmp";
  {
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    if (!file) return "cannot open " + temp + " for writing";
    file.write(reinterpret_cast<const char*>(encoded.data()),
               static_cast<std::streamsize>(encoded.size()));
    if (!file) return "cannot write " + temp;
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    return "cannot move " + temp + " to " + path;
  }
  return {};
}

}  // namespace posable::render
