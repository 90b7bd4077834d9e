#pragma once
// Turns any triangle input into the clean, welded, unit-sized mesh the rest of rigging works on,
// keeping the maps back to the input's vertices and to its original placement.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <rigging/report.h>

namespace posable::rigging {

struct PrepareOptions {
  /// Positions closer than this (relative to the bounding-box diagonal) are one vertex. glTF
  /// splits vertices at UV seams and hard normals; welding makes those seams one surface again.
  double weld_tolerance = 1e-5;
};

/// The welded mesh, centred at the origin with a bounding-box diagonal of 1.
struct PreparedMesh {
  Eigen::MatrixX3d positions;  // welded vertices, normalized
  Eigen::MatrixX3i triangles;  // cleaned: no degenerate or duplicate triangles
  std::vector<int> welded_of;  // input vertex -> welded vertex (always valid)
  std::vector<int> part_of;    // welded vertex -> connected part, 0-based
  /// Each edge of the triangles once, as (a, b) with a < b, in ascending order (what the
  /// collapses, the heat equation's pattern and the skin each need; found once, here).
  std::vector<std::array<int, 2>> edges;
  int part_count = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // input = positions * scale + center
  double scale = 1.0;
  PreparationReport report;

  /// Input coordinates of a normalized point.
  [[nodiscard]] Eigen::Vector3d to_input(const Eigen::Vector3d& p) const {
    return p * scale + center;
  }
};

struct PrepareResult {
  PreparedMesh mesh;
  std::string error;  // empty on success
  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// Validates and prepares `positions` (3 floats per vertex) and `triangles` (3 indices each).
/// Fails with a message on empty input, indices out of range, non-finite coordinates, or a mesh
/// with no triangle of positive area. Vertices in no triangle are mapped to their nearest welded
/// vertex. Any thread.
PrepareResult prepare_mesh(std::span<const float> positions,
                           std::span<const std::uint32_t> triangles,
                           const PrepareOptions& options = {});

/// Per-vertex unit normals (area-weighted) and barycentric areas (a third of each incident
/// triangle's area) of a triangle mesh.
void vertex_normals_and_areas(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& triangles,
                              Eigen::MatrixX3d& normals, Eigen::VectorXd& areas);

}  // namespace posable::rigging
