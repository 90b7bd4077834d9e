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

/// Joints of `rig` whose region (the vertices where the skin gives them weight) is in more pieces
/// than the parts of `shape` it touches. Pieces are joined along triangle edges and through
/// vertices the rigging welds into one (prepare_mesh()); within a part, the pieces where the joint
/// is the largest weight at some vertex count as one, joined through the joint's bone (its own
/// territory: both faces of a thin slab, both flanks of a body). So a joint is counted when it
/// keeps a stray island: a piece, away from its own, where it is nowhere the largest. With
/// `join_own` false, pieces are joined along the surface only (a thin slab's joints count).
int split_regions(const Rig& rig, const Shape& shape, bool join_own = true);

/// The bundled T-rex and the sample meshes of tests/data/meshes, each with its limb tips where it
/// has limbs (by file name), loaded through the scene importer. Models without named tips come
/// with none.
std::vector<Creature> sample_models();

/// One model file with no named tips.
Creature load_model_file(const std::string& path);

}  // namespace posable::rigging::test
