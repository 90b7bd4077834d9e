#pragma once
// Handing what the app exported to other apps (the share sheet on either phone).
//
// Thread-safe: pure functions over the file system.

#include <string>

namespace posable::mobile {

/// The most recently written file in `folder` that can be shared: a GLB export or a PNG
/// screenshot ("" when there is none). Ties go to the later name.
std::string newest_export(const std::string& folder);

/// The MIME type to announce a file with: "model/gltf-binary" (.glb), "model/gltf+json"
/// (.gltf), "image/png", else "application/octet-stream".
const char* mime_type(const std::string& path);

}  // namespace posable::mobile
