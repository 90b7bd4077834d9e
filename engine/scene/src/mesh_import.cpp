// OBJ, PLY, OFF and STL import through OpenMesh. OpenMesh's readers trust counts and indices in
// the file and loop forever on some malformed headers, so each format is first walked here to
// prove every count and index is in range, and handed to OpenMesh rewritten in the plain layout
// its reader expects. OpenMesh reads from memory: nothing else, such as an OBJ's material
// library, is opened.

#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>
#include <tuple>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "import_formats.h"

namespace posable::scene::detail {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// Splits text into lines (without their end-of-line characters).
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

bool parse_int(std::string_view s, long long& value) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size();
}

// from_chars reads "nan" and "inf" too, so that they can be reported as such; it does not take
// the leading '+' that some writers emit.
bool parse_double(std::string_view s, double& value) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

std::string check_obj(std::string_view text, std::string& canonical) {
  long long vertices = 0;
  long long uvs = 0;
  long long normals = 0;
  std::size_t line_number = 0;
  const auto check_ref = [&](std::string_view token, long long count, const char* what,
                             std::string& problem) {
    long long i = 0;
    if (!parse_int(token, i)) {
      problem = "line " + std::to_string(line_number) + ": bad " + what + " index '" +
                std::string(token.substr(0, 20)) + "'";
      return;
    }
    if (i == 0 || i > count || i < -count) {
      problem = "line " + std::to_string(line_number) + ": " + what + " index " +
                std::to_string(i) + " is out of range (" + std::to_string(count) + " defined)";
    }
  };
  for (std::string_view line : split_lines(text)) {
    ++line_number;
    const std::vector<std::string_view> t = split_ws(line);
    // Material libraries are never opened: only the geometry is read.
    if (!t.empty() && t[0] != "mtllib") canonical.append(line).push_back('\n');
    if (t.empty()) continue;
    if (t[0] == "v") {
      ++vertices;
      if (t.size() < 4)
        return "line " + std::to_string(line_number) + ": a vertex needs 3 coordinates";
      for (std::size_t c = 1; c < 4; ++c) {
        double x = 0.0;
        if (!parse_double(t[c], x)) {
          return "line " + std::to_string(line_number) + ": bad coordinate '" +
                 std::string(t[c].substr(0, 20)) + "'";
        }
        if (!std::isfinite(x)) {
          return "line " + std::to_string(line_number) + ": vertex " + std::to_string(vertices) +
                 " has a NaN or infinite coordinate";
        }
      }
    } else if (t[0] == "vt") {
      ++uvs;
    } else if (t[0] == "vn") {
      ++normals;
    } else if (t[0] == "f") {
      std::string problem;
      for (std::size_t k = 1; k < t.size() && problem.empty(); ++k) {
        std::string_view corner = t[k];
        const std::size_t s1 = corner.find('/');
        check_ref(corner.substr(0, s1), vertices, "vertex", problem);
        if (s1 == std::string_view::npos || !problem.empty()) continue;
        const std::string_view rest = corner.substr(s1 + 1);
        const std::size_t s2 = rest.find('/');
        const std::string_view uv = rest.substr(0, s2);
        if (!uv.empty()) check_ref(uv, uvs, "texture coordinate", problem);
        if (s2 != std::string_view::npos && problem.empty()) {
          check_ref(rest.substr(s2 + 1), normals, "normal", problem);
        }
      }
      if (!problem.empty()) return problem;
    }
  }
  return {};
}

