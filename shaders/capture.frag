// Never runs (rasterizer discard); GLSL ES needs a fragment stage to link.
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(0.0); }
