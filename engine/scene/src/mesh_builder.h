#pragma once
// Builds a scene::Mesh from what the polygon formats hold: an array of file vertices (positions
// with optional normals, texture coordinates and colours) and polygons whose corners name a file
// vertex, optionally with a texture coordinate or normal of their own (OBJ's `v/vt/vn`, PLY's
// per-face `texcoord`). The mesh gets one vertex per distinct (file vertex, texture coordinate,
// normal) that some polygon uses, in order of first use; unused file vertices are left out.
// Polygons become triangle fans.

#include <cstdint>
#include <string>
#include <vector>

#include <scene/import.h>
#include <scene/model.h>
#include <glm/glm.hpp>

namespace posable::scene::detail {

class MeshBuilder {
 public:
  explicit MeshBuilder(const ImportLimits& limits) : limits_(limits) {}

  // File vertices. Normals, uvs and colours are empty or as long as positions; more may be
  // added between corners (OBJ interleaves vertices and faces).
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> colors;

  /// The mesh vertex for a corner at file vertex `v` (which must be < positions.size()); `uv`
  /// and `normal` override the file vertex's own when not null. False (with error() set) when
  /// the mesh would exceed the vertex limit.
  bool corner(std::uint32_t v, const glm::vec2* uv, const glm::vec3* normal, std::uint32_t& out);

  /// Adds a polygon over mesh vertices returned by corner(), as a fan. Polygons of fewer than 3
  /// corners are counted and skipped. False (with error() set) past the triangle limit.
  bool polygon(const std::uint32_t* corners, std::size_t count);

  /// Adds one triangle over mesh vertices, with the same limit as polygon().
  bool triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);

  /// Room for about this many mesh vertices and triangles, where a format knows or can count
  /// them before it reads: a large mesh then grows no array by copying it.
  void reserve(std::size_t vertices, std::size_t triangles);

  /// Polygons skipped for having fewer than 3 corners.
  [[nodiscard]] std::size_t skipped() const { return skipped_; }
  [[nodiscard]] const std::string& error() const { return error_; }

  /// Triangles added so far.
  [[nodiscard]] std::size_t triangles() const { return mesh_.indices.size() / 3; }

  /// The finished mesh, normals normalized (zero ones become +Z). Leaves the builder empty.
  Mesh finish();

 private:
  const ImportLimits& limits_;
  // Its uvs, normals and colours stay empty while every vertex has the default (zero, zero,
  // white), and are filled out where one does not, or in finish() where the mesh has them: a
  // mesh without them writes no array it then drops.
  Mesh mesh_;
  std::vector<std::uint32_t> first_;  // per file vertex: its first mesh vertex, or none
  std::vector<std::uint32_t> next_;   // per mesh vertex: the next one of the same file vertex
  bool corner_uvs_ = false;
  bool corner_normals_ = false;
  std::size_t skipped_ = 0;
  std::string error_;
};

}  // namespace posable::scene::detail
