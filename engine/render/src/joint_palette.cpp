#include "joint_palette.h"

#include <scene/skinning.h>

#include <algorithm>
#include <cstring>

namespace posable::render::detail {

void JointPalette::init(const Gl& gl) {
  gl_ = &gl;
  texture_ = GlTexture(gl);
}

void JointPalette::resize(int joints) {
  const Gl& gl = *gl_;
  capacity_ = std::max(joints, 1);
  staging_.assign(static_cast<std::size_t>(capacity_) * texels_per_joint * 4, 0.0f);
  gl.BindTexture(GL_TEXTURE_2D, texture_.id());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, texels_per_joint, capacity_, 0, GL_RGBA, GL_FLOAT,
                staging_.data());
}

void JointPalette::write(const std::vector<glm::mat4>& palette) {
  for (std::size_t j = 0; j < palette.size(); ++j) {
    const glm::mat4& m = palette[j];
    float* texel = staging_.data() + j * texels_per_joint * 4;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) texel[r * 4 + c] = m[c][r];
    }
    const scene::DualQuaternion q = scene::to_dual_quaternion(m);
    const float dq[8] = {q.real.x, q.real.y, q.real.z, q.real.w,
                         q.dual.x, q.dual.y, q.dual.z, q.dual.w};
    std::memcpy(texel + 12, dq, sizeof(dq));
  }
  const Gl& gl = *gl_;
  gl.BindTexture(GL_TEXTURE_2D, texture_.id());
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, texels_per_joint,
                   std::max(static_cast<int>(palette.size()), 1), GL_RGBA, GL_FLOAT,
                   staging_.data());
}

void JointPalette::bind(Program& program, int texture_unit, int joint_count) const {
  const Gl& gl = *gl_;
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + texture_unit));
  gl.BindTexture(GL_TEXTURE_2D, texture_.id());
  gl.Uniform1i(program["u_palette"], texture_unit);
  gl.Uniform1i(program["u_joint_count"], joint_count);
}

}  // namespace posable::render::detail
