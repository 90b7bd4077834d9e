#pragma once
// The joint palette on the GPU: an RGBA32F texture with one row per joint and 5 texels per row
// (the 3 rows of the 3x4 skinning matrix, the rotation quaternion, the dual part), the layout
// skinning.glsl reads. The mesh and capture passes skin from it. Private to posable::render; GL
// thread only.

#include <glm/glm.hpp>
#include <vector>

#include "gl_object.h"
#include "program.h"

namespace posable::render::detail {

class JointPalette {
 public:
  static constexpr int texels_per_joint = 5;

  void init(const Gl& gl);

  /// Makes room for `joints` rows (at least one), all zero.
  void resize(int joints);

  /// Writes one matrix per joint (palette.size() <= the size given to resize()).
  void write(const std::vector<glm::mat4>& palette);

  /// Binds the texture to `texture_unit` and sets the program's u_palette and u_joint_count.
  void bind(Program& program, int texture_unit, int joint_count) const;

 private:
  const Gl* gl_ = nullptr;
  GlTexture texture_;
  int capacity_ = 0;
  std::vector<float> staging_;
};

}  // namespace posable::render::detail
