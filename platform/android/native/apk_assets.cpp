#include "apk_assets.h"

#include <android/asset_manager.h>

namespace posable::android {

std::vector<std::string> ApkAssets::list(const std::string& folder) {
  std::vector<std::string> names;
  AAssetDir* dir = AAssetManager_openDir(manager_, folder.c_str());
  if (dir == nullptr) return names;
  while (const char* name = AAssetDir_getNextFileName(dir)) names.emplace_back(name);
  AAssetDir_close(dir);
  return names;
}

bool ApkAssets::read(const std::string& path, std::vector<std::uint8_t>& bytes) {
  AAsset* asset = AAssetManager_open(manager_, path.c_str(), AASSET_MODE_STREAMING);
  if (asset == nullptr) return false;
  const off64_t length = AAsset_getLength64(asset);
  bool ok = length >= 0;
  if (ok) {
    bytes.resize(static_cast<std::size_t>(length));
    std::size_t done = 0;
    while (ok && done < bytes.size()) {
      const int got = AAsset_read(asset, bytes.data() + done, bytes.size() - done);
      ok = got > 0;
      if (ok) done += static_cast<std::size_t>(got);
    }
  }
  AAsset_close(asset);
  return ok;
}

}  // namespace posable::android
