// PLY, ASCII or binary of either byte order. Every element the header declares is read in order
// (unknown ones are read past); `vertex` gives positions and, where present, normals, colours
// and texture coordinates; `face` gives polygons through its `vertex_indices` (or
// `vertex_index`) list and, where present, per-corner texture coordinates (`texcoord`, as
// MeshLab writes them); `tristrips` gives triangle strips (Cyberware scans), where -1 restarts a
// strip and every other triangle is turned to keep the winding. Counts are checked against the
// bytes left before anything is allocated.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "import_formats.h"
#include "mesh_builder.h"
#include "text_scan.h"

namespace posable::scene::detail {
namespace {

enum class Type : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

int type_size(Type t) {
  switch (t) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 0;
}

bool is_float(Type t) { return t == Type::Float32 || t == Type::Float64; }

// A vertex index as read, for a message: whole numbers as integers, anything else (a fraction, a
// float index past every integer type, NaN) as written by %g, never converted out of range.
std::string index_text(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
    return std::to_string(static_cast<long long>(v));
  }
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The largest value of an unsigned type, which integer colours are divided by.
double type_max(Type t) {
  switch (t) {
    case Type::Int8:
      return 127.0;
    case Type::Int16:
      return 32767.0;
    case Type::UInt16:
      return 65535.0;
    case Type::Int32:
      return 2147483647.0;
    case Type::UInt32:
      return 4294967295.0;
    default:
      return 255.0;
  }
}

bool parse_type(std::string_view name, Type& t) {
  struct Named {
    std::string_view name;
    Type type;
  };
  static constexpr Named names[] = {
      {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
      {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
      {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
      {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
      {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
      {"float64", Type::Float64}};
  for (const Named& n : names) {
    if (n.name == name) {
      t = n.type;
      return true;
    }
  }
  return false;
}

// What a vertex property means to Posable.
enum class Role : std::uint8_t { None, X, Y, Z, NX, NY, NZ, R, G, B, A, U, V };

Role vertex_role(std::string_view n) {
  if (n == "x") return Role::X;
  if (n == "y") return Role::Y;
  if (n == "z") return Role::Z;
  if (n == "nx") return Role::NX;
  if (n == "ny") return Role::NY;
  if (n == "nz") return Role::NZ;
  if (n == "red" || n == "diffuse_red" || n == "r") return Role::R;
  if (n == "green" || n == "diffuse_green" || n == "g") return Role::G;
  if (n == "blue" || n == "diffuse_blue" || n == "b") return Role::B;
  if (n == "alpha" || n == "diffuse_alpha" || n == "a") return Role::A;
  if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") return Role::U;
  if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") return Role::V;
  return Role::None;
}

struct Property {
  std::string name;
  Type type = Type::Float32;  // the scalar's type, or the list items' type
  Type count_type = Type::UInt8;
  bool list = false;
  Role role = Role::None;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, Little, Big };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t body = 0;  // offset of the first byte after end_header's line
};

std::string read_header(std::string_view all, Header& h) {
  LineReader lines(all);
  std::string_view line;
  std::vector<std::string_view> t;
  bool format_seen = false;
  if (!lines.next(line)) return "not a PLY file (no 'ply' line)";
  split_tokens(line, t);
  if (t.size() != 1 || (t[0] != "ply" && t[0] != "PLY")) return "not a PLY file (no 'ply' line)";
  while (lines.next(line)) {
    if (lines.offset() > (std::size_t{1} << 20)) break;
    split_tokens(line, t);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      if (!format_seen) return "PLY header: no format line";
      h.body = std::min(lines.offset(), all.size());
      return {};
    }
    if (t[0] == "format" && t.size() == 3) {
      if (t[1] == "ascii") {
        h.format = Format::Ascii;
      } else if (t[1] == "binary_little_endian") {
        h.format = Format::Little;
      } else if (t[1] == "binary_big_endian") {
        h.format = Format::Big;
      } else {
        return "PLY header: unknown format '" + std::string(excerpt(t[1])) + "'";
      }
      format_seen = true;
    } else if (t[0] == "element" && t.size() == 3) {
      long long count = 0;
      if (!parse_int(t[2], count) || count < 0) {
        return "PLY header: bad count for element '" + std::string(excerpt(t[1])) + "'";
      }
      h.elements.push_back({std::string(t[1]), static_cast<std::uint64_t>(count), {}});
    } else if (t[0] == "property" && !h.elements.empty()) {
      Property p;
      if (t.size() == 5 && t[1] == "list") {
        if (!parse_type(t[2], p.count_type) || !parse_type(t[3], p.type)) {
          return "PLY header: unknown type in '" + std::string(excerpt(line, 60)) + "'";
        }
        if (is_float(p.count_type)) return "PLY header: a list is counted by a float type";
        p.list = true;
        p.name = std::string(t[4]);
      } else if (t.size() == 3) {
        if (!parse_type(t[1], p.type)) {
          return "PLY header: unknown type '" + std::string(excerpt(t[1])) + "'";
        }
        p.name = std::string(t[2]);
      } else {
        return "PLY header: bad property line '" + std::string(excerpt(line, 60)) + "'";
      }
      Element& e = h.elements.back();
      if (e.name == "vertex" && !p.list) p.role = vertex_role(p.name);
      e.properties.push_back(std::move(p));
    } else {
      return "PLY header: unexpected line '" + std::string(excerpt(line, 40)) + "'";
    }
  }
  return "not a PLY file (no end_header line)";
}

// Reads the body's values one at a time, as text tokens or binary numbers.
class Body {
 public:
  Body(const Bytes& bytes, std::size_t at, Format format)
      : text_(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
        data_(bytes.data()),
        at_(at),
        format_(format) {}

  /// One value of type `t`; false at the end of the body or, in ASCII, on a token that is not a
  /// number.
  bool read(Type t, double& v) {
    if (format_ == Format::Ascii) {
      const std::string_view token = next_token(text_, at_);
      return !token.empty() && parse_double(token, v);
    }
    const auto size = static_cast<std::size_t>(type_size(t));
    if (text_.size() - at_ < size) return false;
    std::uint8_t b[8] = {};
    for (std::size_t i = 0; i < size; ++i) {
      b[i] = format_ == Format::Big ? data_[at_ + size - 1 - i] : data_[at_ + i];
    }
    at_ += size;
    v = decode(t, b);
    return true;
  }

  /// Bytes (binary) or characters (ASCII) left: every value takes at least one.
  [[nodiscard]] std::size_t left() const { return text_.size() - at_; }
  [[nodiscard]] bool ascii() const { return format_ == Format::Ascii; }

 private:
  // `b` holds the value little-endian, as this host (x86-64, arm64) stores it.
  static double decode(Type t, const std::uint8_t* b) {
    switch (t) {
      case Type::Int8:
        return static_cast<std::int8_t>(b[0]);
      case Type::UInt8:
        return b[0];
      case Type::Int16:
        return load<std::int16_t>(b);
      case Type::UInt16:
        return load<std::uint16_t>(b);
      case Type::Int32:
        return load<std::int32_t>(b);
      case Type::UInt32:
        return load<std::uint32_t>(b);
      case Type::Float32:
        return load<float>(b);
      case Type::Float64:
        return load<double>(b);
    }
    return 0.0;
  }
  template <class T>
  static T load(const std::uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

  std::string_view text_;
  const std::uint8_t* data_;
  std::size_t at_;
  Format format_;
};

const std::string truncated = "truncated PLY: the body ends before the header's counts are met";

class PlyReader {
 public:
  PlyReader(const ImportLimits& limits, LoadResult& out) : limits_(limits), out_(out) {}

  std::string read(const Bytes& bytes) {
    const std::string_view all(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    Header h;
    std::string problem = read_header(all, h);
    if (!problem.empty()) return problem;
    const Element* vertex = nullptr;
    for (const Element& e : h.elements) {
      if (e.name == "vertex" && !vertex) vertex = &e;
    }
    if (!vertex) return "PLY: the file has no vertex element";
    vertex_count_ = vertex->count;
    Body body(bytes, h.body, h.format);
    for (const Element& e : h.elements) {
      problem = check_count(e, body);
      if (problem.empty()) {
        if (&e == vertex) {
          problem = read_vertices(e, body);
        } else if (e.name == "face" || e.name == "tristrips") {
          problem = read_faces(e, body, e.name == "tristrips");
        } else {
          problem = skip(e, body);
        }
      }
      if (!problem.empty()) return problem;
    }
    return build();
  }

 private:
  // Refuses counts the rest of the file can't hold, or more than a phone's budget, before
  // anything is allocated for them.
  std::string check_count(const Element& e, const Body& body) const {
    if (e.count == 0) return {};
    if (e.properties.empty()) return "PLY: element '" + e.name + "' has no properties";
    std::uint64_t least = 0;  // bytes or characters each item takes at least
    for (const Property& p : e.properties) {
      least +=
          body.ascii() ? 2 : static_cast<std::uint64_t>(type_size(p.list ? p.count_type : p.type));
    }
    if (e.count > body.left() / least + 1) return truncated;
    if (e.name == "vertex" && e.count > limits_.max_vertices) {
      return "the file holds " + std::to_string(e.count) + " vertices, more than the " +
             std::to_string(limits_.max_vertices) + " Posable opens (its memory budget on a phone)";
    }
    if (e.name == "face" && e.count > limits_.max_triangles) {
      return "the file holds " + std::to_string(e.count) + " faces, more than the " +
             std::to_string(limits_.max_triangles) +
             " triangles Posable opens (its memory budget on a phone)";
    }
    return {};
  }

  // A list's length, checked against what the body can still hold.
  std::string list_length(const Property& p, Body& body, std::uint64_t& n) {
    double c = 0.0;
    if (!body.read(p.count_type, c)) return truncated;
    if (c < 0.0 || c != std::floor(c)) {
      return "PLY: a '" + p.name + "' list has an invalid length";
    }
    const std::uint64_t item = body.ascii() ? 2 : static_cast<std::uint64_t>(type_size(p.type));
    const std::uint64_t most = body.left() / item + 1;  // items the rest of the file can hold
    if (c > static_cast<double>(most)) return truncated;
    n = static_cast<std::uint64_t>(c);
    return {};
  }

  std::string skip_list(const Property& p, Body& body) {
    std::uint64_t n = 0;
    std::string problem = list_length(p, body, n);
    if (!problem.empty()) return problem;
    double v = 0.0;
    for (std::uint64_t k = 0; k < n; ++k) {
      if (!body.read(p.type, v)) return truncated;
    }
    return {};
  }

  std::string skip(const Element& e, Body& body) {
    double v = 0.0;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        if (p.list) {
          std::string problem = skip_list(p, body);
          if (!problem.empty()) return problem;
        } else if (!body.read(p.type, v)) {
          return truncated;
        }
      }
    }
    return {};
  }

  std::string read_vertices(const Element& e, Body& body) {
    bool has[13] = {};
    for (const Property& p : e.properties) has[static_cast<int>(p.role)] = true;
    if (!has[static_cast<int>(Role::X)] || !has[static_cast<int>(Role::Y)] ||
        !has[static_cast<int>(Role::Z)]) {
      return "PLY: the vertex element has no x, y and z";
    }
    const bool normals = has[static_cast<int>(Role::NX)] && has[static_cast<int>(Role::NY)] &&
                         has[static_cast<int>(Role::NZ)];
    const bool colors = has[static_cast<int>(Role::R)] && has[static_cast<int>(Role::G)] &&
                        has[static_cast<int>(Role::B)];
    const bool uvs = has[static_cast<int>(Role::U)] && has[static_cast<int>(Role::V)];
    const auto n = static_cast<std::size_t>(e.count);
    MeshBuilder& b = builder_;
    b.positions.resize(n);
    if (normals) b.normals.resize(n);
    if (colors) b.colors.assign(n, glm::vec4(1.0f));
    if (uvs) b.uvs.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (const Property& p : e.properties) {
        if (p.list) {
          std::string problem = skip_list(p, body);
          if (!problem.empty()) return problem;
          continue;
        }
        double v = 0.0;
        if (!body.read(p.type, v)) return truncated;
        const auto f = static_cast<float>(v);
        const float c = is_float(p.type) ? f : static_cast<float>(v / type_max(p.type));
        switch (p.role) {
          case Role::X:
            b.positions[i].x = f;
            break;
          case Role::Y:
            b.positions[i].y = f;
            break;
          case Role::Z:
            b.positions[i].z = f;
            break;
          case Role::NX:
            if (normals) b.normals[i].x = f;
            break;
          case Role::NY:
            if (normals) b.normals[i].y = f;
            break;
          case Role::NZ:
            if (normals) b.normals[i].z = f;
            break;
          case Role::R:
            if (colors) b.colors[i].x = c;
            break;
          case Role::G:
            if (colors) b.colors[i].y = c;
            break;
          case Role::B:
            if (colors) b.colors[i].z = c;
            break;
          case Role::A:
            if (colors) b.colors[i].w = c;
            break;
          case Role::U:
            if (uvs) b.uvs[i].x = f;
            break;
          case Role::V:
            if (uvs) b.uvs[i].y = f;
            break;
          case Role::None:
            break;
        }
      }
    }
    for (glm::vec4& c : b.colors) c = glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f));
    return {};
  }

  std::string read_faces(const Element& e, Body& body, bool strips) {
    const Property* indices = nullptr;
    const Property* texcoord = nullptr;
    for (const Property& p : e.properties) {
      if (p.list && !indices && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        indices = &p;
      }
      if (p.list && !strips && p.name == "texcoord") texcoord = &p;
    }
    if (!indices) {
      return "PLY: the " + e.name + " element has no vertex_indices list";
    }
    if (is_float(indices->type)) return "PLY: vertex_indices are not integers";
    bool texcoords_usable = texcoord != nullptr;
    std::vector<std::uint32_t>& corners = strips ? strip_corners_ : face_corners_;
    for (std::uint64_t item = 0; item < e.count; ++item) {
      const std::size_t first_corner = corners.size();
      for (const Property& p : e.properties) {
        if (&p != indices && &p != texcoord) {
          std::string problem = p.list ? skip_list(p, body) : skip_scalar(p, body);
          if (!problem.empty()) return problem;
          continue;
        }
        std::uint64_t n = 0;
        std::string problem = list_length(p, body, n);
        if (!problem.empty()) return problem;
        for (std::uint64_t k = 0; k < n; ++k) {
          double v = 0.0;
          if (!body.read(p.type, v)) return truncated;
          if (&p == texcoord) {
            texcoord_values_.push_back(static_cast<float>(v));
            continue;
          }
          const bool restart = strips && v == -1.0;
          if (!restart &&
              (v < 0.0 || v >= static_cast<double>(vertex_count_) || v != std::floor(v))) {
            return "PLY: " + std::string(strips ? "strip " : "face ") + std::to_string(item) +
                   " has vertex index " + index_text(v) + " out of range (" +
                   std::to_string(vertex_count_) + " vertices)";
          }
          corners.push_back(restart ? strip_restart : static_cast<std::uint32_t>(v));
        }
      }
      if (strips) {
        corners.push_back(strip_restart);
        continue;
      }
      const std::size_t count = corners.size() - first_corner;
      if (texcoord) {
        // Two values per corner, or the face's texture coordinates can't be used.
        const std::size_t want = texcoord_offsets_.empty() ? 0 : texcoord_offsets_.back();
        if (texcoord_values_.size() - want != 2 * count) texcoords_usable = false;
        texcoord_offsets_.push_back(texcoord_values_.size());
      }
      face_ends_.push_back(corners.size());
    }
    if (texcoord && !texcoords_usable) {
      out_.warnings.push_back(
          "the faces' texcoord lists don't give two values per corner; "
          "texture coordinates left out");
      texcoord_values_.clear();
    }
    return {};
  }

  std::string skip_scalar(const Property& p, Body& body) {
    double v = 0.0;
    return body.read(p.type, v) ? std::string() : truncated;
  }

  std::string build() {
    MeshBuilder& b = builder_;
    b.reserve(b.positions.size(), face_ends_.size());
    std::vector<std::uint32_t> polygon;
    std::size_t start = 0;
    const bool corner_uvs = !texcoord_values_.empty();
    std::size_t t = 0;
    for (const std::size_t end : face_ends_) {
      polygon.clear();
      for (std::size_t k = start; k < end; ++k) {
        std::uint32_t m = 0;
        glm::vec2 uv;
        if (corner_uvs) {
          const std::size_t at = (t == 0 ? 0 : texcoord_offsets_[t - 1]) + 2 * (k - start);
          uv = glm::vec2(texcoord_values_[at], texcoord_values_[at + 1]);
        }
        if (!b.corner(face_corners_[k], corner_uvs ? &uv : nullptr, nullptr, m)) return b.error();
        polygon.push_back(m);
      }
      if (!b.polygon(polygon.data(), polygon.size())) return b.error();
      start = end;
      ++t;
    }
    std::string problem = build_strips();
    if (!problem.empty()) return problem;
    if (b.skipped() > 0) {
      out_.warnings.push_back(std::to_string(b.skipped()) +
                              " face(s) with fewer than 3 corners were skipped");
    }
    out_.model.meshes.push_back(b.finish());
    return {};
  }

  // Strips are in strip_corners_, each ended by strip_restart. Triangle j of a strip is
  // (s[j], s[j+1], s[j+2]), its first two corners swapped for odd j so that every triangle
  // faces the same way; triangles with a repeated corner only join strips and are dropped.
  std::string build_strips() {
    MeshBuilder& b = builder_;
    std::uint32_t window[2] = {};
    std::size_t in_strip = 0;
    for (const std::uint32_t v : strip_corners_) {
      if (v == strip_restart) {
        in_strip = 0;
        continue;
      }
      std::uint32_t m = 0;
      if (!b.corner(v, nullptr, nullptr, m)) return b.error();
      if (in_strip >= 2) {
        const std::uint32_t a = (in_strip % 2 == 0) ? window[0] : window[1];
        const std::uint32_t c = (in_strip % 2 == 0) ? window[1] : window[0];
        if (a != c && a != m && c != m && !b.triangle(a, c, m)) return b.error();
      }
      window[0] = window[1];
      window[1] = m;
      ++in_strip;
    }
    return {};
  }

  const ImportLimits& limits_;
  LoadResult& out_;
  MeshBuilder builder_{limits_};
  std::uint64_t vertex_count_ = 0;
  static constexpr std::uint32_t strip_restart = UINT32_MAX;
  std::vector<std::uint32_t> face_corners_;
  std::vector<std::uint32_t> strip_corners_;
  std::vector<std::size_t> face_ends_;
  std::vector<float> texcoord_values_;
  std::vector<std::size_t> texcoord_offsets_;  // per face: end of its texture coordinates
};

}  // namespace

void read_ply(const Bytes& bytes, const ImportLimits& limits, LoadResult& out) {
  PlyReader reader(limits, out);
  out.error = reader.read(bytes);
}

}  // namespace posable::scene::detail
