// Handles are lit from the eye so their shape reads in any pose.

in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
uniform vec3 u_eye;
layout(location = 0) out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  float facing = abs(dot(n, to_eye));
  o_color = vec4(v_color.rgb * (0.35 + 0.65 * facing), v_color.a);
}
