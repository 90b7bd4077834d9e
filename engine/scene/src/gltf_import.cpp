// glTF 2.0 import. tinygltf parses; everything it hands over is checked before use, because
// tinygltf trusts accessor ranges and would let a hostile file read outside its buffers. The
// parts, one idea each: gltf_checks (the container and JSON before parsing), gltf_sandbox (what
// may be opened), gltf_accessors (checked buffer reads), gltf_images (images, textures,
// materials) and gltf_nodes (the node walk into meshes).

#include <algorithm>
#include <filesystem>
#include <limits>

#include <tiny_gltf.h>

#include "gltf_checks.h"
#include "gltf_images.h"
#include "gltf_nodes.h"
#include "gltf_sandbox.h"
#include "import_formats.h"

namespace posable::scene::detail {

namespace fs = std::filesystem;

void read_gltf(const std::string& path, const Bytes& bytes, bool binary, const ImportLimits& limits,
               Images images, LoadResult& out) {
  std::size_t json_at = 0;
  std::size_t json_size = bytes.size();
  if (binary) {
    out.error = check_glb(bytes, json_at, json_size);
    if (!out.ok()) return;
  }
  if (json_size > limits.max_json_bytes) {
    out.error = "the glTF JSON has " + std::to_string(json_size) + " bytes, more than the " +
                std::to_string(limits.max_json_bytes) +
                " Posable reads (its memory budget on a phone)";
    return;
  }
  out.error = check_json(reinterpret_cast<const char*>(bytes.data()) + json_at, json_size);
  if (!out.ok()) return;

  Sandbox box;
  std::error_code ec;
  box.root = fs::weakly_canonical(fs::absolute(fs::path(path), ec).parent_path(), ec);
  if (ec) {
    out.error = "can't resolve the model's folder (" + ec.message() + ")";
    return;
  }
  ImageStash stash{limits, images, {}, {}, {}, 0};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(sandbox_callbacks(box));
  loader.SetImageLoader(&decode_image, &stash);
  tinygltf::Model gltf;
  std::string err;
  std::string warn;
  const std::string base = box.root.string();
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    out.error = "the file is too large for glTF";
    return;
  }
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), size, base)
             : loader.LoadASCIIFromString(&gltf, &err, &warn,
                                          reinterpret_cast<const char*>(bytes.data()), size, base);
  if (!box.violation.empty()) {
    out.error = "a URI leads outside the model's folder (" + box.violation + ")";
    return;
  }
  if (!loaded) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    if (err.size() > 300) err = err.substr(0, 300) + "...";  // it may quote a whole data: URI
    out.error = "not a valid glTF file: " + (err.empty() ? std::string("unknown error") : err);
    return;
  }
  if (!warn.empty()) {
    std::size_t start = 0;
    while (start < warn.size()) {
      std::size_t end = warn.find('\n', start);
      if (end == std::string::npos) end = warn.size();
      if (end > start)
        out.warnings.push_back(warn.substr(start, std::min<std::size_t>(end - start, 300)));
      start = end + 1;
    }
  }
  if (images == Images::base_color) decode_base_color_images(gltf, stash);
  out.error = convert_gltf(gltf, stash, limits, out);
  out.warnings.insert(out.warnings.end(), stash.warnings.begin(), stash.warnings.end());
  if (!gltf.scenes.empty() || !gltf.nodes.empty()) {
    if (gltf.asset.version.rfind('2', 0) != 0) {
      out.warnings.push_back("asset.version is '" + gltf.asset.version + "', read as 2.0");
    }
  }
}

}  // namespace posable::scene::detail
