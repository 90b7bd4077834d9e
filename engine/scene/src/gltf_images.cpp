#include "gltf_images.h"

#include <algorithm>

#include <stb_image.h>

namespace posable::scene::detail {

namespace {

std::string label_of(int index, const std::string& name) {
  return "image " + std::to_string(index) + " ('" + name + "')";
}

// Decodes image `index` into the stash; false, with a warning, where it does not decode.
bool decode_pixels(const unsigned char* bytes, int size, const std::string& label,
                   ImageStash& stash, int index) {
  int w = 0;
  int h = 0;
  std::string why;
  Bytes pixels = decode_rgba8(bytes, static_cast<std::size_t>(size), w, h, why);
  if (pixels.empty()) {
    stash.warnings.push_back(label + " can't be decoded (" + why + "); its texture is left out");
    return false;
  }
  stash.rgba[index] = std::move(pixels);
  return true;
}

}  // namespace

bool decode_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
  auto* stash = static_cast<ImageStash*>(user);
  if (size <= 0) return true;
  stash->encoded[index].assign(bytes, bytes + size);
  int w = 0;
  int h = 0;
  int c = 0;
  const std::string label = label_of(index, image->name);
  if (!stbi_info_from_memory(bytes, size, &w, &h, &c) || w <= 0 || h <= 0) {
    stash->warnings.push_back(label + " can't be decoded; its texture is left out");
    return true;
  }
  const std::uint64_t area = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
  if (area > stash->limits.max_image_pixels) {
    stash->warnings.push_back(label + " has " + std::to_string(w) + " x " + std::to_string(h) +
                              " pixels, more than the " +
                              std::to_string(stash->limits.max_image_pixels) +
                              " Posable decodes; its texture is left out");
    return true;
  }
  if (stash->pixels + area > stash->limits.max_texture_pixels) {
    stash->warnings.push_back(label + " would take the textures past " +
                              std::to_string(stash->limits.max_texture_pixels) +
                              " pixels in all, the most Posable decodes; its texture is left out");
    return true;
  }
  stash->pixels += area;
  if (stash->images == Images::decoded && !decode_pixels(bytes, size, label, *stash, index)) {
    return true;
  }
  // The size alone marks the image taken; its pixels, if any, are in the stash (base colour
  // images are decoded once the materials are known, by decode_base_color_images()).
  image->width = w;
  image->height = h;
  return true;
}

// With Images::base_color: decodes the images taken (sized by decode_image) that a material's
// base colour texture shows. One that does not decode is left out, with its warning, as it would
// have been had every image been decoded.
void decode_base_color_images(tinygltf::Model& m, ImageStash& stash) {
  std::vector<char> shown(m.images.size(), 0);
  for (const tinygltf::Material& material : m.materials) {
    const int t = material.pbrMetallicRoughness.baseColorTexture.index;
    if (t < 0 || static_cast<std::size_t>(t) >= m.textures.size()) continue;
    const int source = m.textures[static_cast<std::size_t>(t)].source;
    if (source >= 0 && static_cast<std::size_t>(source) < shown.size()) shown[source] = 1;
  }
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    tinygltf::Image& image = m.images[i];
    const int index = static_cast<int>(i);
    const auto encoded = stash.encoded.find(index);
    if (!shown[i] || image.width <= 0 || image.height <= 0 || encoded == stash.encoded.end()) {
      continue;
    }
    const Bytes& bytes = encoded->second;
    if (!decode_pixels(bytes.data(), static_cast<int>(bytes.size()), label_of(index, image.name),
                       stash, index)) {
      image.width = image.height = 0;  // not taken
    }
  }
}

void copy_images_and_materials(const tinygltf::Model& m, ImageStash& stash, Model& model) {
  std::vector<int> usable(m.images.size(), -1);
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    const tinygltf::Image& src = m.images[i];
    const int index = static_cast<int>(i);
    Image image;
    image.name = src.name;
    if (const auto enc = stash.encoded.find(index); enc != stash.encoded.end()) {
      image.encoded = std::move(enc->second);
    }
    // Taken by decode_image: within the limits, and decoded where asked to be.
    const bool taken = src.width > 0 && src.height > 0;
    if (const auto pixels = stash.rgba.find(index); taken && pixels != stash.rgba.end()) {
      image.rgba = std::move(pixels->second);
    }
    if (taken) {
      image.width = src.width;
      image.height = src.height;
    }
    if (image.encoded.size() >= 4 && image.encoded[0] == 0x89 && image.encoded[1] == 'P') {
      image.mime_type = "image/png";
    } else if (image.encoded.size() >= 3 && image.encoded[0] == 0xFF && image.encoded[1] == 0xD8) {
      image.mime_type = "image/jpeg";
    }
    if (!taken || image.mime_type.empty()) continue;  // warned in decode_image
    usable[i] = static_cast<int>(model.images.size());
    model.images.push_back(std::move(image));
  }
  for (const tinygltf::Sampler& s : m.samplers) {
    model.samplers.push_back({s.magFilter, s.minFilter, s.wrapS, s.wrapT});
  }
  std::vector<int> texture_map(m.textures.size(), -1);
  for (std::size_t t = 0; t < m.textures.size(); ++t) {
    const tinygltf::Texture& src = m.textures[t];
    if (src.source < 0 || static_cast<std::size_t>(src.source) >= usable.size() ||
        usable[static_cast<std::size_t>(src.source)] < 0) {
      continue;
    }
    Texture texture;
    texture.image = usable[static_cast<std::size_t>(src.source)];
    if (src.sampler >= 0 && static_cast<std::size_t>(src.sampler) < model.samplers.size()) {
      texture.sampler = src.sampler;
    }
    texture_map[t] = static_cast<int>(model.textures.size());
    model.textures.push_back(texture);
  }
  const auto ref = [&](int index, int uv_set, double scale) {
    TextureRef r;
    if (index >= 0 && static_cast<std::size_t>(index) < texture_map.size()) {
      r.texture = texture_map[static_cast<std::size_t>(index)];
    }
    r.uv_set = std::max(0, uv_set);
    r.scale = static_cast<float>(scale);
    return r;
  };
  for (const tinygltf::Material& src : m.materials) {
    Material mat;
    mat.name = src.name;
    const auto& pbr = src.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      mat.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                 pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
    }
    mat.base_color_texture = ref(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, 1.0);
    mat.metallic = static_cast<float>(pbr.metallicFactor);
    mat.roughness = static_cast<float>(pbr.roughnessFactor);
    mat.metallic_roughness_texture =
        ref(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord, 1.0);
    mat.normal_texture =
        ref(src.normalTexture.index, src.normalTexture.texCoord, src.normalTexture.scale);
    mat.occlusion_texture = ref(src.occlusionTexture.index, src.occlusionTexture.texCoord,
                                src.occlusionTexture.strength);
    mat.emissive_texture = ref(src.emissiveTexture.index, src.emissiveTexture.texCoord, 1.0);
    if (src.emissiveFactor.size() == 3) {
      mat.emissive = glm::vec3(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
    }
    mat.alpha_mode = src.alphaMode == "MASK"    ? AlphaMode::Mask
                     : src.alphaMode == "BLEND" ? AlphaMode::Blend
                                                : AlphaMode::Opaque;
    mat.alpha_cutoff = static_cast<float>(src.alphaCutoff);
    mat.double_sided = src.doubleSided;
    model.materials.push_back(mat);
  }
}

}  // namespace posable::scene::detail