struct PlyProperty {
  std::string name;
  int size = 0;        // scalar size, or the list's item size
  int count_size = 0;  // list count size; 0 for a scalar
  bool is_float = false;
  bool is_signed = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

bool ply_type(std::string_view t, PlyProperty& p) {
  static const std::map<std::string_view, std::tuple<int, bool, bool>> types = {
      {"char", {1, false, true}},    {"int8", {1, false, true}},    {"uchar", {1, false, false}},
      {"uint8", {1, false, false}},  {"short", {2, false, true}},   {"int16", {2, false, true}},
      {"ushort", {2, false, false}}, {"uint16", {2, false, false}}, {"int", {4, false, true}},
      {"int32", {4, false, true}},   {"uint", {4, false, false}},   {"uint32", {4, false, false}},
      {"float", {4, true, true}},    {"float32", {4, true, true}},  {"double", {8, true, true}},
      {"float64", {8, true, true}}};
  const auto it = types.find(t);
  if (it == types.end()) return false;
  std::tie(p.size, p.is_float, p.is_signed) = it->second;
  return true;
}

double ply_value(const std::uint8_t* p, const PlyProperty& prop, int size, bool big_endian) {
  std::uint8_t b[8] = {};
  for (int i = 0; i < size; ++i) b[i] = big_endian ? p[size - 1 - i] : p[i];
  if (prop.is_float && size == 4) {
    float f;
    std::memcpy(&f, b, 4);
    return f;
  }
  if (prop.is_float) {
    double d;
    std::memcpy(&d, b, 8);
    return d;
  }
  std::uint64_t u = 0;
  std::memcpy(&u, b, static_cast<std::size_t>(size));  // little-endian host
  if (prop.is_signed && size < 8 && (u >> (8 * size - 1)) != 0) {
    return static_cast<double>(static_cast<std::int64_t>(u | (~std::uint64_t{0} << (8 * size))));
  }
  return static_cast<double>(u);
}

const char* ply_type_name(const PlyProperty& p, int size) {
  if (p.is_float) return size == 4 ? "float" : "double";
  switch (size) {
    case 1:
      return p.is_signed ? "char" : "uchar";
    case 2:
      return p.is_signed ? "short" : "ushort";
    default:
      return p.is_signed ? "int" : "uint";
  }
}

// Accepts the PLY layouts OpenMesh reads reliably (a vertex element of scalar properties, then a
// face element with only its index list), walks the body to prove every count and index, and
// writes the file again with a header in the exact form OpenMesh parses.
std::string check_ply(const Bytes& bytes, std::string& canonical) {
  const std::string_view all(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t at = 0;
  bool ended = false;
  bool first = true;
  while (at < all.size() && at < 65536 && !ended) {
    std::size_t eol = all.find('\n', at);
    if (eol == std::string_view::npos) break;
    std::string_view line = all.substr(at, eol - at);
    at = eol + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> t = split_ws(line);
    if (first) {
      if (t.size() != 1 || (t[0] != "ply" && t[0] != "PLY"))
        return "not a PLY file (no 'ply' line)";
      first = false;
      continue;
    }
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header" && t.size() == 1) {
      ended = true;
    } else if (t[0] == "format" && t.size() == 3) {
      format = std::string(t[1]);
    } else if (t[0] == "element" && t.size() == 3) {
      long long count = 0;
      if (!parse_int(t[2], count) || count < 0 || count > 0x7fffffff) {
        return "PLY header: bad element count";
      }
      if (t[1] != "vertex" && t[1] != "face") {
        return "PLY element '" + std::string(t[1].substr(0, 20)) + "' is not supported";
      }
      elements.push_back({std::string(t[1]), static_cast<std::uint64_t>(count), {}});
    } else if (t[0] == "property" && !elements.empty()) {
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        PlyProperty c;
        if (!ply_type(t[2], c) || c.is_float || !ply_type(t[3], p) || p.is_float) {
          return "PLY header: bad list property";
        }
        p.count_size = c.size;
        p.name = std::string(t[4]);
      } else if (t.size() == 3 && ply_type(t[1], p)) {
        p.name = std::string(t[2]);
      } else {
        return "PLY header: bad property line";
      }
      elements.back().properties.push_back(p);
    } else {
      return "PLY header: unexpected line '" + std::string(line.substr(0, 40)) + "'";
    }
  }
  if (!ended) return "not a PLY file (no end_header line)";
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian") return "PLY header: unknown format";
  if (elements.empty() || elements[0].name != "vertex" ||
      (elements.size() == 2 && elements[1].name != "face") || elements.size() > 2) {
    return "PLY: expected a vertex element followed by a face element";
  }
  for (const PlyProperty& p : elements[0].properties) {
    if (p.count_size > 0) return "PLY: list properties on vertices are not supported";
  }
  if (elements.size() == 2) {
    const auto& fp = elements[1].properties;
    if (fp.size() != 1 || fp[0].count_size == 0 ||
        (fp[0].name != "vertex_indices" && fp[0].name != "vertex_index")) {
      return "PLY: faces must have exactly one property, the vertex_indices list";
    }
  }
  const std::uint64_t vertex_count = elements[0].count;
  const std::size_t body = at;
  const std::size_t size = bytes.size();
  std::vector<std::string_view> tokens;
  std::size_t next_token = 0;
  if (ascii) tokens = split_ws(all.substr(body));
  const std::string truncated = "truncated PLY: the body ends before the header's counts are met";
  std::string ascii_body;
  for (const PlyElement& e : elements) {
    if (e.properties.empty() && e.count > 0) return "PLY: an element without properties";
    // Every item takes at least one byte (binary) or token (ASCII): this bounds the loop.
    if (e.count > size) return truncated;
    const bool is_face = e.name == "face";
    for (std::uint64_t item = 0; item < e.count; ++item) {
      for (const PlyProperty& p : e.properties) {
        std::uint64_t n = 1;
        if (p.count_size > 0) {
          double c = 0.0;
          if (ascii) {
            if (next_token >= tokens.size() || !parse_double(tokens[next_token], c))
              return truncated;
            ascii_body.append(tokens[next_token++]).push_back(' ');
          } else {
            if (size - at < static_cast<std::size_t>(p.count_size)) return truncated;
            PlyProperty counter;
            counter.size = p.count_size;
            c = ply_value(bytes.data() + at, counter, p.count_size, big);
            at += static_cast<std::size_t>(p.count_size);
          }
          if (c < 0.0 || c > 1e6 || c != std::floor(c)) return "PLY: a list has an invalid length";
          n = static_cast<std::uint64_t>(c);
        }
        for (std::uint64_t k = 0; k < n; ++k) {
          double v = 0.0;
          if (ascii) {
            if (next_token >= tokens.size() || !parse_double(tokens[next_token], v))
              return truncated;
            ascii_body.append(tokens[next_token++]).push_back(' ');
          } else {
            if (size - at < static_cast<std::size_t>(p.size)) return truncated;
            v = ply_value(bytes.data() + at, p, p.size, big);
            at += static_cast<std::size_t>(p.size);
          }
          if (is_face &&
              (v < 0.0 || v >= static_cast<double>(vertex_count) || v != std::floor(v))) {
            return "PLY: face " + std::to_string(item) + " has vertex index " +
                   std::to_string(static_cast<long long>(v)) + " out of range (" +
                   std::to_string(vertex_count) + " vertices)";
          }
        }
      }
      if (ascii) ascii_body.back() = '\n';
    }
  }
  canonical = "ply\nformat " + format + " 1.0\n";
  for (const PlyElement& e : elements) {
    canonical += "element " + e.name + " " + std::to_string(e.count) + "\n";
    for (const PlyProperty& p : e.properties) {
      if (p.count_size > 0) {
        PlyProperty counter;
        canonical += std::string("property list ") + ply_type_name(counter, p.count_size) + " " +
                     ply_type_name(p, p.size) + " " + p.name + "\n";
      } else {
        canonical += std::string("property ") + ply_type_name(p, p.size) + " " + p.name + "\n";
      }
    }
  }
  canonical += "end_header\n";
  if (ascii) {
    canonical += ascii_body;
  } else {
    canonical.append(all.substr(body, at - body));
  }
  return {};
}

