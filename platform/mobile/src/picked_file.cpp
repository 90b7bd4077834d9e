#include <base/atomic_file.h>
#include <mobile/picked_file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

namespace posable::mobile {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t max_name_bytes = 120;

bool utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xc0) == 0x80; }

// The longest prefix of `s` of at most `n` bytes that does not cut a UTF-8 character.
std::string_view utf8_prefix(std::string_view s, std::size_t n) {
  if (s.size() <= n) return s;
  while (n > 0 && utf8_continuation(s[n])) --n;
  return s.substr(0, n);
}

}  // namespace

std::string picked_file_name(std::string_view display_name) {
  // Only the last component: pickers may hand a path, and a name may not leave the folder.
  if (const std::size_t slash = display_name.find_last_of("/\\"); slash != std::string::npos) {
    display_name.remove_prefix(slash + 1);
  }
  std::string name;
  for (const char c : display_name) {
    if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) name += c;
  }
  name.erase(0, name.find_first_not_of(". "));
  const std::size_t dot = name.rfind('.');
  std::string_view stem(name);
  std::string_view ext;
  if (dot != std::string::npos && name.size() - dot <= 16) {
    stem = std::string_view(name).substr(0, dot);
    ext = std::string_view(name).substr(dot);
  }
  if (stem.empty()) stem = "model";
  std::string out(utf8_prefix(stem, max_name_bytes - std::min(ext.size(), max_name_bytes)));
  out += ext;
  return out;
}

std::string copy_picked_file(int fd, std::string_view display_name, const std::string& folder,
                             std::string& path, std::uint64_t max_bytes) {
  const std::string name = picked_file_name(display_name);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return "cannot make " + folder + ": " + ec.message();
  const fs::path file(name);
  fs::path target = fs::path(folder) / file;
  for (int n = 2; fs::exists(target, ec); ++n) {
    target = fs::path(folder) /
             (file.stem().string() + "-" + std::to_string(n) + file.extension().string());
  }
  fs::path temporary = target;
  temporary += ".part";

  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (out == nullptr) return "cannot write " + temporary.string() + ": " + std::strerror(errno);
  std::vector<char> buffer(1 << 16);
  std::uint64_t total = 0;
  std::string error;
  for (;;) {
    const ssize_t got = ::read(fd, buffer.data(), buffer.size());
    if (got < 0) {
      if (errno == EINTR) continue;
      error = "cannot read " + name + ": " + std::strerror(errno);
      break;
    }
    if (got == 0) break;
    total += static_cast<std::uint64_t>(got);
    if (total > max_bytes) {
      error = name + " is larger than " + std::to_string(max_bytes >> 20) + " MiB";
      break;
    }
    if (std::fwrite(buffer.data(), 1, static_cast<std::size_t>(got), out) !=
        static_cast<std::size_t>(got)) {
      error = "cannot write " + temporary.string() + ": " + std::strerror(errno);
      break;
    }
  }
  if (std::fflush(out) != 0 && error.empty()) error = "cannot write " + temporary.string();
  if (error.empty() && ::fsync(fileno(out)) != 0) {
    error = "cannot write " + temporary.string() + ": " + std::strerror(errno);
  }
  std::fclose(out);
  if (error.empty() && total == 0) error = name + " is empty";
  if (error.empty()) {
    fs::rename(temporary, target, ec);
    if (ec) error = "cannot move " + temporary.string() + " into place: " + ec.message();
  }
  if (!error.empty()) {
    fs::remove(temporary, ec);
    return error;
  }
  // The rename itself survives a power cut too.
  (void)sync_folder(folder);
  path = target.string();
  return {};
}

}  // namespace posable::mobile
