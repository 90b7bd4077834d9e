#pragma once
// The integer modes the shaders switch on, named once here. The renderer writes them as GLSL
// constants (SHADE_LIT, SKIN_LINEAR, ...) into the prologue it prepends to every shader, so a
// shader compares u_shade with SHADE_DEPTH_ONLY rather than with a number that only a comment ties
// to this file. Private to posable::render.

#include <string>

namespace posable::render::detail {

/// mesh.vert / mesh.frag: u_shade.
enum class ShaderShade : int { Lit = 0, Segmentation = 1, BoneHeat = 2, DepthOnly = 3 };

/// skinning.glsl: u_skin_mode.
enum class ShaderSkin : int { None = 0, Linear = 1, DualQuaternion = 2 };

/// handle.vert / handle.frag: u_handle_kind.
enum class ShaderHandle : int { Sphere = 0, Link = 1 };

/// background_yuv.frag: u_chroma, how Cb and Cr are laid out.
enum class ShaderChroma : int { CbCr = 0, CrCb = 1, Planar = 2 };

/// GLSL declarations of every mode above ("const int SHADE_LIT = 0;" and so on), one per line.
std::string shader_mode_constants();

}  // namespace posable::render::detail
