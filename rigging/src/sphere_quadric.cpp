#include <rigging/sphere_quadric.h>

#include <algorithm>

#include <Eigen/Dense>

#include "spd_solve4.h"

namespace posable::rigging {

SphereQuadric SphereQuadric::plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                   double weight) {
  // ((q - p) . n + r) = n~ . s - d with n~ = (n, 1) and d = p . n.
  const Eigen::Vector4d n(normal.x(), normal.y(), normal.z(), 1.0);
  const double d = point.dot(normal);
  SphereQuadric q;
  q.A = weight * n * n.transpose();
  q.b = weight * d * n;
  q.c = weight * d * d;
  return q;
}

SphereQuadric SphereQuadric::pull(const Sphere& target, double weight) {
  const Eigen::Vector4d t(target.center.x(), target.center.y(), target.center.z(), target.radius);
  SphereQuadric q;
  q.A = weight * Eigen::Matrix4d::Identity();
  q.b = weight * t;
  q.c = weight * t.squaredNorm();
  return q;
}

double SphereQuadric::evaluate(const Sphere& s) const {
  const Eigen::Vector4d v(s.center.x(), s.center.y(), s.center.z(), s.radius);
  return v.dot(A * v) - 2.0 * b.dot(v) + c;
}

Sphere optimal_sphere(const SphereQuadric& q, double max_radius) {
  const Eigen::Matrix4d& a = q.A;
  const Eigen::Vector4d& b = q.b;
  const Eigen::Vector4d s = spd_solve4(a, b);
  if (s.allFinite() && s.w() >= 0.0 && s.w() <= max_radius) {
    return {s.head<3>(), s.w()};
  }
  // Radius at its bound: minimize over the centre alone.
  const double r = s.allFinite() ? std::clamp(s.w(), 0.0, max_radius) : 0.0;
  const Eigen::Vector3d rhs = b.head<3>() - a.block<3, 1>(0, 3) * r;
  return {a.topLeftCorner<3, 3>().llt().solve(rhs), r};
}

}  // namespace posable::rigging
