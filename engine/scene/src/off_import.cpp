// Object File Format (Geomview), ASCII: a `[ST][C][N]OFF` header, the vertex and face counts
// (on the header's line or the next), then one vertex per line (`x y z [nx ny nz] [r g b [a]]
// [s t]`) and one face per line (`n i0 ... i(n-1) [colour]`). '#' starts a comment. Colours
// may be 0-255 integers or 0-1 fractions; face colours are read past.

#include <cmath>
#include <string>
#include <vector>

#include "import_formats.h"
#include "mesh_builder.h"
#include "text_scan.h"

namespace posable::scene::detail {

void read_off(std::string_view text, const ImportLimits& limits, LoadResult& out) {
  // The lines that hold something, comments removed.
  std::vector<std::string_view> lines;
  LineReader reader(text);
  std::string_view line;
  std::vector<std::string_view> t;
  while (reader.next(line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split_tokens(line, t);
    if (!t.empty()) lines.push_back(line);
  }
  auto& error = out.error;
  if (lines.empty()) {
    error = "not an OFF file (no header)";
    return;
  }
  std::vector<std::string_view> head;
  split_tokens(lines[0], head);
  std::string_view magic = head[0];
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF") {
    error = "not an OFF file (no 'OFF' header)";
    return;
  }
  std::string_view flags = magic.substr(0, magic.size() - 3);
  const bool st = flags.substr(0, 2) == "ST";
  if (st) flags.remove_prefix(2);
  const bool color = !flags.empty() && flags[0] == 'C';
  if (color) flags.remove_prefix(1);
  const bool normal = !flags.empty() && flags[0] == 'N';
  if (normal) flags.remove_prefix(1);
  if (!flags.empty()) {
    error = "OFF variant '" + std::string(excerpt(magic, 10)) + "' is not supported";
    return;
  }
  std::size_t next = 1;
  head.erase(head.begin());
  if (!head.empty() && head[0] == "BINARY") {
    error = "binary OFF files are not supported";
    return;
  }
  if (head.empty()) {
    if (lines.size() < 2) {
      error = "truncated OFF: no counts";
      return;
    }
    split_tokens(lines[1], head);
    next = 2;
  }
  long long nv = 0;
  long long nf = 0;
  if (head.size() < 2 || !parse_int(head[0], nv) || !parse_int(head[1], nf) || nv < 0 || nf < 0) {
    error = "OFF: bad vertex and face counts";
    return;
  }
  const std::size_t left = lines.size() - next;
  if (static_cast<std::uint64_t>(nv) + static_cast<std::uint64_t>(nf) > left) {
    error = "truncated OFF: the header claims " + std::to_string(nv) + " vertices and " +
            std::to_string(nf) + " faces, the file has " + std::to_string(left) + " lines after it";
    return;
  }
  if (static_cast<std::uint64_t>(nv) > limits.max_vertices) {
    error = "the file holds " + std::to_string(nv) + " vertices, more than the " +
            std::to_string(limits.max_vertices) + " Posable opens (its memory budget on a phone)";
    return;
  }
  MeshBuilder b(limits);
  const auto n = static_cast<std::size_t>(nv);
  b.reserve(n, static_cast<std::size_t>(nf));
  b.positions.resize(n);
  if (normal) b.normals.resize(n);
  if (color) b.colors.assign(n, glm::vec4(1.0f));
  if (st) b.uvs.resize(n);
  const std::size_t fixed = 3 + (normal ? 3 : 0) + (st ? 2 : 0);
  bool bytes_colors = false;  // any colour value above 1: the file writes 0-255
  for (std::size_t v = 0; v < n; ++v) {
    split_tokens(lines[next++], t);
    const std::size_t colors = t.size() >= fixed ? t.size() - fixed : 0;
    if (t.size() < fixed + (color ? 3 : 0)) {
      error = "OFF: vertex " + std::to_string(v) + " has fewer than " +
              std::to_string(fixed + (color ? 3 : 0)) + " values";
      return;
    }
    double x[14] = {};
    const std::size_t used = std::min<std::size_t>(t.size(), 14);
    for (std::size_t c = 0; c < used; ++c) {
      if (!parse_double(t[c], x[c])) {
        error = "OFF: vertex " + std::to_string(v) + " has a bad value '" +
                std::string(excerpt(t[c])) + "'";
        return;
      }
    }
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
      error = "OFF: vertex " + std::to_string(v) + " has a NaN or infinite coordinate";
      return;
    }
    b.positions[v] = glm::vec3(x[0], x[1], x[2]);
    std::size_t at = 3;
    if (normal) {
      b.normals[v] = glm::vec3(x[3], x[4], x[5]);
      at = 6;
    }
    if (color) {
      const std::size_t k = std::min<std::size_t>(colors, 4);
      for (std::size_t c = 0; c < k && at + c < used; ++c) {
        const double value = std::isfinite(x[at + c]) ? x[at + c] : 0.0;
        bytes_colors = bytes_colors || value > 1.0;
        b.colors[v][static_cast<int>(c)] = static_cast<float>(value);
      }
      at += k == 4 ? 4 : 3;
    }
    if (st && at + 1 < used) b.uvs[v] = glm::vec2(x[at], x[at + 1]);
  }
  if (bytes_colors) {
    for (glm::vec4& c : b.colors) {
      c = glm::vec4(glm::vec3(c) / 255.0f, c.w > 1.0f ? c.w / 255.0f : c.w);
    }
  }
  for (glm::vec4& c : b.colors) c = glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f));
  std::vector<std::uint32_t> polygon;
  for (long long f = 0; f < nf; ++f) {
    split_tokens(lines[next++], t);
    long long k = 0;
    if (!parse_int(t[0], k) || k < 0 || static_cast<std::size_t>(k) + 1 > t.size()) {
      error = "OFF: face " + std::to_string(f) + " is malformed";
      return;
    }
    polygon.clear();
    for (long long i = 1; i <= k; ++i) {
      long long index = 0;
      if (!parse_int(t[static_cast<std::size_t>(i)], index) || index < 0 || index >= nv) {
        error = "OFF: face " + std::to_string(f) + " has a vertex index out of range (" +
                std::to_string(nv) + " vertices)";
        return;
      }
      std::uint32_t m = 0;
      if (!b.corner(static_cast<std::uint32_t>(index), nullptr, nullptr, m)) {
        error = b.error();
        return;
      }
      polygon.push_back(m);
    }
    if (!b.polygon(polygon.data(), polygon.size())) {
      error = b.error();
      return;
    }
  }
  if (b.skipped() > 0) {
    out.warnings.push_back(std::to_string(b.skipped()) +
                           " face(s) with fewer than 3 corners were skipped");
  }
  out.model.meshes.push_back(b.finish());
}

}  // namespace posable::scene::detail
