// A full-view quad drawn as a 4-vertex triangle strip; each corner carries the texture
// coordinate that the aspect-fill crop and rotation give it.

uniform vec2 u_corner_uv[4];  // bottom left, bottom right, top left, top right of the view

out vec2 v_uv;

void main() {
  int i = gl_VertexID;
  vec2 ndc = vec2((i == 1 || i == 3) ? 1.0 : -1.0, (i >= 2) ? 1.0 : -1.0);
  v_uv = u_corner_uv[i];
  gl_Position = vec4(ndc, 0.0, 1.0);
}
