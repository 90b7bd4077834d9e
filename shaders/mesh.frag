// The model's colour: base colour x texture x vertex colour, Lambert plus ambient from the
// frame's light estimate; or a weight view (bone segmentation colours, one bone's heat map).

in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_color;
in vec3 v_bone_color;
in float v_heat;

uniform int u_shade;  // a SHADE_ constant (engine/render/src/shader_modes.h, in the prologue)
uniform vec4 u_base_color;
uniform int u_has_texture;
uniform sampler2D u_base_texture;
uniform float u_alpha_cutoff;  // negative: no alpha test
uniform vec3 u_light_dir;      // unit, world, towards the light
uniform vec3 u_light_color;    // colour x intensity
uniform float u_ambient;       // share of the light that is ambient
uniform float u_opacity;
uniform float u_lighten;  // pose mode: share of the way to white, so dark models stay readable

layout(location = 0) out vec4 o_color;

// Blue (no influence) through cyan, green and yellow to red (full influence).
vec3 heat_ramp(float t) {
  t = clamp(t, 0.0, 1.0);
  return clamp(vec3(1.5) - abs(vec3(4.0 * t) - vec3(3.0, 2.0, 1.0)), 0.0, 1.0);
}

// glTF colour textures are sRGB-encoded while factors and vertex colours are linear; lighting
// works in linear light and the result is encoded for the (non-sRGB) framebuffer.
vec3 srgb_to_linear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 linear_to_srgb(vec3 c) { return pow(c, vec3(1.0 / 2.2)); }

void main() {
  vec4 albedo = u_base_color * v_color;
  if (u_has_texture != 0) {
    vec4 texel = texture(u_base_texture, v_uv);
    albedo *= vec4(srgb_to_linear(texel.rgb), texel.a);
  }
  // Alpha-masked holes stay holes in the depth pre-pass too.
  if (u_alpha_cutoff >= 0.0 && albedo.a < u_alpha_cutoff) discard;
  if (u_shade == SHADE_DEPTH_ONLY) {
    o_color = vec4(0.0);
    return;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, u_light_dir), 0.0);
  vec3 rgb;
  if (u_shade == SHADE_SEGMENTATION) {
    rgb = v_bone_color * (0.55 + 0.45 * diffuse);
  } else if (u_shade == SHADE_BONE_HEAT) {
    rgb = heat_ramp(v_heat) * (0.55 + 0.45 * diffuse);
  } else {
    rgb = linear_to_srgb(albedo.rgb * u_light_color * (u_ambient + (1.0 - u_ambient) * diffuse));
  }
  rgb = mix(rgb, vec3(1.0), u_lighten);
  o_color = vec4(clamp(rgb, 0.0, 1.0), albedo.a * u_opacity);
}
