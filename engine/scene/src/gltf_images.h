#pragma once
// A glTF file's images, textures, samplers and materials as scene::Model's. Images are decoded as
// tinygltf loads them (decode_image, its image callback), to RGBA8 with stb_image, which reads
// 8- and 16-bit PNG (16 bits are rounded to 8), palette and grey PNGs and baseline and progressive
// JPEG; images too large for the limits, or that don't decode, are left out with a warning. Kept
// encoded (Images::encoded, and with Images::base_color those no base colour texture shows), an
// image is checked by its header alone.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <scene/import.h>
#include <scene/model.h>
#include <tiny_gltf.h>

#include "import_formats.h"

namespace posable::scene::detail {

/// What decode_image keeps while tinygltf loads: each image's encoded bytes and (where decoded)
/// RGBA8 pixels, the warnings, and the pixels taken so far (against the limits).
struct ImageStash {
  const ImportLimits& limits;
  Images images = Images::decoded;
  std::map<int, Bytes> encoded;
  std::map<int, Bytes> rgba;
  std::vector<std::string> warnings;
  std::uint64_t pixels = 0;  // taken so far
};

/// tinygltf's image loader: keeps the encoded bytes in the ImageStash `user` points at and
/// decodes them there (the tinygltf image gets the size alone). Never fails the load.
bool decode_image(tinygltf::Image* image, int index, std::string* err, std::string* warn,
                  int req_width, int req_height, const unsigned char* bytes, int size, void* user);

/// Appends the images (moved out of `stash`), their textures and samplers, and the materials to
/// `model`. Textures whose image was left out are left out too; materials keep their indices.
/// With Images::base_color, once tinygltf has loaded: decodes into the stash the images that
/// decode_image took and a material's base colour texture shows. One that does not decode is
/// left out with its warning (its size in `m` is cleared), as with Images::decoded.
void decode_base_color_images(tinygltf::Model& m, ImageStash& stash);

void copy_images_and_materials(const tinygltf::Model& m, ImageStash& stash, Model& model);

}  // namespace posable::scene::detail
