// The user interface's colour times its texture (the font atlas, or a white texel), both in the
// sRGB the framebuffer already holds, so no conversion happens here.

in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_texture;
layout(location = 0) out vec4 o_color;

void main() { o_color = v_color * texture(u_texture, v_uv); }
