#pragma once
// Rest frames that make a skeleton look like one in tools that draw bones along a joint's +Y
// (Blender, Maya, three.js helpers): each joint keeps its rest position and turns its +Y towards
// its children. Posable's own joints rest with no rotation (a pose is relative to that); the
// export writes these frames, and its inverse bind matrices absorb them, so the skin deforms the
// same. Thread-safe: pure functions over plain data.

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <scene/model.h>

namespace posable::scene {

/// One model-space rotation per joint taking +Y onto the joint's bone direction: towards its
/// child, or the mean of its children's rest positions; a leaf carries on from its parent;
/// a lone root (or a joint whose children sit on it) points up. The turn is the shortest one from
/// +Y, so equal skeletons get equal frames.
std::vector<glm::quat> bone_orientations(const Skeleton& skeleton);

}  // namespace posable::scene