// Walks an ASCII OFF file and writes it again in the layout OpenMesh's reader assumes: the
// header alone on its line, the counts on the next, one vertex or face per line, no comments.
std::string check_off(std::string_view text, std::string& canonical) {
  std::vector<std::string_view> lines;
  for (std::string_view line : split_lines(text)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    if (!split_ws(line).empty()) lines.push_back(line);
  }
  if (lines.empty()) return "not an OFF file (no header)";
  std::vector<std::string_view> head = split_ws(lines[0]);
  std::string_view magic = head[0];
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF") {
    return "not an OFF file (no 'OFF' header)";
  }
  std::string_view flags = magic.substr(0, magic.size() - 3);
  const bool st = flags.substr(0, 2) == "ST";
  if (st) flags.remove_prefix(2);
  const bool color = !flags.empty() && flags[0] == 'C';
  if (color) flags.remove_prefix(1);
  const bool normal = !flags.empty() && flags[0] == 'N';
  if (normal) flags.remove_prefix(1);
  if (!flags.empty())
    return "OFF variant '" + std::string(magic.substr(0, 10)) + "' is not supported";
  std::size_t next = 1;
  head.erase(head.begin());
  if (!head.empty() && head[0] == "BINARY") return "binary OFF files are not supported";
  if (head.empty()) {
    if (lines.size() < 2) return "truncated OFF: no counts";
    head = split_ws(lines[1]);
    next = 2;
  }
  long long nv = 0;
  long long nf = 0;
  if (head.size() < 2 || !parse_int(head[0], nv) || !parse_int(head[1], nf) || nv < 0 || nf < 0) {
    return "OFF: bad vertex and face counts";
  }
  if (static_cast<std::uint64_t>(nv) + static_cast<std::uint64_t>(nf) > lines.size() - next) {
    return "truncated OFF: the header claims " + std::to_string(nv) + " vertices and " +
           std::to_string(nf) + " faces, the file has " + std::to_string(lines.size() - next) +
           " lines after it";
  }
  canonical = std::string(magic) + "\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n";
  const std::size_t per_vertex = 3 + (normal ? 3 : 0) + (st ? 2 : 0);
  for (long long v = 0; v < nv; ++v) {
    const std::vector<std::string_view> t = split_ws(lines[next++]);
    if (t.size() < per_vertex) {
      return "OFF: vertex " + std::to_string(v) + " has fewer than " + std::to_string(per_vertex) +
             " values";
    }
    for (std::size_t c = 0; c < t.size(); ++c) {
      double x = 0.0;
      if (!parse_double(t[c], x)) return "OFF: vertex " + std::to_string(v) + " has a bad value";
      if (c < 3 && !std::isfinite(x)) {
        return "OFF: vertex " + std::to_string(v) + " has a NaN or infinite coordinate";
      }
      canonical.append(t[c]).push_back(c + 1 < t.size() ? ' ' : '\n');
    }
  }
  for (long long f = 0; f < nf; ++f) {
    const std::vector<std::string_view> t = split_ws(lines[next++]);
    long long k = 0;
    if (!parse_int(t[0], k) || k < 0 || k > 1000000 || static_cast<std::size_t>(k) + 1 > t.size()) {
      return "OFF: face " + std::to_string(f) + " is malformed";
    }
    for (long long i = 1; i <= k; ++i) {
      long long index = 0;
      if (!parse_int(t[static_cast<std::size_t>(i)], index) || index < 0 || index >= nv) {
        return "OFF: face " + std::to_string(f) + " has a vertex index out of range (" +
               std::to_string(nv) + " vertices)";
      }
    }
    // Face colours are only read by the reader for C variants; elsewhere they would shift it.
    const std::size_t keep = color ? t.size() : static_cast<std::size_t>(k) + 1;
    for (std::size_t c = 0; c < keep; ++c) {
      double x = 0.0;
      if (c > static_cast<std::size_t>(k) && !parse_double(t[c], x)) {
        return "OFF: face " + std::to_string(f) + " has a bad colour";
      }
      canonical.append(t[c]).push_back(c + 1 < keep ? ' ' : '\n');
    }
  }
  return {};
}

