#pragma once
// The readers behind load_model, one per family of formats. Each gets the whole file in memory
// and fills `out.model` or sets `out.error` (a message without the file name; load_model adds it).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <scene/import.h>

namespace posable::scene::detail {

using Bytes = std::vector<std::uint8_t>;

/// glTF 2.0, JSON (`binary` false) or GLB. `path` locates the folder external URIs resolve in.
void read_gltf(const std::string& path, const Bytes& bytes, bool binary, const ImportLimits& limits,
               Images images, LoadResult& out);

/// The polygon formats, one mesh each.
void read_obj(std::string_view text, const ImportLimits& limits, LoadResult& out);
void read_ply(const Bytes& bytes, const ImportLimits& limits, LoadResult& out);
void read_off(std::string_view text, const ImportLimits& limits, LoadResult& out);
void read_stl(const Bytes& bytes, const ImportLimits& limits, LoadResult& out);

/// A PNG or JPEG decoded to RGBA8 (stb_image), with its size; empty where it does not decode,
/// with stb's reason in `why`. The one place images are decoded (image_decode.cpp).
Bytes decode_rgba8(const std::uint8_t* bytes, std::size_t size, int& width, int& height,
                   std::string& why);

}  // namespace posable::scene::detail
