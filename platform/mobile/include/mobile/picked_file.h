#pragma once
// A model the person picked with the system's document picker (Android's Storage Access
// Framework, iOS's UIDocumentPickerViewController) is copied into the app's own folder, so that
// the core can open it by path, now and when a saved session is resumed.
//
// Thread: any (the copy blocks on the file: not on the frame thread for large files).

#include <cstdint>
#include <string>
#include <string_view>

namespace posable::mobile {

/// A file name for the copy from the name the picker shows (OpenableColumns.DISPLAY_NAME, the
/// URL's last component): folders, control characters and leading dots removed, at most 120
/// bytes (the extension kept); "model" when nothing is left.
std::string picked_file_name(std::string_view display_name);

/// Reads the open file `fd` to its end into a new file in `folder` named after `display_name`
/// (with -2, -3, ... when taken), through a temporary file renamed into place. Larger than
/// `max_bytes`, or a read or write error: nothing is left behind. Returns "" and sets `path`, or
/// the problem. Does not close `fd`.
std::string copy_picked_file(int fd, std::string_view display_name, const std::string& folder,
                             std::string& path, std::uint64_t max_bytes = 1ull << 30);

}  // namespace posable::mobile
