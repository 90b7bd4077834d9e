#include <mobile/phone_folders.h>

#include <filesystem>
#include <system_error>

namespace posable::mobile {
namespace fs = std::filesystem;

PhoneFolders folders_under(const std::string& root) {
  const fs::path r(root);
  return {(r / "assets").string(), (r / "state").string(), (r / "exports").string(),
          (r / "picked").string()};
}

std::string make_folders(const PhoneFolders& folders) {
  for (const std::string* dir : {&folders.state, &folders.exports, &folders.picked}) {
    std::error_code ec;
    fs::create_directories(*dir, ec);
    if (ec) return "cannot make " + *dir + ": " + ec.message();
  }
  return {};
}

app::Host phone_host(const PhoneFolders& folders, render::Renderer::GetProcAddress get_proc) {
  app::Host host;
  host.get_proc = get_proc;
  host.asset_dir = folders.assets;
  host.state_dir = folders.state;
  host.export_dir = folders.exports;
  host.model_dirs = {folders.picked, folders.exports};
  return host;
}

app::Options phone_options(const PhoneFolders& folders) {
  app::Options options;
  std::error_code ec;
  // The core's autosave (App::state_file()).
  options.resume = fs::is_regular_file(fs::path(folders.state) / "session.json", ec);
  return options;
}

}  // namespace posable::mobile
