#pragma once
// The bundled assets as a real folder. The core reads its sample models and font from a folder
// (app::Host::asset_dir); an Android APK keeps them inside the package, readable only through
// AAssetManager. They are copied out once per install of the app, into the app's files folder.
//
// Thread: any; one call at a time per destination.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace posable::mobile {

/// Reads the bundled assets (Android: AAssetManager over the APK's assets/).
class AssetReader {
 public:
  virtual ~AssetReader() = default;
  /// The names of the files directly in `folder` ("models"); empty when there is none.
  virtual std::vector<std::string> list(const std::string& folder) = 0;
  /// The bytes of `path` ("models/trex.glb"); false when it cannot be read.
  virtual bool read(const std::string& path, std::vector<std::uint8_t>& bytes) = 0;
};

/// Copies every file of `folders` (one level, as the APK holds them) into `destination`, unless
/// the copy there was made for the same `stamp` (the APK's size and modification time: a new
/// install or update changes it). The copy is made beside the destination and renamed into place
/// with its stamp written last, so a half-made copy is never taken for a whole one: after a crash
/// the next call copies again. A folder with no files, a name that would leave its folder, or a
/// file that cannot be read or written is an error, and the old copy stays. Returns "" or the
/// problem.
std::string extract_assets(AssetReader& reader, std::span<const std::string> folders,
                           const std::string& destination, const std::string& stamp);

}  // namespace posable::mobile
