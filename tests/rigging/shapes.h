#pragma once
// Small meshes built in code for rigging tests, as flat arrays (3 floats per vertex, 3 indices
// per triangle), the form rigging takes.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace posable::rigging::test {

struct Shape {
  std::vector<float> positions;
  std::vector<std::uint32_t> triangles;

  [[nodiscard]] int vertex_count() const { return static_cast<int>(positions.size() / 3); }
  [[nodiscard]] Eigen::Vector3d vertex(int i) const {
    const auto at = 3 * static_cast<std::size_t>(i);
    return {positions[at], positions[at + 1], positions[at + 2]};
  }
  void append(const Shape& other);
  /// The triangles as the index matrix the rigging internals take.
  [[nodiscard]] Eigen::MatrixX3i triangle_matrix() const;
};

/// A UV sphere with `rings` latitude bands and `segments` longitude segments.
Shape uv_sphere(const Eigen::Vector3d& centre, double radius, int rings, int segments);

/// A capsule along +Y from `base`: a cylinder of `length` with hemispherical caps.
Shape capsule(const Eigen::Vector3d& base, double radius, double length, int rings, int segments);

/// A closed tube of `radius` bent at a right angle: from the origin along +X for `leg`, then
/// along +Y for `leg`. Used as a two-part limb.
Shape bent_tube(double radius, double leg, int steps_per_leg, int segments);

/// An axis-aligned box as 12 triangles with 24 split vertices (4 per face, as glTF stores hard
/// edges), so welding matters.
Shape split_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

}  // namespace posable::rigging::test
