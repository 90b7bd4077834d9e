#include <base/atomic_file.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <system_error>

namespace posable {
namespace {

namespace fs = std::filesystem;

std::string reason(int error) { return std::strerror(error); }

// Closes a descriptor when the scope ends, unless released.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }
  /// Closes now; false (errno set) when close reports an error (NFS reports write errors here).
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

// Removes the temporary file when the scope ends, unless it was renamed into place.
class Temporary {
 public:
  Temporary() = default;
  ~Temporary() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  void set(fs::path path) { path_ = std::move(path); }
  [[nodiscard]] const fs::path& path() const { return path_; }
  void keep() { path_.clear(); }

 private:
  fs::path path_;
};

// The folder a target lives in ("." for a bare file name).
fs::path folder_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// Opens a new temporary file beside `target`, named after it and hidden, created exclusively so
// that no two writers (threads or processes) share one. Permissions follow the umask, as an
// ordinary new file's do.
Status open_temporary(const fs::path& target, Temporary& temporary, int& fd) {
  static std::atomic<unsigned long> counter{0};
  const fs::path folder = folder_of(target);
  const auto salt = static_cast<unsigned long>(
      std::chrono::steady_clock::now().time_since_epoch().count() & 0xffffff);
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on the chain of operator+.
    std::string name = ".";
    name += target.filename().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter++);
    name += '-';
    name += std::to_string(salt);
    const fs::path candidate = folder / name;
    fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      temporary.set(candidate);
      return {};
    }
    if (errno != EEXIST) {
      return Status::failure(target.string() + ": can't create a file in " + folder.string() +
                             " (" + reason(errno) + ")");
    }
  }
  return Status::failure(target.string() + ": can't find a free temporary name in " +
                         folder.string());
}

Status prepare_folder(const fs::path& target, const AtomicWriteOptions& options) {
  if (target.filename().empty()) {
    return Status::failure(target.string() + ": not a file name");
  }
  if (!options.create_folder) return {};
  std::error_code ec;
  fs::create_directories(folder_of(target), ec);
  if (ec) {
    return Status::failure(target.string() + ": can't create the folder " +
                           folder_of(target).string() + " (" + ec.message() + ")");
  }
  return {};
}

Status write_all(int fd, std::string_view bytes, const fs::path& target) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      return Status::failure(target.string() + ": writing failed (" +
                             reason(n < 0 ? errno : ENOSPC) + ")");
    }
    written += static_cast<std::size_t>(n);
  }
  return {};
}

Status sync_and_close(Descriptor& file, const fs::path& target) {
  if (::fsync(file.get()) != 0) {
    return Status::failure(target.string() + ": flushing to the disk failed (" + reason(errno) +
                           ")");
  }
  if (!file.close()) {
    return Status::failure(target.string() + ": writing failed (" + reason(errno) + ")");
  }
  return {};
}

Status rename_into_place(Temporary& temporary, const fs::path& target) {
  if (::rename(temporary.path().c_str(), target.c_str()) != 0) {
    return Status::failure(target.string() + ": can't replace the file (" + reason(errno) + ")");
  }
  temporary.keep();
  const Status synced = sync_folder(folder_of(target));
  if (!synced) {
    return Status::failure(target.string() + ": written, but " + synced.message());
  }
  return {};
}

}  // namespace

Status sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    return Status::failure("the folder " + folder.string() + " can't be opened to flush it (" +
                           reason(errno) + ")");
  }
  Descriptor dir(fd);
  // Some file systems can't flush a folder (EINVAL); their renames are as durable as they get.
  if (::fsync(dir.get()) != 0 && errno != EINVAL && errno != EROFS) {
    return Status::failure("the folder " + folder.string() + " can't be flushed (" + reason(errno) +
                           ")");
  }
  return {};
}

Status write_file_atomic(const fs::path& path, std::string_view bytes,
                         const AtomicWriteOptions& options) {
  Status s = prepare_folder(path, options);
  if (!s) return s;
  Temporary temporary;
  int fd = -1;
  s = open_temporary(path, temporary, fd);
  if (!s) return s;
  Descriptor file(fd);
  s = write_all(file.get(), bytes, path);
  if (!s) return s;
  s = sync_and_close(file, path);
  if (!s) return s;
  return rename_into_place(temporary, path);
}

Status sync_file(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    return Status::failure(file.string() + ": can't be opened to flush it (" + reason(errno) + ")");
  }
  Descriptor handle(fd);
  return sync_and_close(handle, file);
}

}  // namespace posable
