// Rig quality on the creatures the tests build and on the sample models: limb tips with a bone of
// their own, handles that stay put as the count grows, vertices that see a bone from inside, a
// skin that keeps the weights solved with no stray islands.
// The bars below are what the rig reaches today where it falls short of every tip, so that a
// change that loses ground fails; tests/bench/rigging/rig_quality_bench prints the full tables.

#include "rig_quality.h"

#include <gtest/gtest.h>
#include <rigging/prepare.h>
#include <rigging/rig.h>
#include <rigging/skin.h>
#include <rigging/sphere_mesh.h>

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
// only rig that covers all, and every model reaches it today (the fox did not while the bump on
// its back was taken for a tip: every sphere then held one at 9 handles).
const std::map<std::string, int>& short_at_one_more() {
  static const std::map<std::string, int> bars = {};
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
// it keeps there: none today (the quality bench's --tips lists them). A robot's big head, which
// holds no tip of its own, is not taken for the body.
const std::map<std::string, std::map<int, int>>& short_counts() {
  static const std::map<std::string, std::map<int, int>> bars = {};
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

// A limb's end is long for its width; a bump on a broad back is not. The fox has 8 limbs (4 feet,
// 2 ears, the tail and the head) and a bump on its back that stands out from the middle of the
// body by as much as the crown of its head, but by only 0.39 of the width of the back beneath it.
TEST(RigQuality, ABumpOnABroadBackIsNoTip) {
  for (const Creature& c : sample_models()) {
    if (c.name != "fox.glb") continue;
    const PrepareResult prepared = prepare_mesh(c.shape.positions, c.shape.triangles);
    ASSERT_TRUE(prepared.ok()) << prepared.error;
    const PreparedMesh& mesh = prepared.mesh;
    const Eigen::Vector3d bump(0.0, 61.3, -37.7);  // the top of the back, in the model's units
    const auto near_bump = [&](const CollapseHistory& h) {
      return std::count_if(h.tips.begin(), h.tips.end(), [&](int v) {
        return (mesh.to_input(mesh.positions.row(v).transpose()) - bump).norm() < 2.0;
      });
    };
    const CollapseHistory history = build_collapse_history(mesh);
    EXPECT_EQ(history.tips.size(), 8u);
    EXPECT_EQ(near_bump(history), 0);
    SphereMeshOptions by_prominence;
    by_prominence.tip_length = 0.0;
    const CollapseHistory all = build_collapse_history(mesh, by_prominence);
    EXPECT_EQ(all.tips.size(), 9u);
    EXPECT_EQ(near_bump(all), 1);
    return;
  }
  FAIL() << "fox.glb is not among the sample models";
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

// The bars of the skin at one rig: the 8-influence limit drops at most 1% of the weight mass on
// average and 10% at any vertex (the heat's reach is bounded by the bone spacing where bones lie
// closer than the limb is thick), weights stay a partition of unity (to 1e-5) and non-negative,
// the cut of stray islands takes at most 2% on average (0.9% at most today, the T-rex), and no
// joint keeps a stray island (split_regions: in each part, the pieces of its region where it is
// nowhere the largest weight, apart from its own).
void expect_the_weights_solved(const Creature& c, const Rig& rig, int handles) {
  const WeightStats& w = rig.report.weights;
  EXPECT_LE(w.mean_dropped, 0.01) << c.name << " at " << handles;
  EXPECT_LE(w.max_dropped, 0.10) << c.name << " at " << handles;
  EXPECT_LE(w.mean_cut_as_islands, 0.02) << c.name << " at " << handles;
  for (const auto& weights : rig.weights) {
    float total = 0.0f;
    for (const float x : weights) {
      ASSERT_GE(x, 0.0f) << c.name << " at " << handles;
      total += x;
    }
    ASSERT_NEAR(total, 1.0f, 1e-5f) << c.name << " at " << handles;
  }
  EXPECT_EQ(split_regions(rig, c.shape), 0)
      << c.name << " at " << handles << ": joints with a stray island";
}

// Every 7th count from 2 to 100, the bench's counts, and those where stray islands were once
// kept most (the horned quadruped at 18, the octopus at 23, the T-rex at 43, the milk truck at
// 89); the bench's --regions table takes every count.
std::vector<int> skin_counts() {
  std::vector<int> counts = {10, 18, 20, 40, 43, 60, 89};
  for (int n = 2; n <= 100; n += 7) counts.push_back(n);
  std::sort(counts.begin(), counts.end());
  return counts;
}

TEST(RigQuality, TheSkinKeepsTheWeightsSolvedOnTheCreatures) {
  for (const Creature& c : all_creatures()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    for (int handles : skin_counts()) {
      if (handles > rigger->max_handles()) break;
      expect_the_weights_solved(c, rig_of(*rigger, handles), handles);
    }
  }
}

TEST(RigQuality, TheSkinKeepsTheWeightsSolvedOnTheSampleModels) {
  for (const Creature& c : sample_models()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    for (int handles : skin_counts()) {
      if (handles > rigger->max_handles()) break;
      expect_the_weights_solved(c, rig_of(*rigger, handles), handles);
    }
  }
}

// A strip of ten columns of two vertices with weights set by hand: joint 0 owns columns 0-1 and
// 4-5 (two pieces, as both faces of a slab: both stay), joint 1 owns 2-3 and 6-7, joint 2 owns
// 8-9 and reaches back over 4-7, but also holds a fifth of columns 0-1, apart, where it is nowhere
// the largest: that island is cut and what it held goes to joint 0.
TEST(RigQuality, TheSkinCutsStrayIslandsAndKeepsEveryPieceAJointOwns) {
  constexpr int columns = 10;
  Eigen::MatrixX3i triangles(2 * (columns - 1), 3);
  for (int i = 0; i + 1 < columns; ++i) {
    triangles.row(2 * i) << i, i + 1, i + columns;
    triangles.row(2 * i + 1) << i + 1, i + 1 + columns, i + columns;
  }
  const auto weights_at = [](int column) -> std::array<float, 3> {
    if (column < 2) return {0.8f, 0.0f, 0.2f};
    if (column < 4) return {0.0f, 1.0f, 0.0f};
    if (column < 6) return {0.8f, 0.0f, 0.2f};
    if (column < 8) return {0.0f, 0.7f, 0.3f};
    return {0.0f, 0.0f, 1.0f};
  };
  WeightMatrix weights(2 * columns, 3);
  for (int v = 0; v < 2 * columns; ++v) {
    const std::array<float, 3> w = weights_at(v % columns);
    for (int j = 0; j < 3; ++j) weights(v, j) = w[static_cast<std::size_t>(j)];
  }
  std::vector<int> part_of(2 * columns, 0), welded_of(2 * columns);
  for (int v = 0; v < 2 * columns; ++v) welded_of[static_cast<std::size_t>(v)] = v;
  WeightStats stats;
  const Skin skin = limited_skin(weights, triangles, part_of, welded_of, stats);
  const auto weight = [&](int v, int joint) {
    for (int k = 0; k < max_influences; ++k) {
      if (skin.joints[v][k] == joint && skin.weights[v][k] > 0.0f) return skin.weights[v][k];
    }
    return 0.0f;
  };
  for (int v = 0; v < 2 * columns; ++v) {
    const int column = v % columns;
    const std::array<float, 3> solved = weights_at(column);
    const std::array<float, 3> expected =
        column < 2 ? std::array<float, 3>{1.0f, 0.0f, 0.0f} : solved;
    for (int j = 0; j < 3; ++j) {
      EXPECT_FLOAT_EQ(weight(v, j), expected[static_cast<std::size_t>(j)])
          << "vertex " << v << ", joint " << j;
    }
  }
  EXPECT_DOUBLE_EQ(stats.max_dropped, 0.0);  // three joints fit the limit
  EXPECT_NEAR(stats.max_cut_as_islands, 0.2, 1e-6);
  EXPECT_NEAR(stats.mean_cut_as_islands, 0.2 * 4 / 20, 1e-6);
}

}  // namespace
}  // namespace posable::rigging::test
