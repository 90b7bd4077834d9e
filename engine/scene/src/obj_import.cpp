// Wavefront OBJ: `v x y z [w]` or `v x y z r g b` (the common vertex-colour extension), `vt`,
// `vn`, and `f` with `v`, `v/vt`, `v//vn` or `v/vt/vn` corners, negative indices counting back
// from the latest element. Lines may continue with a trailing backslash; '#' starts a comment.
// Points, lines, groups and smoothing groups are read past.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "import_formats.h"
#include "mesh_builder.h"
#include "text_scan.h"

namespace posable::scene::detail {
namespace {

std::string at_line(std::size_t line) { return "line " + std::to_string(line) + ": "; }

// Resolves a 1-based or negative OBJ reference against the `count` elements defined so far.
bool resolve(std::string_view token, std::size_t count, const char* what, std::size_t line,
             std::uint32_t& index, std::string& error) {
  long long i = 0;
  if (!parse_int(token, i)) {
    error = at_line(line) + "bad " + what + " index '" + std::string(excerpt(token)) + "'";
    return false;
  }
  const auto n = static_cast<long long>(count);
  if (i == 0 || i > n || i < -n) {
    error = at_line(line) + what + " index " + std::to_string(i) + " is out of range (" +
            std::to_string(count) + " defined)";
    return false;
  }
  index = static_cast<std::uint32_t>(i > 0 ? i - 1 : n + i);
  return true;
}

class ObjReader {
 public:
  ObjReader(const ImportLimits& limits, LoadResult& out)
      : limits_(limits), builder_(limits), out_(out) {}

  std::string read(std::string_view text) {
    reserve_for(text);
    LineReader lines(text);
    std::string_view raw;
    std::string joined;
    while (lines.next(raw)) {
      std::string_view line = raw;
      const std::size_t first_line = lines.number();
      // A trailing backslash joins the next line to this one.
      if (!line.empty() && line.back() == '\\') {
        joined.assign(line.substr(0, line.size() - 1));
        while (lines.next(raw)) {
          joined.push_back(' ');
          if (!raw.empty() && raw.back() == '\\') {
            joined.append(raw.substr(0, raw.size() - 1));
          } else {
            joined.append(raw);
            break;
          }
        }
        line = joined;
      }
      const std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      split_tokens(line, tokens_);
      if (tokens_.empty()) continue;
      std::string problem;
      const std::string_view tag = tokens_[0];
      if (tag == "v") {
        problem = vertex(first_line);
      } else if (tag == "vt") {
        problem = texcoord(first_line);
      } else if (tag == "vn") {
        problem = normal(first_line);
      } else if (tag == "f") {
        problem = face(first_line);
      }
      if (!problem.empty()) return problem;
    }
    if (builder_.skipped() > 0) {
      out_.warnings.push_back(std::to_string(builder_.skipped()) +
                              " face(s) with fewer than 3 corners were skipped");
    }
    out_.model.meshes.push_back(builder_.finish());
    return {};
  }

 private:
  bool numbers(std::size_t from, std::size_t count, double* values, std::size_t line,
               std::string& error) const {
    for (std::size_t c = 0; c < count; ++c) {
      if (!parse_double(tokens_[from + c], values[c])) {
        error = at_line(line) + "bad number '" + std::string(excerpt(tokens_[from + c])) + "'";
        return false;
      }
    }
    return true;
  }

  std::string vertex(std::size_t line) {
    if (tokens_.size() < 4) return at_line(line) + "a vertex needs 3 coordinates";
    double v[6] = {};
    const bool colored = tokens_.size() >= 7;
    std::string error;
    if (!numbers(1, colored ? 6 : 3, v, line, error)) return error;
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      return at_line(line) + "vertex " + std::to_string(builder_.positions.size() + 1) +
             " has a NaN or infinite coordinate";
    }
    builder_.positions.emplace_back(v[0], v[1], v[2]);
    // Colours stay empty until a vertex has one; the vertices before it are white.
    glm::vec4 color(1.0f);
    if (colored) {
      any_color_ = true;
      for (int c = 0; c < 3; ++c) {
        color[c] =
            std::isfinite(v[3 + c]) ? static_cast<float>(std::clamp(v[3 + c], 0.0, 1.0)) : 1.0f;
      }
      builder_.colors.resize(builder_.positions.size() - 1, glm::vec4(1.0f));
    }
    if (any_color_) builder_.colors.push_back(color);
    return {};
  }

