#pragma once
// How many view pixels make a millimetre on a phone's screen, so that the core can size touch
// targets in millimetres (app::FrameInput::pixels_per_mm).
//
// Thread-safe: pure functions.

#include <string_view>

namespace posable::mobile {

/// What Android says about the screen's density (android.util.DisplayMetrics).
struct AndroidDensity {
  float xdpi = 0.0f;           // DisplayMetrics.xdpi: physical pixels per inch across (0: unknown)
  float ydpi = 0.0f;           // DisplayMetrics.ydpi: down
  int density_dpi = 0;         // AConfiguration_getDensity / densityDpi: the logical density, which
                               // the person's display size setting changes
  int stable_density_dpi = 0;  // DisplayMetrics.DENSITY_DEVICE_STABLE: the factory logical
                               // density (0: unknown)
};

/// Pixels per millimetre on an Android screen. xdpi and ydpi are the physical truth and are used
/// when they are plausible (both between 100 and 1000, within 10 % of each other and within a
/// factor 1.6 of the logical density); some devices report a placeholder there, and then the
/// factory logical density stands in (Android keeps it within a bucket of the true one), else the
/// current logical density, else 160 dpi. `view_scale` is view pixels per screen pixel.
float android_pixels_per_mm(const AndroidDensity& density, float view_scale = 1.0f);

/// The physical pixels per inch of an iPhone or iPad from its model identifier (uname's machine,
/// e.g. "iPhone14,5", or SIMULATOR_MODEL_IDENTIFIER in the simulator), from Apple's published
/// specifications; 0 for identifiers not in the table.
float ios_screen_ppi(std::string_view model);

/// Pixels per millimetre of a UIKit view whose layer has `content_scale` pixels per point, on a
/// screen with `native_scale` physical pixels per point (UIScreen.nativeScale). Known models use
/// their published pixels per inch; others an estimate of points per inch by kind of device
/// (iPad 132; iPhones 163 at 2x and 153.5 from 2.6x, the Plus and 3x screens) times
/// nativeScale.
float ios_pixels_per_mm(std::string_view model, bool is_pad, float native_scale,
                        float content_scale);

}  // namespace posable::mobile
