#include <mobile/screen_density.h>

#include <algorithm>
#include <cmath>

namespace posable::mobile {
namespace {

constexpr float mm_per_inch = 25.4f;

bool plausible_dpi(float dpi) { return dpi >= 100.0f && dpi <= 1000.0f; }

struct ModelPpi {
  std::string_view model;
  float ppi;
};

// Apple's published pixels per inch of every iPhone that runs ARKit (A9 and later), by model
// identifier.
constexpr ModelPpi iphones[] = {
    {"iPhone8,1", 326},  {"iPhone8,2", 401},  {"iPhone8,4", 326},  {"iPhone9,1", 326},
    {"iPhone9,3", 326},  {"iPhone9,2", 401},  {"iPhone9,4", 401},  {"iPhone10,1", 326},
    {"iPhone10,4", 326}, {"iPhone10,2", 401}, {"iPhone10,5", 401}, {"iPhone10,3", 458},
    {"iPhone10,6", 458}, {"iPhone11,2", 458}, {"iPhone11,4", 458}, {"iPhone11,6", 458},
    {"iPhone11,8", 326}, {"iPhone12,1", 326}, {"iPhone12,3", 458}, {"iPhone12,5", 458},
    {"iPhone12,8", 326}, {"iPhone13,1", 476}, {"iPhone13,2", 460}, {"iPhone13,3", 460},
    {"iPhone13,4", 458}, {"iPhone14,4", 476}, {"iPhone14,5", 460}, {"iPhone14,2", 460},
    {"iPhone14,3", 458}, {"iPhone14,6", 326}, {"iPhone14,7", 460}, {"iPhone14,8", 458},
    {"iPhone15,2", 460}, {"iPhone15,3", 460}, {"iPhone15,4", 460}, {"iPhone15,5", 460},
    {"iPhone16,1", 460}, {"iPhone16,2", 460}, {"iPhone17,1", 460}, {"iPhone17,2", 460},
    {"iPhone17,3", 460}, {"iPhone17,4", 460}, {"iPhone17,5", 460},
};

// Every iPad that runs ARKit has 264 pixels per inch but the minis, which have 326.
constexpr std::string_view ipad_minis[] = {"iPad5,1",  "iPad5,2",  "iPad11,1", "iPad11,2",
                                           "iPad14,1", "iPad14,2", "iPad16,1", "iPad16,2"};

}  // namespace

float android_pixels_per_mm(const AndroidDensity& density, float view_scale) {
  const int logical =
      density.stable_density_dpi > 0 ? density.stable_density_dpi : density.density_dpi;
  float dpi = logical > 0 ? static_cast<float>(logical) : 160.0f;
  if (plausible_dpi(density.xdpi) && plausible_dpi(density.ydpi)) {
    const float mean = 0.5f * (density.xdpi + density.ydpi);
    const bool square = std::abs(density.xdpi - density.ydpi) <= 0.1f * mean;
    const bool near_logical = logical <= 0 || (mean <= 1.6f * static_cast<float>(logical) &&
                                               1.6f * mean >= static_cast<float>(logical));
    if (square && near_logical) dpi = mean;
  }
  return dpi / mm_per_inch * view_scale;
}

float ios_screen_ppi(std::string_view model) {
  for (const ModelPpi& m : iphones) {
    if (m.model == model) return m.ppi;
  }
  if (model.substr(0, 4) == "iPad") {
    const bool mini =
        std::find(std::begin(ipad_minis), std::end(ipad_minis), model) != std::end(ipad_minis);
    return mini ? 326.0f : 264.0f;
  }
  return 0.0f;
}

float ios_pixels_per_mm(std::string_view model, bool is_pad, float native_scale,
                        float content_scale) {
  if (native_scale <= 0.0f) native_scale = 1.0f;
  float points_per_inch = 0.0f;
  if (const float ppi = ios_screen_ppi(model); ppi > 0.0f) {
    points_per_inch = ppi / native_scale;
  } else if (is_pad) {
    points_per_inch = 132.0f;
  } else {
    points_per_inch = native_scale < 2.5f ? 163.0f : 153.5f;
  }
  return points_per_inch * content_scale / mm_per_inch;
}

}  // namespace posable::mobile
