#pragma once
// The view's edges that system bars, notches and rounded corners cover, as the core wants them
// each frame (app::FrameInput::safe_area). The camera image's turn (FrameInput::display_rotation)
// comes from the bridges: ArcoreSource::display_rotation() on Android, ar::arkit_image_rotation
// of the interface orientation on iOS; 0 while there is no camera (the still backdrop is drawn
// upright for the view).
//
// Thread-safe: pure functions.

#include <app/host.h>

#include <glm/glm.hpp>

namespace posable::mobile {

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
