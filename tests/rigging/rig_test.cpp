#include <rigging/rig.h>

#include <thread>

#include <gtest/gtest.h>

#include "shapes.h"

namespace posable::rigging {
namespace {

TEST(Rig, RigsACapsuleInItsOwnCoordinates) {
  const test::Shape s = test::capsule({10, 20, 30}, 0.5, 4.0, 8, 24);
  RiggerResult made = Rigger::create({s.positions, s.triangles});
  ASSERT_TRUE(made.ok()) << made.error;
  const Rigger& rigger = *made.rigger;
  EXPECT_EQ(rigger.min_handles(), 1);
  const RigResult r = rigger.rig(5);
  ASSERT_TRUE(r.ok()) << r.error;
  const Rig& rig = r.rig;
  ASSERT_EQ(rig.position.size(), 5u);
  EXPECT_EQ(rig.report.roots, 1);
  for (std::size_t j = 0; j < rig.position.size(); ++j) {
    EXPECT_LT(std::hypot(rig.position[j].x() - 10, rig.position[j].z() - 30), 0.05);
    EXPECT_GT(rig.radius[j], 0.3);
    EXPECT_LT(rig.parent[j], static_cast<int>(j));
  }
  ASSERT_EQ(rig.weights.size(), static_cast<std::size_t>(s.vertex_count()));
  for (std::size_t v = 0; v < rig.weights.size(); ++v) {
    const auto& w = rig.weights[v];
    float total = 0.0f;
    for (const float x : w) total += x;
    EXPECT_NEAR(total, 1.0f, 1e-6f);
    for (std::size_t k = 0; k < w.size(); ++k) {
      EXPECT_LT(rig.joints[v][k], 5);
      EXPECT_GE(w[k], 0.0f);
      if (k > 0) {
        EXPECT_GE(w[k - 1], w[k]);  // largest first
      }
      if (w[k] == 0.0f) {
        EXPECT_EQ(rig.joints[v][k], 0);
      }
    }
  }
}

TEST(Rig, ClampsTheHandleCountAndSaysSo) {
  const test::Shape s = test::uv_sphere({0, 0, 0}, 1, 6, 8);
  RiggerResult made = Rigger::create({s.positions, s.triangles});
  ASSERT_TRUE(made.ok());
  const RigResult r = made.rigger->rig(1000);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.rig.report.handles, made.rigger->max_handles());
  ASSERT_FALSE(r.rig.report.notes.empty());
  EXPECT_NE(r.rig.report.notes[0].find("asked for 1000"), std::string::npos);
}

TEST(Rig, FailsCleanlyOnBadInputAndCancels) {
  const std::vector<float> nan = {0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
  const std::vector<std::uint32_t> tri = {0, 1, 2};
  const RiggerResult bad = Rigger::create({nan, tri});
  EXPECT_FALSE(bad.ok());
  EXPECT_FALSE(bad.error.empty());

  const test::Shape s = test::uv_sphere({0, 0, 0}, 1, 40, 80);
  const RiggerResult cancelled =
      Rigger::create({s.positions, s.triangles}, [](double f) { return f < 0.3; });
  EXPECT_TRUE(cancelled.cancelled);
  EXPECT_FALSE(cancelled.ok());

  RiggerResult made = Rigger::create({s.positions, s.triangles});
  const RigResult stopped = made.rigger->rig(10, [](double f) { return f < 0.5; });
  EXPECT_TRUE(stopped.cancelled);
}

TEST(Rig, SameRigOnOneThreadAndOnSeveral) {
  // Large enough (over 2048 welded vertices) for the factorization to split its elimination
  // tree, with two parts so the bridges and the forest are exercised too.
  test::Shape s = test::bent_tube(0.2, 1.0, 40, 48);
  s.append(test::uv_sphere({0.3, 1.4, 0}, 0.25, 24, 48));
  std::vector<Rig> rigs;
  for (int threads : {1, 2, 3}) {
    RiggerOptions options;
    options.threads = threads;
    RiggerResult made = Rigger::create({s.positions, s.triangles}, {}, options);
    ASSERT_TRUE(made.ok()) << made.error;
    EXPECT_EQ(made.rigger->preparation().threads, threads);
    for (int handles : {3, 17, 40}) {
      const RigResult r = made.rigger->rig(handles);
      ASSERT_TRUE(r.ok()) << r.error;
      rigs.push_back(r.rig);
    }
  }
  ASSERT_GT(s.vertex_count(), 2048);
  for (std::size_t k = 3; k < rigs.size(); ++k) {
    const Rig& a = rigs[k % 3];
    const Rig& b = rigs[k];
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.joints, b.joints);
    EXPECT_EQ(a.weights, b.weights);  // bit for bit
    // The skin's statistics too, sums included.
    EXPECT_EQ(a.report.weights.mean_dropped, b.report.weights.mean_dropped);
    EXPECT_EQ(a.report.weights.max_dropped, b.report.weights.max_dropped);
    EXPECT_EQ(a.report.weights.vertices_with_more_than_4,
              b.report.weights.vertices_with_more_than_4);
    EXPECT_EQ(a.report.weights.vertices_over_limit, b.report.weights.vertices_over_limit);
  }
}

TEST(Rig, ReRiggingAtAnotherCountGivesTheRigOfAFreshRigger) {
  // The heat solver refactors only what a new count changes; the rig must not show it. Counts one
  // apart (a slider dragged), far apart, and back again, on one and on several threads.
  test::Shape s = test::bent_tube(0.2, 1.0, 40, 48);
  s.append(test::uv_sphere({0.3, 1.4, 0}, 0.25, 24, 48));
  ASSERT_GT(s.vertex_count(), 2048);
  for (int threads : {1, 2}) {
    RiggerOptions options;
    options.threads = threads;
    RiggerResult slider = Rigger::create({s.positions, s.triangles}, {}, options);
    ASSERT_TRUE(slider.ok()) << slider.error;
    for (int handles : {17, 18, 19, 18, 40, 3, 41, 17}) {
      const RigResult moved = slider.rigger->rig(handles);
      RiggerResult fresh = Rigger::create({s.positions, s.triangles}, {}, options);
      ASSERT_TRUE(fresh.ok()) << fresh.error;
      const RigResult once = fresh.rigger->rig(handles);
      ASSERT_TRUE(moved.ok() && once.ok());
      EXPECT_EQ(moved.rig.parent, once.rig.parent) << handles;
      EXPECT_EQ(moved.rig.joints, once.rig.joints) << handles;
      EXPECT_EQ(moved.rig.weights, once.rig.weights) << handles;  // bit for bit
    }
  }
}

TEST(Rig, ConcurrentRigsOfOneRiggerAgree) {
  const test::Shape s = test::capsule({0, 0, 0}, 0.3, 2.0, 16, 32);
  RiggerResult made = Rigger::create({s.positions, s.triangles});
  ASSERT_TRUE(made.ok()) << made.error;
  const Rigger& rigger = *made.rigger;
  const RigResult expected = rigger.rig(6);
  ASSERT_TRUE(expected.ok());
  std::vector<RigResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < results.size(); ++k) {
    threads.emplace_back([&, k] { results[k] = rigger.rig(k % 2 ? 6 : 9); });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 1; k < results.size(); k += 2) {
    ASSERT_TRUE(results[k].ok());
    EXPECT_EQ(results[k].rig.weights, expected.rig.weights);
  }
}

}  // namespace
}  // namespace posable::rigging
