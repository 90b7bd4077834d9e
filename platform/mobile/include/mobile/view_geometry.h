#pragma once
// The view's geometry on a phone as the core wants it each frame (app::FrameInput): how the
// camera image is turned to stand upright, and the edges that system bars, notches and rounded
// corners cover.
//
// Thread-safe: pure functions.

#include <app/host.h>

#include <glm/glm.hpp>

namespace posable::mobile {

/// android.view.Surface's ROTATION_0..ROTATION_270 (Display.getRotation(), 0..3) in degrees: how
/// far the screen's content is turned counter-clockwise from the device's natural orientation.
int android_surface_rotation_degrees(int surface_rotation);

/// The clockwise turn (0, 90, 180, 270) that stands a back camera's image upright on Android, for
/// a sensor mounted `sensor_orientation` degrees (CameraCharacteristics.SENSOR_ORIENTATION,
/// nearly always 90 on phones) and the display's ROTATION_* value. ARCore's own answer
/// (ArcoreSource::display_rotation) replaces this once its first frame is in; before that, this
/// keeps the first frames the right way up. Equals ar::arkit_image_rotation for the same
/// physical orientation.
int android_image_rotation(int sensor_orientation, int surface_rotation);

/// The safe area from NativeActivity's content rectangle (android_app::contentRect: the part of
/// the window that system bars and cutouts leave, window pixels) and the window's size; edges
/// outside the window or inverted rectangles count as uncovered. `view_scale`: view pixels per
/// window pixel.
app::SafeArea android_safe_area(glm::ivec2 window_size, glm::ivec4 content_rect,
                                float view_scale = 1.0f);

/// The safe area from UIView.safeAreaInsets (top, left, bottom, right in points, as UIEdgeInsets
/// orders them) and the view's contentScaleFactor.
app::SafeArea ios_safe_area(float top, float left, float bottom, float right, float content_scale);

}  // namespace posable::mobile
