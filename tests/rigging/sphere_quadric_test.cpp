#include <rigging/sphere_quadric.h>

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace posable::rigging {
namespace {

TEST(SphereQuadric, PlaneQuadricIsSquaredDistanceToTheSphereSurface) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double weight = 0.5 + std::abs(u(rng));
    const SphereQuadric q = SphereQuadric::plane(p, n, weight);
    const Sphere s{{u(rng), u(rng), u(rng)}, std::abs(u(rng))};
    const double expected = weight * std::pow((s.center - p).dot(n) + s.radius, 2);
    EXPECT_NEAR(q.evaluate(s), expected, 1e-12 * (1.0 + expected));
  }
}

TEST(SphereQuadric, SumOfQuadricsIsSumOfErrors) {
  const SphereQuadric a = SphereQuadric::plane({0, 0, 0}, {0, 0, 1}, 2.0);
  const SphereQuadric b = SphereQuadric::plane({1, 0, 0}, {1, 0, 0}, 3.0);
  SphereQuadric sum = a;
  sum += b;
  const Sphere s{{0.2, -0.3, 0.4}, 0.25};
  EXPECT_NEAR(sum.evaluate(s), a.evaluate(s) + b.evaluate(s), 1e-14);
}

TEST(SphereQuadric, TangentPlanesOfASphereRecoverIt) {
  const Eigen::Vector3d centre(0.3, -0.2, 0.1);
  const double radius = 0.4;
  SphereQuadric q;
  for (int i = 0; i < 40; ++i) {
    const double theta = std::acos(1.0 - 2.0 * (i + 0.5) / 40.0);
    const double phi = std::numbers::pi * (1.0 + std::sqrt(5.0)) * i;
    const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                            std::cos(theta));
    q += SphereQuadric::plane(centre + radius * n, n, 1.0);
  }
  EXPECT_NEAR(q.evaluate({centre, radius}), 0.0, 1e-12);
  q += SphereQuadric::pull({centre + Eigen::Vector3d(0.1, 0, 0), 0.0}, 1e-9);
  const Sphere s = optimal_sphere(q, 10.0);
  EXPECT_LT((s.center - centre).norm(), 1e-6);
  EXPECT_NEAR(s.radius, radius, 1e-6);
}

TEST(SphereQuadric, FlatPatchStaysWellPosedAndRadiusStaysInRange) {
  // Every plane is the same: the unregularized system is singular.
  SphereQuadric q;
  for (int i = 0; i < 4; ++i) q += SphereQuadric::plane({0.1 * i, 0.2 * i, 0}, {0, 0, 1}, 1.0);
  SphereQuadric pulled = q;
  pulled += SphereQuadric::pull({{0.1, 0.1, 0.0}, 0.0}, 1e-3);
  const Sphere s = optimal_sphere(pulled, 0.05);
  ASSERT_TRUE(s.center.allFinite());
  EXPECT_GE(s.radius, 0.0);
  EXPECT_LE(s.radius, 0.05);
  // The sphere stays tangent to the plane from below.
  EXPECT_NEAR(s.center.z() + s.radius, 0.0, 1e-3);

  // A patch wanting a larger sphere than allowed is held at the bound.
  q += SphereQuadric::pull({{0.1, 0.1, -1.0}, 1.0}, 1e-3);
  const Sphere capped = optimal_sphere(q, 0.05);
  EXPECT_DOUBLE_EQ(capped.radius, 0.05);
}

}  // namespace
}  // namespace posable::rigging
