// Rig quality on the creatures the tests build and on the sample models: limb tips with a bone of
// their own, handles that stay put as the count grows, vertices that see a bone from inside.
// The bars below are what the rig reaches today where it falls short of every tip, so that a
// change that loses ground fails; tests/bench/rigging/rig_quality_bench prints the full tables.

#include "rig_quality.h"

#include <gtest/gtest.h>
#include <rigging/rig.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>

#include "creatures.h"

namespace posable::rigging::test {
namespace {

std::unique_ptr<Rigger> rigger_of(const Creature& c) {
  auto made = Rigger::create({c.shape.positions, c.shape.triangles});
  EXPECT_TRUE(made.ok()) << c.name << ": " << made.error;
  return std::move(made.rigger);
}

Rig rig_of(const Rigger& rigger, int handles) {
  auto r = rigger.rig(handles);
  EXPECT_TRUE(r.ok()) << r.error;
  return std::move(r.rig);
}

std::vector<Creature> models_with_tips() {
  std::vector<Creature> out = all_creatures();
  for (Creature& c : sample_models()) {
    if (!c.tips.empty()) out.push_back(std::move(c));
  }
  return out;
}

// Tips covered at N = 2 x tips where not all of them are (the target is all, and every
// model reaches it today).
const std::map<std::string, int>& short_of_all() {
  static const std::map<std::string, int> bars = {};
  return bars;
}

// Tips covered at N = tips + 1 where not all of them are: the body and one sphere per limb is the
// only rig that covers all, and these have more tips than limbs (a bump on the back, the top of
// the mantle, the stool's seat corners and rungs), which take spheres too.
const std::map<std::string, int>& short_at_one_more() {
  static const std::map<std::string, int> bars = {
      {"horned quadruped", 7},      // the snout's sphere is the root
      {"octopus", 7},               // one arm's sphere is the root
      {"robot_expressive.glb", 4},  // the head and the trunk are one sphere, the root
      {"stool.glb", 2},             // 5 handles over 13 parts: two feet share their rung's sphere
  };
  return bars;
}

TEST(RigQuality, LimbTipsHaveABoneOfTheirOwnAtTwiceTheLimbCount) {
  for (const Creature& c : models_with_tips()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const Rig rig = rig_of(*rigger, 2 * c.limbs());
    const std::vector<char> own = own_bones(rig, c);
    const auto covered = static_cast<int>(std::count(own.begin(), own.end(), 1));
    const auto bar = short_of_all().find(c.name);
    const int wanted = bar == short_of_all().end() ? c.limbs() : bar->second;
    std::string missing;
    for (std::size_t t = 0; t < own.size(); ++t) {
      if (!own[t]) missing += " " + c.tip_names[t] + ";";
    }
    EXPECT_GE(covered, wanted) << c.name << " at " << 2 * c.limbs()
                               << " handles, without:" << missing;
  }
}

TEST(RigQuality, AsManyTipsAsTheCountAllowsAtOneMoreThanTheLimbCount) {
  for (const Creature& c : models_with_tips()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const Rig rig = rig_of(*rigger, c.limbs() + 1);
    const std::vector<char> own = own_bones(rig, c);
    const auto covered = static_cast<int>(std::count(own.begin(), own.end(), 1));
    const auto bar = short_at_one_more().find(c.name);
    EXPECT_GE(covered, bar == short_at_one_more().end() ? c.limbs() : bar->second)
        << c.name << " at " << c.limbs() + 1 << " handles";
  }
}

// Counts from limbs + 1 to 40 where a model keeps fewer than all its tips' bones, and how many
// it keeps there: what the rig reaches today (the quality bench's --tips lists them). At every
// other count every tip has a bone of its own; a robot's big head, which holds no tip of its own,
// is not taken for the body.
const std::map<std::string, std::map<int, int>>& short_counts() {
  static const std::map<std::string, std::map<int, int>> bars = {
      {"horned quadruped", {{9, 7}}},
      {"octopus", {{9, 7}}},
      {"robot_expressive.glb", {{6, 4}, {14, 4}}},
      {"stool.glb", {{5, 2}}},
  };
  return bars;
}

TEST(RigQuality, EveryTipKeepsItsBoneFromOneMoreThanTheLimbsToForty) {
  for (const Creature& c : models_with_tips()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const auto exceptions = short_counts().find(c.name);
    for (int handles = c.limbs() + 1; handles <= 40; ++handles) {
      const std::vector<char> own = own_bones(rig_of(*rigger, handles), c);
      const auto covered = static_cast<int>(std::count(own.begin(), own.end(), 1));
      int wanted = c.limbs();
      if (exceptions != short_counts().end()) {
        const auto bar = exceptions->second.find(handles);
        if (bar != exceptions->second.end()) wanted = bar->second;
      }
      std::string missing;
      for (std::size_t t = 0; t < own.size(); ++t) {
        if (!own[t]) missing += " " + c.tip_names[t] + ";";
      }
      EXPECT_GE(covered, wanted) << c.name << " at " << handles << " handles, without:" << missing;
    }
  }
}

// The thesis's own bar: the sample stool at 10 handles has one handle per foot.
TEST(RigQuality, EveryFootOfTheStoolHasAHandleAtTen) {
  for (const Creature& c : sample_models()) {
    if (c.name != "stool.glb") continue;
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const std::vector<char> own = own_bones(rig_of(*rigger, 10), c);
    EXPECT_EQ(std::count(own.begin(), own.end(), 1), 4);
    return;
  }
  FAIL() << "stool.glb is not among the sample models";
}

TEST(RigQuality, GrowingTheCountByOneSplitsOneHandle) {
  std::vector<Creature> models = all_creatures();
  for (Creature& c : sample_models()) models.push_back(std::move(c));
  for (const Creature& c : models) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const int last = std::min(40, rigger->max_handles());
    Rig previous = rig_of(*rigger, 2);
    for (int n = 2; n < last; ++n) {
      Rig next = rig_of(*rigger, n + 1);
      EXPECT_LE(moved_joints(previous, next), 2) << c.name << " from " << n << " to " << n + 1;
      previous = std::move(next);
    }
  }
}

TEST(RigQuality, ClosedCreaturesSeeABoneFromInside) {
  // The bar is 1% of the vertices falling back to their nearest bone at 20 handles and
  // up; those that see none reach one along the surface, so no closed creature has any.
  for (const Creature& c : all_creatures()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const int welded = rigger->preparation().welded_vertices;
    if (rigger->preparation().parts > 1) continue;  // furniture: separate parts
    for (int n : {20, 40}) {
      const Rig rig = rig_of(*rigger, n);
      const double share = static_cast<double>(rig.report.weights.unseen_vertices) / welded;
      EXPECT_LE(share, 0.01) << c.name << " at " << n << " handles";
    }
  }
}

// The bundled T-rex's toes, jaw and claws see no joint in a straight line (a quarter of its
// vertices at 24 handles); each takes the bones its own surface leads to, none the nearest bone
// through the air.
TEST(RigQuality, WhatSeesNoBoneReachesOneAlongTheSurface) {
  for (const Creature& c : sample_models()) {
    if (c.name != "trex.glb") continue;
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    for (int n : {12, 24, 40}) {
      const WeightStats w = rig_of(*rigger, n).report.weights;
      EXPECT_GT(w.reached_vertices, 0) << n;
      EXPECT_EQ(w.unseen_vertices, 0) << n;
    }
    return;
  }
  FAIL() << "trex.glb is not among the sample models";
}

TEST(RigQuality, VerticesThatSeeOnlyABoneSegmentRigTheSameOnAnyThreadCount) {
  // The insect at 10 handles: its legs' vertices see no joint, many see a bone between two, and
  // a robot of separate overlapping parts walks its rays through them.
  std::vector<Creature> models = {insect()};
  for (Creature& c : sample_models()) {
    if (c.name == "robot_expressive.glb") models.push_back(std::move(c));
  }
  ASSERT_EQ(models.size(), 2u);
  for (const Creature& c : models) {
    std::vector<Rig> rigs;
    for (int threads : {1, 2}) {
      RiggerOptions options;
      options.threads = threads;
      auto made = Rigger::create({c.shape.positions, c.shape.triangles}, {}, options);
      ASSERT_TRUE(made.ok()) << made.error;
      rigs.push_back(rig_of(*made.rigger, 10));
    }
    const WeightStats& w = rigs[0].report.weights;
    EXPECT_GT(w.unseen_vertices + w.reached_vertices, 0) << c.name;
    EXPECT_EQ(rigs[0].joints, rigs[1].joints) << c.name;
    EXPECT_EQ(rigs[0].weights, rigs[1].weights) << c.name;  // bit for bit
  }
}

// Pieces of the set of vertices where `joint` has weight in the skin, joined along triangle edges
// (vertices at the same place count as one: the creatures' parts are welded by position).
int regions_of(const Rig& rig, const Shape& shape, int joint) {
  const int n = shape.vertex_count();
  std::vector<int> root(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) root[i] = i;
  const auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  const auto has = [&](int v) {
    for (std::size_t k = 0; k < rig.weights[v].size(); ++k) {
      if (rig.joints[v][k] == joint && rig.weights[v][k] > 0.0f) return true;
    }
    return false;
  };
  std::map<std::array<float, 3>, int> at;
  for (int i = 0; i < n; ++i) {
    if (!has(i)) continue;
    const std::array<float, 3> p = {shape.positions[3 * i], shape.positions[3 * i + 1],
                                    shape.positions[3 * i + 2]};
    const auto [it, inserted] = at.emplace(p, i);
    if (!inserted) root[find(i)] = find(it->second);
  }
  for (std::size_t t = 0; t + 2 < shape.triangles.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const auto a = static_cast<int>(shape.triangles[t + e]);
      const auto b = static_cast<int>(shape.triangles[t + (e + 1) % 3]);
      if (has(a) && has(b)) root[find(a)] = find(b);
    }
  }
  int regions = 0;
  for (int i = 0; i < n; ++i) regions += has(i) && find(i) == i ? 1 : 0;
  return regions;
}

