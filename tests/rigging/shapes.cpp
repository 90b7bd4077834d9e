#include "shapes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace posable::rigging::test {

Eigen::MatrixX3i Shape::triangle_matrix() const {
  Eigen::MatrixX3i m(static_cast<Eigen::Index>(triangles.size() / 3), 3);
  for (Eigen::Index t = 0; t < m.rows(); ++t) {
    for (int k = 0; k < 3; ++k) m(t, k) = static_cast<int>(triangles[3 * t + k]);
  }
  return m;
}

void Shape::append(const Shape& other) {
  const auto offset = static_cast<std::uint32_t>(vertex_count());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  for (std::uint32_t i : other.triangles) triangles.push_back(i + offset);
}

namespace {

void push(Shape& s, const Eigen::Vector3d& p) {
  s.positions.push_back(static_cast<float>(p.x()));
  s.positions.push_back(static_cast<float>(p.y()));
  s.positions.push_back(static_cast<float>(p.z()));
}

// Closed surface of revolution around +Y from a profile of (radius, height) points whose first
// and last radii are zero (the poles).
Shape revolve(const std::vector<Eigen::Vector2d>& profile, const Eigen::Vector3d& base,
              int segments) {
  Shape s;
  const int rings = static_cast<int>(profile.size()) - 1;
  push(s, base + Eigen::Vector3d(0, profile.front().y(), 0));
  for (int r = 1; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / segments;
      push(s, base + Eigen::Vector3d(profile[r].x() * std::cos(a), profile[r].y(),
                                     -profile[r].x() * std::sin(a)));
    }
  }
  push(s, base + Eigen::Vector3d(0, profile.back().y(), 0));
  const auto ring = [&](int r, int k) {
    return static_cast<std::uint32_t>(1 + (r - 1) * segments + (k % segments));
  };
  const auto top = static_cast<std::uint32_t>(s.vertex_count() - 1);
  for (int k = 0; k < segments; ++k) {
    s.triangles.insert(s.triangles.end(), {0u, ring(1, k + 1), ring(1, k)});
    s.triangles.insert(s.triangles.end(), {top, ring(rings - 1, k), ring(rings - 1, k + 1)});
  }
  for (int r = 1; r + 1 < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      s.triangles.insert(s.triangles.end(), {ring(r, k), ring(r, k + 1), ring(r + 1, k + 1)});
      s.triangles.insert(s.triangles.end(), {ring(r, k), ring(r + 1, k + 1), ring(r + 1, k)});
    }
  }
  return s;
}

}  // namespace

Shape uv_sphere(const Eigen::Vector3d& centre, double radius, int rings, int segments) {
  std::vector<Eigen::Vector2d> profile;
  for (int r = 0; r <= rings; ++r) {
    const double t = std::numbers::pi * r / rings;
    profile.emplace_back(radius * std::sin(t), -radius * std::cos(t));
  }
  return revolve(profile, centre, segments);
}

Shape capsule(const Eigen::Vector3d& base, double radius, double length, int rings, int segments) {
  std::vector<Eigen::Vector2d> profile;
  for (int r = 0; r <= rings; ++r) {  // bottom cap
    const double t = 0.5 * std::numbers::pi * r / rings;
    profile.emplace_back(radius * std::sin(t), radius - radius * std::cos(t));
  }
  const int body = std::max(2, static_cast<int>(std::round(length / radius * rings / 1.5)));
  for (int r = 1; r < body; ++r) {
    profile.emplace_back(radius, radius + length * r / body);
  }
  for (int r = 0; r <= rings; ++r) {  // top cap
    const double t = 0.5 * std::numbers::pi * r / rings;
    profile.emplace_back(radius * std::cos(t), radius + length + radius * std::sin(t));
  }
  return revolve(profile, base, segments);
}

Shape bent_tube(double radius, double leg, int steps_per_leg, int segments) {
  // Centre line: along +X to (leg, 0, 0), then along +Y to (leg, leg, 0); rings are square to the
  // line, with a mitred ring at the corner. Ends are closed with a fan.
  std::vector<Eigen::Vector3d> centres;
  std::vector<Eigen::Vector3d> axes;  // ring plane spanned by (axis x Z) and Z
  for (int i = 0; i <= steps_per_leg; ++i) {
    centres.emplace_back(leg * i / steps_per_leg, 0, 0);
    axes.emplace_back(1, 0, 0);
  }
  axes.back() = Eigen::Vector3d(1, 1, 0).normalized();
  for (int i = 1; i <= steps_per_leg; ++i) {
    centres.emplace_back(leg, leg * i / steps_per_leg, 0);
    axes.emplace_back(0, 1, 0);
  }
  Shape s;
  const Eigen::Vector3d z(0, 0, 1);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Eigen::Vector3d side = axes[i].cross(z).normalized();
    // The mitred ring is stretched so the tube keeps its radius through the corner.
    const double stretch = (i == static_cast<std::size_t>(steps_per_leg)) ? std::sqrt(2.0) : 1.0;
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / segments;
      push(s, centres[i] + radius * (stretch * std::cos(a) * side + std::sin(a) * z));
    }
  }
  const auto rings = static_cast<int>(centres.size());
  const auto at = [&](int r, int k) {
    return static_cast<std::uint32_t>(r * segments + (k % segments));
  };
  for (int r = 0; r + 1 < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      s.triangles.insert(s.triangles.end(), {at(r, k), at(r + 1, k), at(r + 1, k + 1)});
      s.triangles.insert(s.triangles.end(), {at(r, k), at(r + 1, k + 1), at(r, k + 1)});
    }
  }
  push(s, centres.front());
  push(s, centres.back());
  const auto first = static_cast<std::uint32_t>(s.vertex_count() - 2);
  const auto last = first + 1;
  for (int k = 0; k < segments; ++k) {
    s.triangles.insert(s.triangles.end(), {first, at(0, k + 1), at(0, k)});
    s.triangles.insert(s.triangles.end(), {last, at(rings - 1, k), at(rings - 1, k + 1)});
  }
  return s;
}

Shape split_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Shape s;
  const auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                           (i & 4) ? hi.z() : lo.z());
  };
  // Faces as corner quadruples, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    const auto first = static_cast<std::uint32_t>(s.vertex_count());
    for (int c : f) push(s, corner(c));
    s.triangles.insert(s.triangles.end(), {first, first + 1, first + 2});
    s.triangles.insert(s.triangles.end(), {first, first + 2, first + 3});
  }
  return s;
}

}  // namespace posable::rigging::test
