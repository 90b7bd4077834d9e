// The camera image behind everything, from its YCbCr planes as the camera gave them: Y from one
// texture, Cb and Cr from one two-channel texture (in either order) or from two.

in vec2 v_uv;
uniform sampler2D u_y;
uniform sampler2D u_chroma_a;  // CbCr or CrCb, or Cb alone
uniform sampler2D u_chroma_b;  // Cr alone (CHROMA_PLANAR)
uniform int u_chroma;          // a CHROMA_ constant
uniform int u_full_range;
uniform int u_bt709;
layout(location = 0) out vec4 o_color;

void main() {
  float y = texture(u_y, v_uv).r;
  vec2 c;
  if (u_chroma == CHROMA_CBCR) {
    c = texture(u_chroma_a, v_uv).rg;
  } else if (u_chroma == CHROMA_CRCB) {
    c = texture(u_chroma_a, v_uv).gr;
  } else {
    c = vec2(texture(u_chroma_a, v_uv).r, texture(u_chroma_b, v_uv).r);
  }
  if (u_full_range != 0) {
    c -= vec2(128.0 / 255.0);
  } else {
    y = (y * 255.0 - 16.0) / 219.0;
    c = (c * 255.0 - vec2(128.0)) / 224.0;
  }
  // R = Y + a Cr, G = Y - b Cb - d Cr, B = Y + e Cb, with the matrix's coefficients.
  vec3 rgb = u_bt709 != 0
                 ? vec3(y + 1.5748 * c.y, y - 0.1873 * c.x - 0.4681 * c.y, y + 1.8556 * c.x)
                 : vec3(y + 1.402 * c.y, y - 0.344136 * c.x - 0.714136 * c.y, y + 1.772 * c.x);
  o_color = vec4(clamp(rgb, 0.0, 1.0), 1.0);
}
