#pragma once
// Measures of a rig's quality shared by the rig-quality tests and benchmark: which limb tips have
// a bone of their own, how many handles move when the count grows by one, and the sample models
// with their tips.

#include <rigging/rig.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "creatures.h"

namespace posable::rigging::test {

/// The joint whose weight is largest at each tip (the tip's nearest input vertex).
std::vector<int> dominant_joints(const Rig& rig, const Creature& model);

/// Tips whose dominant joint is their own: it dominates no other tip and is not a root (the
/// body's bone). One flag per tip.
std::vector<char> own_bones(const Rig& rig, const Creature& model);

/// How many of `b`'s joints are not where one of `a`'s is (positions equal to `tolerance`,
/// relative to the largest joint distance in `a`). Growing a sphere mesh by one splits one sphere
/// into two: 2 is the least possible.
int moved_joints(const Rig& a, const Rig& b, double tolerance = 1e-9);

/// The bundled T-rex and the sample meshes of tests/data/meshes, each with its limb tips where it
/// has limbs (by file name), loaded through the scene importer. Models without named tips come
/// with none.
std::vector<Creature> sample_models();

/// One model file with no named tips.
Creature load_model_file(const std::string& path);

}  // namespace posable::rigging::test
