// Shared skinning chunk, prepended to mesh.vert and capture.vert. It evaluates exactly the
// formulas of scene::skin_mesh (engine/scene/src/skinning.cpp).
//
// The palette texture is RGBA32F, 5 texels per joint on row `joint`: texels 0-2 are the rows of
// the 3x4 skinning matrix, texel 3 the rotation quaternion (x, y, z, w), texel 4 the dual part.
// Influences with zero weight are skipped (no fetches), as in the CPU reference. A vertex has 8
// influences in two sets of 4 (glTF's JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1); a mesh with only
// the first set has zero weights in the second.

uniform highp sampler2D u_palette;
uniform int u_skin_mode;  // a SKIN_ constant (engine/render/src/shader_modes.h, in the prologue)
uniform int u_joint_count;

vec3 dq_apply(vec4 r, vec4 d, vec3 p) {
  vec3 rotated = p + 2.0 * cross(r.xyz, cross(r.xyz, p) + r.w * p);
  return rotated + 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz));
}

// One set of 4 influences added to the blended matrix rows.
void add_linear(uvec4 joints, vec4 weights, inout vec4 r0, inout vec4 r1, inout vec4 r2) {
  for (int i = 0; i < 4; ++i) {
    int j = int(joints[i]);
    if (j >= u_joint_count || weights[i] == 0.0) continue;
    r0 += weights[i] * texelFetch(u_palette, ivec2(0, j), 0);
    r1 += weights[i] * texelFetch(u_palette, ivec2(1, j), 0);
    r2 += weights[i] * texelFetch(u_palette, ivec2(2, j), 0);
  }
}

// One set of 4 influences added to the blended dual quaternion, each sign flipped to the
// hemisphere of the first influence with a nonzero weight.
void add_dual(uvec4 joints, vec4 weights, inout vec4 real, inout vec4 dual, inout vec4 first,
              inout bool have_first) {
  for (int i = 0; i < 4; ++i) {
    int j = int(joints[i]);
    if (j >= u_joint_count || weights[i] == 0.0) continue;
    vec4 qr = texelFetch(u_palette, ivec2(3, j), 0);
    vec4 qd = texelFetch(u_palette, ivec2(4, j), 0);
    if (!have_first) {
      first = qr;
      have_first = true;
    }
    float w = dot(first, qr) < 0.0 ? -weights[i] : weights[i];
    real += w * qr;
    dual += w * qd;
  }
}

void skin(vec3 p, vec3 n, uvec4 joints0, vec4 weights0, uvec4 joints1, vec4 weights1,
          out vec3 skinned_p, out vec3 skinned_n) {
  skinned_p = p;
  skinned_n = n;
  if (u_skin_mode == SKIN_LINEAR) {
    vec4 r0 = vec4(0.0);
    vec4 r1 = vec4(0.0);
    vec4 r2 = vec4(0.0);
    add_linear(joints0, weights0, r0, r1, r2);
    add_linear(joints1, weights1, r0, r1, r2);
    vec4 hp = vec4(p, 1.0);
    skinned_p = vec3(dot(r0, hp), dot(r1, hp), dot(r2, hp));
    vec3 c0 = vec3(r0.x, r1.x, r2.x);
    vec3 c1 = vec3(r0.y, r1.y, r2.y);
    vec3 c2 = vec3(r0.z, r1.z, r2.z);
    vec3 tn = cross(c1, c2) * n.x + cross(c2, c0) * n.y + cross(c0, c1) * n.z;
    float len = length(tn);
    skinned_n = len > 0.0 ? tn / len : tn;
  } else if (u_skin_mode == SKIN_DUAL_QUATERNION) {
    vec4 real = vec4(0.0);
    vec4 dual = vec4(0.0);
    vec4 first = vec4(0.0, 0.0, 0.0, 1.0);
    bool have_first = false;
    add_dual(joints0, weights0, real, dual, first, have_first);
    add_dual(joints1, weights1, real, dual, first, have_first);
    float len = length(real);
    if (have_first && len > 0.0) {
      real /= len;
      dual /= len;
      skinned_p = dq_apply(real, dual, p);
      vec3 tn = n + 2.0 * cross(real.xyz, cross(real.xyz, n) + real.w * n);
      float nlen = length(tn);
      skinned_n = nlen > 0.0 ? tn / nlen : tn;
    }
  }
}
