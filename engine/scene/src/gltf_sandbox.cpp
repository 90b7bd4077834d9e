#include "gltf_sandbox.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

namespace posable::scene::detail {
namespace {

namespace fs = std::filesystem;

std::string decode_percent(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// tinygltf reads data: URIs itself only for the media types it knows (PNG, JPEG, BMP, GIF, plain
// buffers); any other (an image/ktx2 or image/webp texture) it takes for a file name and asks for
// "<folder>/data:...". Such a request is answered here with the URI's payload, so that the image
// reaches decode_image, which leaves it out with a warning, instead of failing the whole file.
std::optional<std::vector<unsigned char>> data_uri_payload(const std::string& path) {
  const std::size_t at = path.find("/data:");
  if (at == std::string::npos) return std::nullopt;
  const std::string uri = path.substr(at + 1);
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const std::string header = uri.substr(0, comma);
  const std::string payload = uri.substr(comma + 1);
  std::vector<unsigned char> bytes;
  if (header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0) {
    static constexpr std::string_view alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::uint32_t bits = 0;
    int count = 0;
    for (const char c : payload) {
      if (c == '=') break;
      const std::size_t v = alphabet.find(c);
      if (v == std::string_view::npos) return std::nullopt;
      bits = (bits << 6) | static_cast<std::uint32_t>(v);
      count += 6;
      if (count >= 8) {
        count -= 8;
        bytes.push_back(static_cast<unsigned char>((bits >> count) & 0xff));
      }
    }
  } else {
    const std::string text = decode_percent(payload);
    bytes.assign(text.begin(), text.end());
  }
  return bytes;
}

std::optional<fs::path> inside(const Sandbox& box, const std::string& path) {
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return std::nullopt;
  const auto mismatch =
      std::mismatch(box.root.begin(), box.root.end(), resolved.begin(), resolved.end());
  if (mismatch.first != box.root.end()) return std::nullopt;
  return resolved;
}

bool sandbox_exists(const std::string& path, void* user) {
  if (data_uri_payload(path)) return true;
  auto* box = static_cast<Sandbox*>(user);
  const auto resolved = inside(*box, path);
  std::error_code ec;
  if (!resolved) {
    if (box->violation.empty()) box->violation = path;
    return false;
  }
  return fs::is_regular_file(*resolved, ec);
}

std::string sandbox_expand(const std::string& path, void*) { return path; }

bool sandbox_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                  void* user) {
  if (auto payload = data_uri_payload(path)) {
    *out = std::move(*payload);
    return true;
  }
  auto* box = static_cast<Sandbox*>(user);
  const auto resolved = inside(*box, path);
  if (!resolved) {
    if (box->violation.empty()) box->violation = path;
    if (err) *err += "refused to read outside the model's folder: " + path + "\n";
    return false;
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(*resolved, ec);
  if (ec || size > (std::uintmax_t{1} << 30)) {
    if (err) *err += "can't read " + path + "\n";
    return false;
  }
  std::ifstream in(*resolved, std::ios::binary);
  out->resize(static_cast<std::size_t>(size));
  if (!in || (size > 0 &&
              !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size)))) {
    if (err) *err += "can't read " + path + "\n";
    return false;
  }
  return true;
}

bool sandbox_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed while importing\n";
  return false;
}

}  // namespace

// Why a relative URI may not be used, or empty when it stays inside the model's folder.
std::string uri_problem(const std::string& raw) {
  if (raw.rfind("data:", 0) == 0) return {};
  const std::string uri = decode_percent(raw);
  if (uri.empty()) return "is empty";
  if (uri.find('\0') != std::string::npos) return "contains a NUL character";
  if (uri.find("://") != std::string::npos || uri.rfind("file:", 0) == 0) {
    return "is not a relative path (only files beside the model and data: URIs are read)";
  }
  if (uri[0] == '/' || uri[0] == '\\' || (uri.size() > 1 && uri[1] == ':')) {
    return "is an absolute path (only files beside the model are read)";
  }
  std::size_t start = 0;
  while (start <= uri.size()) {
    std::size_t end = uri.find_first_of("/\\", start);
    if (end == std::string::npos) end = uri.size();
    if (uri.compare(start, end - start, "..") == 0) return "leaves the model's folder (\"..\")";
    start = end + 1;
  }
  return {};
}

tinygltf::FsCallbacks sandbox_callbacks(Sandbox& box) {
  return {&sandbox_exists, &sandbox_expand, &sandbox_read, &sandbox_write, &box};
}

}  // namespace posable::scene::detail
