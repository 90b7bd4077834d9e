// One soft blob per handle on the ground plane, instanced: a quad around the handle's foot point.

layout(location = 0) in vec4 i_blob;  // foot point on the plane (xyz), radius (w)
layout(location = 1) in float i_strength;

uniform vec3 u_plane_u;  // unit tangents of the plane
uniform vec3 u_plane_v;
uniform vec3 u_plane_normal;
uniform mat4 u_view_proj;

out vec2 v_local;
out float v_strength;

void main() {
  int i = gl_VertexID;
  vec2 corner = vec2((i == 1 || i == 3) ? 1.0 : -1.0, (i >= 2) ? 1.0 : -1.0);
  // A hair above the plane so a real plane drawn at the same place does not fight it.
  vec3 world = i_blob.xyz + i_blob.w * (corner.x * u_plane_u + corner.y * u_plane_v) +
               1e-4 * i_blob.w * u_plane_normal;
  v_local = corner;
  v_strength = i_strength;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
