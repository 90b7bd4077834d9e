// Spheres are ray-traced inside their quads (exact outline and depth at any size); links are
// shaded across their width. Both are lit from the eye so their shape reads in any pose.

in vec3 v_world;
in vec4 v_color;
in vec2 v_corner;
flat in vec4 v_sphere;

uniform int u_handle_kind;  // HANDLE_SPHERE or HANDLE_LINK (engine/render/src/shader_modes.h)
uniform vec3 u_eye;
uniform mat4 u_view_proj;

layout(location = 0) out vec4 o_color;

void main() {
  if (u_handle_kind == HANDLE_LINK) {
    o_color = vec4(v_color.rgb * (1.0 - 0.45 * v_corner.x * v_corner.x), v_color.a);
    gl_FragDepth = gl_FragCoord.z;
    return;
  }
  vec3 dir = normalize(v_world - u_eye);
  vec3 oc = u_eye - v_sphere.xyz;
  float b = dot(oc, dir);
  float h = b * b - (dot(oc, oc) - v_sphere.w * v_sphere.w);
  if (h < 0.0) discard;
  float t = -b - sqrt(h);
  vec3 hit = u_eye + t * dir;
  vec3 n = (hit - v_sphere.xyz) / v_sphere.w;
  float facing = max(dot(n, -dir), 0.0);
  o_color = vec4(v_color.rgb * (0.35 + 0.65 * facing), v_color.a);
  vec4 clip = u_view_proj * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
