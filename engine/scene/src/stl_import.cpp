// STL, binary or ASCII. Which one a file is comes from its content, not its first word: many
// binary writers start the 80-byte header with "solid" too. A file is binary when its size is
// exactly what its triangle count says (84 + 50 n bytes), unless it is all text that reads as
// ASCII STL; it is ASCII when it starts with "solid" and has a "facet"; anything else is binary,
// and must hold the triangles it counts. Corners at the same position become one vertex (STL
// stores every triangle's corners apart). Facet normals and attribute bytes are not kept.

#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "import_formats.h"
#include "mesh_builder.h"
#include "text_scan.h"

namespace posable::scene::detail {
namespace {

struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Gives each distinct position one file vertex.
class Welder {
 public:
  explicit Welder(MeshBuilder& b) : b_(b) {}
  bool add(glm::vec3 p, std::uint32_t& mesh_vertex) {
    PositionKey key{};
    for (int c = 0; c < 3; ++c) {
      const float x = p[c] == 0.0f ? 0.0f : p[c];  // -0 and +0 are one position
      std::memcpy(&key.bits[c], &x, 4);
    }
    const auto [it, fresh] =
        index_.try_emplace(key, static_cast<std::uint32_t>(b_.positions.size()));
    if (fresh) b_.positions.push_back(p);
    return b_.corner(it->second, nullptr, nullptr, mesh_vertex);
  }

 private:
  MeshBuilder& b_;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> index_;
};

bool looks_like_text(const Bytes& bytes) {
  for (const std::uint8_t c : bytes) {
    if (c < 9 || (c > 13 && c < 32) || c == 127) return false;
  }
  return true;
}

std::string read_binary(const Bytes& bytes, std::uint64_t count, const ImportLimits& limits,
                        LoadResult& out) {
  if (count > limits.max_triangles) {
    return "the file holds " + std::to_string(count) + " triangles, more than the " +
           std::to_string(limits.max_triangles) + " Posable opens (its memory budget on a phone)";
  }
  if (84 + 50 * count < bytes.size()) {
    out.warnings.push_back(std::to_string(bytes.size() - 84 - 50 * count) +
                           " byte(s) after the last triangle were ignored");
  }
  MeshBuilder b(limits);
  Welder welder(b);
  b.positions.reserve(static_cast<std::size_t>(count) / 2 + 3);
  for (std::uint64_t t = 0; t < count; ++t) {
    const std::uint8_t* p = bytes.data() + 84 + 50 * t + 12;
    std::uint32_t corners[3];
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, p + 12 * k, 12);  // little-endian, as this host stores floats
      if (!welder.add(glm::vec3(xyz[0], xyz[1], xyz[2]), corners[k])) return b.error();
    }
    if (!b.polygon(corners, 3)) return b.error();
  }
  out.model.meshes.push_back(b.finish());
  return {};
}

std::string read_ascii(std::string_view text, const ImportLimits& limits, LoadResult& out) {
  MeshBuilder b(limits);
  Welder welder(b);
  LineReader lines(text);
  std::string_view line;
  std::vector<std::string_view> t;
  std::vector<std::uint32_t> facet;
  bool in_facet = false;
  while (lines.next(line)) {
    split_tokens(line, t);
    if (t.empty()) continue;
    const std::string at = "line " + std::to_string(lines.number()) + ": ";
    if (t[0] == "facet") {
      facet.clear();
      in_facet = true;
    } else if (t[0] == "vertex") {
      if (!in_facet) return at + "a vertex outside a facet";
      double x[3] = {};
      if (t.size() < 4 || !parse_double(t[1], x[0]) || !parse_double(t[2], x[1]) ||
          !parse_double(t[3], x[2])) {
        return at + "a vertex needs 3 numbers";
      }
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
        return at + "a vertex has a NaN or infinite coordinate";
      }
      std::uint32_t m = 0;
      if (!welder.add(glm::vec3(x[0], x[1], x[2]), m)) return b.error();
      facet.push_back(m);
      if (facet.size() > 1000) return at + "a facet with more than 1000 vertices";
    } else if (t[0] == "endfacet") {
      if (!in_facet) return at + "'endfacet' without a facet";
      if (!b.polygon(facet.data(), facet.size())) return b.error();
      in_facet = false;
    }
    // solid, outer loop, endloop and endsolid carry nothing Posable keeps.
  }
  if (in_facet) return "truncated ASCII STL: the last facet has no 'endfacet'";
  if (b.skipped() > 0) {
    out.warnings.push_back(std::to_string(b.skipped()) +
                           " facet(s) with fewer than 3 vertices were skipped");
  }
  out.model.meshes.push_back(b.finish());
  return {};
}

}  // namespace

void read_stl(const Bytes& bytes, const ImportLimits& limits, LoadResult& out) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool says_solid = first != std::string_view::npos && text.substr(first, 5) == "solid";
  const bool ascii_like = says_solid && text.find("facet") != std::string_view::npos;
  if (bytes.size() >= 84) {
    const std::uint64_t n = static_cast<std::uint64_t>(bytes[80]) | std::uint64_t{bytes[81]} << 8 |
                            std::uint64_t{bytes[82]} << 16 | std::uint64_t{bytes[83]} << 24;
    const bool exact = 84 + 50 * n == bytes.size();
    if (exact && !(ascii_like && looks_like_text(bytes))) {
      out.error = read_binary(bytes, n, limits, out);
      return;
    }
    if (!ascii_like) {
      if (84 + 50 * n > bytes.size()) {
        out.error = "truncated binary STL: the header claims " + std::to_string(n) +
                    " triangles, the file holds " + std::to_string((bytes.size() - 84) / 50);
        return;
      }
      out.error = read_binary(bytes, n, limits, out);
      return;
    }
  } else if (!says_solid) {
    out.error =
        "truncated binary STL: " + std::to_string(bytes.size()) + " bytes, shorter than its header";
    return;
  }
  out.error = read_ascii(text, limits, out);
}

}  // namespace posable::scene::detail
