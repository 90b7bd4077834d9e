// Resolves the shadow mask: with blending (ZERO, ONE_MINUS_DST_ALPHA) the colour already in the
// view is scaled by one minus the shadow strength stored in its alpha.

layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(0.0, 0.0, 0.0, 1.0); }
