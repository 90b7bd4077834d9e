#pragma once
// The one way Posable writes a file: so that whatever happens meanwhile (a crash, the app killed,
// the power cut, the disk full), the file is afterwards either its old content or the new one,
// whole. Every output (autosave, exports, reports, screenshots, recordings, calibrations) goes
// through here.
//
// How: the bytes go to a uniquely named temporary file in the target's folder (so that the
// rename stays on one file system), which is flushed to the disk (fsync) and renamed over the
// target; then the folder itself is flushed, so that the rename survives a power cut too. On any
// failure the temporary file is removed and the target is left as it was.
//
// Thread-safe: any thread, also several at once and on the same target (the last rename wins,
// and each writer's file is whole). POSIX (Linux, Android, macOS, iOS).

#include <filesystem>
#include <string_view>

#include <base/result.h>

namespace posable {

struct AtomicWriteOptions {
  /// Create the target's folder (and its parents) when it does not exist.
  bool create_folder = false;
};

/// Writes `bytes` to `path` atomically. The message of a failure names `path` and the problem.
Status write_file_atomic(const std::filesystem::path& path, std::string_view bytes,
                         const AtomicWriteOptions& options = {});

/// Flushes a file's content to the disk (for files a library wrote itself, such as a video,
/// before they are renamed into place).
Status sync_file(const std::filesystem::path& file);

/// Flushes a folder's entries (a rename into it, say) to the disk.
Status sync_folder(const std::filesystem::path& folder);

}  // namespace posable
