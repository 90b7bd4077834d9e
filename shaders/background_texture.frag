#extension GL_OES_EGL_image_external_essl3 : require
// The camera image behind everything, from the texture the platform's camera writes on the GPU
// (ARCore's GL_TEXTURE_EXTERNAL_OES): sampled where the platform maps the view's corners.

in vec2 v_uv;
uniform samplerExternalOES u_image;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(texture(u_image, v_uv).rgb, 1.0); }
