// Handles (spheres) and the links between them (thin ribbons), as screen-facing quads. A sphere's
// quad is sized to cover its exact perspective outline; handle.frag ray-traces the sphere in it.

layout(location = 0) in vec4 a_a;  // sphere: centre, radius; link: start, half width
layout(location = 1) in vec4 a_b;  // link: end (xyz)
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_corner;

uniform int u_handle_kind;  // HANDLE_SPHERE or HANDLE_LINK (engine/render/src/shader_modes.h)
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform vec3 u_camera_up;

out vec3 v_world;
out vec4 v_color;
out vec2 v_corner;
flat out vec4 v_sphere;

void main() {
  vec3 world;
  if (u_handle_kind == HANDLE_SPHERE) {
    vec3 to_centre = a_a.xyz - u_eye;
    float d = length(to_centre);
    vec3 f = to_centre / max(d, 1e-9);
    vec3 helper = abs(dot(f, u_camera_up)) < 0.99 ? u_camera_up : vec3(1.0, 0.0, 0.0);
    vec3 u = normalize(cross(f, helper));
    vec3 v = cross(u, f);
    // The tangent cone from the eye cuts the plane through the centre in a circle of this radius;
    // 2% more keeps the outline's edge pixels inside the quad.
    float r = a_a.w;
    float s = d > 1.001 * r ? 1.02 * r * d / sqrt(d * d - r * r) : 1000.0 * r;
    world = a_a.xyz + s * (a_corner.x * u + a_corner.y * v);
  } else {
    vec3 along = mix(a_a.xyz, a_b.xyz, a_corner.y);
    vec3 axis = a_b.xyz - a_a.xyz;
    vec3 side = cross(axis, u_eye - along);
    float len = length(side);
    side = len > 0.0 ? side / len : vec3(0.0);
    world = along + a_corner.x * a_a.w * side;
  }
  v_world = world;
  v_color = a_color;
  v_corner = a_corner;
  v_sphere = a_a;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
