// Skins rest-pose vertices and writes them out through transform feedback (tests and tools read
// GPU skinning back with it). Prefixed by skinning.glsl.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 4) in uvec4 a_joints;
layout(location = 5) in vec4 a_weights;
layout(location = 6) in uvec4 a_joints_1;
layout(location = 7) in vec4 a_weights_1;

out vec3 tf_position;
out vec3 tf_normal;

void main() {
  skin(a_position, a_normal, a_joints, a_weights, a_joints_1, a_weights_1, tf_position,
       tf_normal);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
