// The model: GPU skinning, then world placement. Prefixed by skinning.glsl.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_color;
layout(location = 4) in uvec4 a_joints;
layout(location = 5) in vec4 a_weights;
layout(location = 6) in uvec4 a_joints_1;
layout(location = 7) in vec4 a_weights_1;

uniform mat4 u_model;       // model to world
uniform mat3 u_normal_model;  // cofactor of u_model's 3x3
uniform mat4 u_view_proj;   // world to clip
uniform int u_shade;        // a SHADE_ constant (engine/render/src/shader_modes.h)
uniform int u_heat_joint;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out vec4 v_color;
out vec3 v_bone_color;
out float v_heat;

vec3 hsv_to_rgb(float h, float s, float v) {
  vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return v * mix(vec3(1.0), k, s);
}

// A distinct colour per bone: hues spaced by the golden ratio.
vec3 bone_color(int j) {
  return hsv_to_rgb(fract(float(j) * 0.618034 + 0.08), 0.7, 0.95);
}

void main() {
  vec3 p;
  vec3 n;
  skin(a_position, a_normal, a_joints, a_weights, a_joints_1, a_weights_1, p, n);
  vec4 world = u_model * vec4(p, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_model * n;
  v_uv = a_uv;
  v_color = a_color;
  v_bone_color = vec3(0.0);
  v_heat = 0.0;
  if (u_shade == SHADE_SEGMENTATION || u_shade == SHADE_BONE_HEAT) {
    for (int i = 0; i < 4; ++i) {
      int j = int(a_joints[i]);
      if (j < u_joint_count) {
        v_bone_color += a_weights[i] * bone_color(j);
        if (j == u_heat_joint) v_heat += a_weights[i];
      }
      j = int(a_joints_1[i]);
      if (j < u_joint_count) {
        v_bone_color += a_weights_1[i] * bone_color(j);
        if (j == u_heat_joint) v_heat += a_weights_1[i];
      }
    }
  }
  gl_Position = u_view_proj * world;
}
