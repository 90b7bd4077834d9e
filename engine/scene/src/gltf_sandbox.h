#pragma once
// What a glTF file may open besides itself: files beside it, in its folder or below, and data:
// URIs, nothing else. URIs are checked as text before tinygltf sees them (uri_problem), and every
// file tinygltf asks for goes through callbacks confined to the folder (sandbox_callbacks), so
// that a hostile file can't make Posable read /etc/passwd or write anything.

#include <filesystem>
#include <string>

#include <tiny_gltf.h>

namespace posable::scene::detail {

/// Why a URI may not be used, or empty when it is a data: URI or stays inside the model's folder
/// (percent-encoding decoded first).
std::string uri_problem(const std::string& uri);

/// The folder tinygltf may read in, and the first path it asked for outside it.
struct Sandbox {
  std::filesystem::path root;  // canonical
  std::string violation;
};

/// File-system callbacks for tinygltf that read only inside `box.root` and never write; `box`
/// must outlive the loader.
tinygltf::FsCallbacks sandbox_callbacks(Sandbox& box);

}  // namespace posable::scene::detail
