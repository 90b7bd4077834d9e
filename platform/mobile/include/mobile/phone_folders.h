#pragma once
// Where a phone app keeps its files, and the host and options the core is created with from
// them (app/host.h). Android: the bundled assets copied into the app's files folder, and the
// state, exports and picked models beside them. iOS: the bundle's assets folder, the state and
// picked models in Application Support, the exports in Documents (which the Files app shows).
//
// Thread-safe: plain data and functions over the file system.

#include <app/host.h>
#include <render/renderer.h>

#include <string>

namespace posable::mobile {

struct PhoneFolders {
  std::string assets;   // bundled, read-only: models/, fonts/
  std::string state;    // app-private: the autosaved session
  std::string exports;  // exports and screenshots, for the person and the share sheet
  std::string picked;   // copies of documents the person picked
};

/// The folders under one app-private root (Android's files folder): assets/, state/, exports/,
/// picked/.
PhoneFolders folders_under(const std::string& root);

/// Makes the writable folders (state, exports, picked). Returns "" or the problem.
std::string make_folders(const PhoneFolders& folders);

/// The core's host: the folders, picked models and exports in the file list, the GL loader. The
/// camera comes later (App::set_source), once the AR session exists.
app::Host phone_host(const PhoneFolders& folders, render::Renderer::GetProcAddress get_proc);

/// Resume the autosaved session when there is one (the OS may have ended the app in the
/// background: the person expects their work back), else open the bundled sample.
app::Options phone_options(const PhoneFolders& folders);

}  // namespace posable::mobile
