// Rig quality on the creatures the tests build and on the sample models: limb tips with a bone of
// their own, handles that stay put as the count grows, vertices that see a bone from inside.
// The bars below are what the rig reaches today where it falls short of every tip, so that a
// change that loses ground fails; tests/bench/rigging/rig_quality_bench prints the full tables.

#include "rig_quality.h"

#include <gtest/gtest.h>
#include <rigging/rig.h>

#include <algorithm>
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

// Tips covered at N = 2 x tips where not all of them are (the target is all).
const std::map<std::string, int>& short_of_all() {
  static const std::map<std::string, int> bars = {
      {"horned quadruped", 6},      // both horns share the head's bone
      {"robot_expressive.glb", 4},  // the head shares the body's root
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
  // up; the insect's thin bent legs still miss it at 20.
  for (const Creature& c : all_creatures()) {
    const auto rigger = rigger_of(c);
    ASSERT_TRUE(rigger);
    const int welded = rigger->preparation().welded_vertices;
    if (rigger->preparation().parts > 1) continue;  // furniture: separate parts
    for (int n : {20, 40}) {
      const Rig rig = rig_of(*rigger, n);
      const double share = static_cast<double>(rig.report.weights.unseen_vertices) / welded;
      const double bar = c.name == "insect" && n == 20 ? 0.025 : 0.01;
      EXPECT_LE(share, bar) << c.name << " at " << n << " handles";
    }
  }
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
    EXPECT_GT(rigs[0].report.weights.unseen_vertices, 0) << c.name;
    EXPECT_EQ(rigs[0].joints, rigs[1].joints) << c.name;
    EXPECT_EQ(rigs[0].weights, rigs[1].weights) << c.name;  // bit for bit
  }
}

}  // namespace
}  // namespace posable::rigging::test