  std::string texcoord(std::size_t line) {
    double t[2] = {};
    std::string error;
    const std::size_t n = std::min<std::size_t>(tokens_.size() - 1, 2);
    if (n == 0) return at_line(line) + "a texture coordinate needs a value";
    if (!numbers(1, n, t, line, error)) return error;
    texcoords_.emplace_back(t[0], t[1]);
    return {};
  }

  std::string normal(std::size_t line) {
    if (tokens_.size() < 4) return at_line(line) + "a normal needs 3 values";
    double n[3] = {};
    std::string error;
    if (!numbers(1, 3, n, line, error)) return error;
    normals_.emplace_back(n[0], n[1], n[2]);
    return {};
  }

  std::string face(std::size_t line) {
    corners_.clear();
    std::string error;
    for (std::size_t k = 1; k < tokens_.size(); ++k) {
      const std::string_view c = tokens_[k];
      const std::size_t s1 = c.find('/');
      std::uint32_t v = 0;
      if (!resolve(c.substr(0, s1), builder_.positions.size(), "vertex", line, v, error)) {
        return error;
      }
      const glm::vec2* uv = nullptr;
      const glm::vec3* n = nullptr;
      if (s1 != std::string_view::npos) {
        const std::string_view rest = c.substr(s1 + 1);
        const std::size_t s2 = rest.find('/');
        const std::string_view t = rest.substr(0, s2);
        std::uint32_t i = 0;
        if (!t.empty()) {
          if (!resolve(t, texcoords_.size(), "texture coordinate", line, i, error)) return error;
          uv = &texcoords_[i];
        }
        if (s2 != std::string_view::npos && s2 + 1 < rest.size()) {
          if (!resolve(rest.substr(s2 + 1), normals_.size(), "normal", line, i, error)) {
            return error;
          }
          n = &normals_[i];
        }
      }
      std::uint32_t m = 0;
      if (!builder_.corner(v, uv, n, m)) return builder_.error();
      corners_.push_back(m);
    }
    if (!builder_.polygon(corners_.data(), corners_.size())) return builder_.error();
    return {};
  }

  // Room for the vertices and faces the text's lines start (continued lines aside), counted
  // before any is read, so that no array of a large model grows by copying.
  void reserve_for(std::string_view text) {
    std::size_t vertices = 0;
    std::size_t faces = 0;
    for (std::size_t at = 0; at + 1 < text.size();) {
      if (text[at + 1] == ' ' || text[at + 1] == '\t') {
        vertices += text[at] == 'v' ? 1 : 0;
        faces += text[at] == 'f' ? 1 : 0;
      }
      const std::size_t end = text.find('\n', at);
      if (end == std::string_view::npos) break;
      at = end + 1;
    }
    builder_.positions.reserve(std::min<std::size_t>(vertices, limits_.max_vertices));
    builder_.reserve(vertices, faces);
  }

  const ImportLimits& limits_;
  MeshBuilder builder_;
  LoadResult& out_;
  std::vector<std::string_view> tokens_;
  std::vector<glm::vec2> texcoords_;
  std::vector<glm::vec3> normals_;
  std::vector<std::uint32_t> corners_;
  bool any_color_ = false;
};

}  // namespace

void read_obj(std::string_view text, const ImportLimits& limits, LoadResult& out) {
  ObjReader reader(limits, out);
  out.error = reader.read(text);
}

}  // namespace posable::scene::detail
