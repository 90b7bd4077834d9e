#include "shader_modes.h"

namespace posable::render::detail {

std::string shader_mode_constants() {
  struct Constant {
    const char* name;
    int value;
  };
  const Constant constants[] = {
      {"SHADE_LIT", static_cast<int>(ShaderShade::Lit)},
      {"SHADE_SEGMENTATION", static_cast<int>(ShaderShade::Segmentation)},
      {"SHADE_BONE_HEAT", static_cast<int>(ShaderShade::BoneHeat)},
      {"SHADE_DEPTH_ONLY", static_cast<int>(ShaderShade::DepthOnly)},
      {"SKIN_NONE", static_cast<int>(ShaderSkin::None)},
      {"SKIN_LINEAR", static_cast<int>(ShaderSkin::Linear)},
      {"SKIN_DUAL_QUATERNION", static_cast<int>(ShaderSkin::DualQuaternion)},
      {"HANDLE_SPHERE", static_cast<int>(ShaderHandle::Sphere)},
      {"HANDLE_LINK", static_cast<int>(ShaderHandle::Link)},
      {"CHROMA_CBCR", static_cast<int>(ShaderChroma::CbCr)},
      {"CHROMA_CRCB", static_cast<int>(ShaderChroma::CrCb)},
      {"CHROMA_PLANAR", static_cast<int>(ShaderChroma::Planar)},
  };
  std::string text;
  for (const Constant& c : constants) {
    text += std::string("const int ") + c.name + " = " + std::to_string(c.value) + ";\n";
  }
  return text;
}

}  // namespace posable::render::detail