// The skin the GPU draws is the heat solve's: the 8-influence limit drops at most 1% of the
// weight mass on average and 10% at any vertex (the heat's reach is bounded by the bone spacing
// where bones lie closer than the limb is thick), weights stay a partition of unity, and on a
// closed surface each joint's region is one piece. The bench's --influences table sweeps every N up
// to 100.
TEST(RigQuality, TheSkinKeepsTheWeightsSolved) {
  for (const Creature& c : {biped_with_tiny_arms(), octopus(), chair()}) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    for (int handles : {10, 40, 100}) {
      const Rig rig = rig_of(*rigger, handles);
      const WeightStats& w = rig.report.weights;
      EXPECT_LE(w.mean_dropped, 0.01) << c.name << " at " << handles;
      EXPECT_LE(w.max_dropped, 0.10) << c.name << " at " << handles;
      for (const auto& weights : rig.weights) {
        float total = 0.0f;
        for (const float x : weights) {
          EXPECT_GE(x, 0.0f);
          total += x;
        }
        ASSERT_NEAR(total, 1.0f, 1e-5f) << c.name;
      }
      int split = 0;
      for (int j = 0; j < static_cast<int>(rig.parent.size()); ++j) {
        split += regions_of(rig, c.shape, j) > 1 ? 1 : 0;
      }
      if (c.name != chair().name) {  // one closed surface (the chair's parts are apart)
        EXPECT_EQ(split, 0) << c.name << " at " << handles << ": joints whose region is in pieces";
      }
    }
  }
}

}  // namespace
}  // namespace posable::rigging::test