// Decides binary or ASCII STL; a binary file must hold the triangles its header counts.
std::string check_stl(const Bytes& bytes, bool& binary) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool says_solid = first != std::string_view::npos && text.substr(first, 5) == "solid";
  if (bytes.size() >= 84) {
    const std::uint64_t n = static_cast<std::uint64_t>(bytes[80]) | std::uint64_t{bytes[81]} << 8 |
                            std::uint64_t{bytes[82]} << 16 | std::uint64_t{bytes[83]} << 24;
    if (84 + 50 * n == bytes.size()) {
      binary = true;
      return {};
    }
    if (!says_solid || text.find("facet") == std::string_view::npos) {
      binary = true;
      if (84 + 50 * n > bytes.size()) {
        return "truncated binary STL: the header claims " + std::to_string(n) +
               " triangles, the file holds " + std::to_string((bytes.size() - 84) / 50);
      }
      return {};
    }
  } else if (!says_solid) {
    return "truncated binary STL: " + std::to_string(bytes.size()) +
           " bytes, shorter than its header";
  }
  binary = false;
  return {};
}

}  // namespace

void read_polygon_mesh(const Bytes& bytes, const std::string& format, LoadResult& out) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  bool binary_stl = false;
  std::string canonical;
  if (format == "obj") {
    out.error = check_obj(text, canonical);
  } else if (format == "ply") {
    out.error = check_ply(bytes, canonical);
  } else if (format == "off") {
    out.error = check_off(text, canonical);
  } else {
    out.error = check_stl(bytes, binary_stl);
    canonical = std::string(text);
  }
  if (!out.ok()) return;

  PolyMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_vertex_texcoords2D();
  mesh.request_vertex_colors();
  mesh.request_halfedge_texcoords2D();
  mesh.request_face_normals();
  OpenMesh::IO::Options opt;
  opt += OpenMesh::IO::Options::VertexNormal;
  opt += OpenMesh::IO::Options::VertexTexCoord;
  opt += OpenMesh::IO::Options::VertexColor;
  opt += OpenMesh::IO::Options::FaceTexCoord;
  if (binary_stl) opt += OpenMesh::IO::Options::Binary;
  std::istringstream in(canonical, std::ios::in | std::ios::binary);
  // OpenMesh's readers are process-wide singletons that keep per-file state while reading.
  static std::mutex openmesh_readers;
  std::unique_lock lock(openmesh_readers);
  const bool read = OpenMesh::IO::read_mesh(mesh, in, "." + format, opt);
  lock.unlock();
  if (!read) {
    out.error = "the " + format + " reader could not parse the file";
    return;
  }
  const bool has_normals = opt.check(OpenMesh::IO::Options::VertexNormal);
  const bool has_colors = opt.check(OpenMesh::IO::Options::VertexColor);
  const bool corner_uvs = opt.check(OpenMesh::IO::Options::FaceTexCoord);
  const bool vertex_uvs = !corner_uvs && opt.check(OpenMesh::IO::Options::VertexTexCoord);

  // One output vertex per mesh vertex, or per (vertex, uv) pair where UVs belong to corners.
  Mesh result;
  std::map<std::tuple<int, float, float>, std::uint32_t> corner_vertex;
  std::vector<std::uint32_t> plain(mesh.n_vertices(), UINT32_MAX);
  const auto output_vertex = [&](PolyMesh::HalfedgeHandle h) {
    const PolyMesh::VertexHandle v = mesh.to_vertex_handle(h);
    std::uint32_t* slot = nullptr;
    glm::vec2 uv(0.0f);
    if (corner_uvs) {
      const auto t = mesh.texcoord2D(h);
      uv = glm::vec2(t[0], t[1]);
      const auto [it, fresh] = corner_vertex.try_emplace({v.idx(), uv.x, uv.y}, UINT32_MAX);
      slot = &it->second;
      (void)fresh;
    } else {
      slot = &plain[static_cast<std::size_t>(v.idx())];
      if (vertex_uvs) {
        const auto t = mesh.texcoord2D(v);
        uv = glm::vec2(t[0], t[1]);
      }
    }
    if (*slot == UINT32_MAX) {
      *slot = static_cast<std::uint32_t>(result.positions.size());
      const auto p = mesh.point(v);
      result.positions.emplace_back(p[0], p[1], p[2]);
      if (has_normals) {
        const auto n = mesh.normal(v);
        result.normals.emplace_back(n[0], n[1], n[2]);
      }
      if (corner_uvs || vertex_uvs) result.uvs.push_back(uv);
      if (has_colors) {
        const auto c = mesh.color(v);
        result.colors.emplace_back(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f);
      }
    }
    return *slot;
  };
  for (const auto f : mesh.faces()) {
    std::vector<std::uint32_t> corners;
    for (const auto h : mesh.fh_range(f)) corners.push_back(output_vertex(h));
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      result.indices.insert(result.indices.end(), {corners[0], corners[k], corners[k + 1]});
    }
  }
  for (glm::vec3& n : result.normals) {
    const float len = glm::length(n);
    n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  out.model.meshes.push_back(std::move(result));
}

}  // namespace posable::scene::detail
