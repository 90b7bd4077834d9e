#include <base/atomic_file.h>
#include <mobile/bundled_assets.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

namespace posable::mobile {
namespace fs = std::filesystem;
namespace {

constexpr const char* stamp_file = ".stamp";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool write_bytes(const fs::path& path, const char* data, std::size_t size) {
  return write_file_atomic(path, std::string_view(data, size)).ok();
}

// A file name the APK may hold that stays inside its folder.
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string::npos && name.find('\0') == std::string::npos;
}

std::string copy_folder(AssetReader& reader, const std::string& folder, const fs::path& into) {
  if (!plain_name(folder)) return "bundled assets: bad folder name \"" + folder + "\"";
  const std::vector<std::string> names = reader.list(folder);
  if (names.empty()) return "bundled assets: the app holds no files in " + folder + "/";
  std::error_code ec;
  fs::create_directories(into / folder, ec);
  if (ec) return "bundled assets: cannot make " + (into / folder).string() + ": " + ec.message();
  std::vector<std::uint8_t> bytes;
  for (const std::string& name : names) {
    if (!plain_name(name)) return "bundled assets: refusing the name \"" + name + "\" in " + folder;
    const std::string path = folder + "/" + name;
    bytes.clear();
    if (!reader.read(path, bytes)) return "bundled assets: cannot read " + path + " from the app";
    if (!write_bytes(into / folder / name, reinterpret_cast<const char*>(bytes.data()),
                     bytes.size())) {
      return "bundled assets: cannot write " + (into / folder / name).string();
    }
  }
  return {};
}

}  // namespace

std::string extract_assets(AssetReader& reader, std::span<const std::string> folders,
                           const std::string& destination, const std::string& stamp) {
  const fs::path dest(destination);
  std::error_code ec;
  if (fs::is_regular_file(dest / stamp_file, ec) && read_text(dest / stamp_file) == stamp) {
    return {};
  }
  fs::path fresh = dest;
  fresh += ".new";
  fs::path old = dest;
  old += ".old";
  fs::remove_all(fresh, ec);
  fs::create_directories(fresh, ec);
  if (ec) return "bundled assets: cannot make " + fresh.string() + ": " + ec.message();
  for (const std::string& folder : folders) {
    if (std::string error = copy_folder(reader, folder, fresh); !error.empty()) {
      fs::remove_all(fresh, ec);
      return error;
    }
  }
  if (!write_bytes(fresh / stamp_file, stamp.data(), stamp.size())) {
    fs::remove_all(fresh, ec);
    return "bundled assets: cannot write " + (fresh / stamp_file).string();
  }
  fs::remove_all(old, ec);
  if (fs::exists(dest, ec)) {
    fs::rename(dest, old, ec);
    if (ec) return "bundled assets: cannot move " + dest.string() + " aside: " + ec.message();
  }
  fs::rename(fresh, dest, ec);
  if (ec) {
    std::error_code back;
    fs::rename(old, dest, back);
    return "bundled assets: cannot move " + fresh.string() + " into place: " + ec.message();
  }
  fs::remove_all(old, ec);
  (void)sync_folder(dest.parent_path());
  return {};
}

}  // namespace posable::mobile
