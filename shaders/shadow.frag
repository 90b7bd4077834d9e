// Blob strength falls smoothly from the centre to zero at the quad's inscribed circle; blending
// with MAX into the alpha channel unions overlapping blobs without double darkening.

in vec2 v_local;
in float v_strength;
layout(location = 0) out vec4 o_color;

void main() {
  float r2 = dot(v_local, v_local);
  float a = v_strength * (1.0 - smoothstep(0.0, 1.0, r2));
  o_color = vec4(0.0, 0.0, 0.0, a);
}
