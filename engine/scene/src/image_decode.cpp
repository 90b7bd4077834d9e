#include <scene/import.h>

#include <stb_image.h>

namespace posable::scene {

std::vector<std::string> decode_base_color_images(Model& model) {
  std::vector<bool> shown(model.images.size(), false);
  for (const Material& m : model.materials) {
    const int t = m.base_color_texture.texture;
    if (t < 0 || static_cast<std::size_t>(t) >= model.textures.size()) continue;
    const int image = model.textures[static_cast<std::size_t>(t)].image;
    if (image >= 0 && static_cast<std::size_t>(image) < shown.size()) shown[image] = true;
  }
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    Image& image = model.images[i];
    if (!shown[i] || !image.rgba.empty() || image.encoded.empty()) continue;
    int w = 0;
    int h = 0;
    int c = 0;
    unsigned char* pixels = stbi_load_from_memory(
        image.encoded.data(), static_cast<int>(image.encoded.size()), &w, &h, &c, 4);
    if (pixels == nullptr || w != image.width || h != image.height) {
      warnings.push_back("image " + std::to_string(i) + " ('" + image.name + "') can't be decoded" +
                         (pixels == nullptr ? " (" + std::string(stbi_failure_reason()) + ")"
                                            : std::string(" (its size changed)")) +
                         "; it is drawn without its texture");
      stbi_image_free(pixels);
      continue;
    }
    image.rgba = std::vector<std::uint8_t>(pixels, pixels + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(pixels);
  }
  return warnings;
}

}  // namespace posable::scene
