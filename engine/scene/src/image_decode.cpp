#include <scene/import.h>

#include <algorithm>
#include <limits>

#include <stb_image.h>

#include "import_formats.h"

namespace posable::scene {

detail::Bytes detail::decode_rgba8(const std::uint8_t* bytes, std::size_t size, int& width,
                                   int& height, std::string& why) {
  width = height = 0;
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    why = "too large";
    return {};
  }
  int channels = 0;
  unsigned char* pixels =
      stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 4);
  if (pixels == nullptr) {
    why = stbi_failure_reason();
    width = height = 0;
    return {};
  }
  Bytes out(pixels,
            pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return out;
}

namespace {

// Per image: a material's base colour shows it, and it has its file bytes but no pixels yet.
std::vector<bool> to_decode(const Model& model) {
  std::vector<bool> shown(model.images.size(), false);
  for (const Material& m : model.materials) {
    const int t = m.base_color_texture.texture;
    if (t < 0 || static_cast<std::size_t>(t) >= model.textures.size()) continue;
    const int image = model.textures[static_cast<std::size_t>(t)].image;
    if (image >= 0 && static_cast<std::size_t>(image) < shown.size()) shown[image] = true;
  }
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    shown[i] = shown[i] && model.images[i].rgba.empty() && !model.images[i].encoded.empty();
  }
  return shown;
}

}  // namespace

bool has_base_color_to_decode(const Model& model) {
  const std::vector<bool> wanted = to_decode(model);
  return std::find(wanted.begin(), wanted.end(), true) != wanted.end();
}

std::vector<std::string> decode_base_color_images(Model& model) {
  const std::vector<bool> wanted = to_decode(model);
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    Image& image = model.images[i];
    if (!wanted[i]) continue;
    int w = 0;
    int h = 0;
    std::string why;
    detail::Bytes pixels =
        detail::decode_rgba8(image.encoded.data(), image.encoded.size(), w, h, why);
    if (pixels.empty() || w != image.width || h != image.height) {
      warnings.push_back("image " + std::to_string(i) + " ('" + image.name +
                         "') can't be decoded (" +
                         (pixels.empty() ? why : std::string("its size changed")) +
                         "); it is drawn without its texture");
      continue;
    }
    image.rgba = std::move(pixels);
  }
  return warnings;
}

}  // namespace posable::scene
