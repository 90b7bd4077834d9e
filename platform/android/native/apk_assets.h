#pragma once
// The APK's assets/ through AAssetManager, as the reader mobile::extract_assets copies from.
//
// Thread: any (AAssetManager is thread-safe); one reader per thread.

#include <mobile/bundled_assets.h>

struct AAssetManager;

namespace posable::android {

class ApkAssets final : public mobile::AssetReader {
 public:
  explicit ApkAssets(AAssetManager* manager) : manager_(manager) {}
  std::vector<std::string> list(const std::string& folder) override;
  bool read(const std::string& path, std::vector<std::uint8_t>& bytes) override;

 private:
  AAssetManager* manager_ = nullptr;
};

}  // namespace posable::android
