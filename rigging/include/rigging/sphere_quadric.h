#pragma once
// The spherical quadric error metric of Thiery, Guy and Boubekeur (2013): for a sphere
// s = (q, r), the squared signed distance of a plane (p, n) to the sphere's surface,
// ((q - p) . n + r)^2, is a quadric in the 4-vector s. Sums of weighted plane quadrics measure how
// well a sphere fits a patch of surface.

#include <Eigen/Core>

namespace posable::rigging {

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Q(s) = s^T A s - 2 b^T s + c for s = (q_x, q_y, q_z, r).
struct SphereQuadric {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  double c = 0.0;

  /// weight * ((q - point) . normal + r)^2; `normal` must be unit length.
  static SphereQuadric plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                             double weight);

  /// weight * |s - target|^2 in the 4-space of centre and radius: an isotropic pull towards a
  /// sphere, which keeps sums well posed where the planes alone leave a direction free.
  static SphereQuadric pull(const Sphere& target, double weight);

  [[nodiscard]] double evaluate(const Sphere& s) const;

  /// This quadric with every weight multiplied by `factor`.
  [[nodiscard]] SphereQuadric scaled(double factor) const {
    SphereQuadric q;
    q.A = factor * A;
    q.b = factor * b;
    q.c = factor * c;
    return q;
  }

  SphereQuadric& operator+=(const SphereQuadric& o) {
    A += o.A;
    b += o.b;
    c += o.c;
    return *this;
  }
};

/// The sphere minimizing q with the radius held in [0, max_radius]: when the unconstrained
/// optimum leaves that range the radius is fixed at the bound and the centre re-optimized.
/// Precondition: q.A is positive definite (add a pull() to plane sums).
Sphere optimal_sphere(const SphereQuadric& q, double max_radius);

}  // namespace posable::rigging
