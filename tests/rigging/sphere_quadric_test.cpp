#include <rigging/sphere_quadric.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "spd_solve4.h"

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

// The collapse's sphere fits go through spd_solve4 in place of Eigen's LLT, so it must give the
// very same bits, for the matrices Eigen cannot factor too (its solve goes on with what it has).
TEST(SphereQuadric, TheFourByFourSolveIsEigensBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> decades(-2.0, 2.0);
  const double inf = std::numeric_limits<double>::infinity();
  const auto same = [](double x, double y) {
    return (std::isnan(x) && std::isnan(y)) || std::memcmp(&x, &y, sizeof x) == 0;
  };
  int differ = 0;
  for (int t = 0; t < 200000; ++t) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m.data()[i] = u(rng) * std::pow(10.0, decades(rng));
    Eigen::Matrix4d a = m * m.transpose();
    if (t % 7 == 0) a += std::pow(10.0, 4.0 * decades(rng)) * Eigen::Matrix4d::Identity();
    if (t % 11 == 0) a(3, 3) = -a(3, 3);
    if (t % 13 == 0) a(1, 1) = 0.0;
    if (t % 101 == 0) a(2, 2) = std::numeric_limits<double>::quiet_NaN();
    if (t % 103 == 0) a(1, 0) = a(0, 1) = inf;
    Eigen::Vector4d b;
    for (int i = 0; i < 4; ++i) b(i) = u(rng) * std::pow(10.0, 4.0 * decades(rng));
    if (t % 5 == 0) b(t % 4) = 0.0;
    const Eigen::Vector4d expected = a.llt().solve(b);
    const Eigen::Vector4d got = spd_solve4(a, b);
    bool equal = true;
    for (int i = 0; i < 4; ++i) equal = equal && same(got(i), expected(i));
    differ += equal ? 0 : 1;
  }
  EXPECT_EQ(differ, 0);
}

}  // namespace
}  // namespace posable::rigging
