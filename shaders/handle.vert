// Handles (spheres) and the links between them (thin cylinders), instanced. The unit sphere has
// radius 1 about the origin; the unit cylinder has radius 1 around +Y from y = 0 to y = 1.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_a;  // sphere: centre, radius; link: start, radius
layout(location = 3) in vec4 i_b;  // link: end (xyz)
layout(location = 4) in vec4 i_color;

uniform int u_link;
uniform mat4 u_view_proj;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;

void main() {
  vec3 world;
  vec3 normal;
  if (u_link == 0) {
    world = i_a.xyz + i_a.w * a_position;
    normal = a_normal;
  } else {
    vec3 axis = i_b.xyz - i_a.xyz;
    vec3 d = normalize(axis);
    vec3 helper = abs(d.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 u = normalize(cross(helper, d));
    vec3 v = cross(d, u);
    world = i_a.xyz + axis * a_position.y + i_a.w * (u * a_position.x + v * a_position.z);
    normal = u * a_normal.x + v * a_normal.z;
  }
  v_world = world;
  v_normal = normal;
  v_color = i_color;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
