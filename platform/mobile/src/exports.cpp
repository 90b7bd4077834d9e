#include <mobile/exports.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace posable::mobile {
namespace fs = std::filesystem;
namespace {

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::string newest_export(const std::string& folder) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) return {};
  fs::path best;
  fs::file_time_type best_time{};
  for (const fs::directory_entry& entry : it) {
    const std::string ext = lower_extension(entry.path());
    if (ext != ".glb" && ext != ".png") continue;
    if (!entry.is_regular_file(ec)) continue;
    const fs::file_time_type time = entry.last_write_time(ec);
    if (ec) continue;
    if (best.empty() || time > best_time || (time == best_time && entry.path() > best)) {
      best = entry.path();
      best_time = time;
    }
  }
  return best.string();
}

const char* mime_type(const std::string& path) {
  const std::string ext = lower_extension(fs::path(path));
  if (ext == ".glb") return "model/gltf-binary";
  if (ext == ".gltf") return "model/gltf+json";
  if (ext == ".png") return "image/png";
  return "application/octet-stream";
}

}  // namespace posable::mobile
