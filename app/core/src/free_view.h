#pragma once
// Where on the screen a person can see the scene past the panel. Private to posable::app.
// Thread-safe: pure functions.

#include <app/app.h>
#include <ar/frame.h>
#include <camera/camera.h>

#include <glm/glm.hpp>
#include <vector>

namespace posable::app {

/// The largest rectangle of the view inside its safe area that none of `windows` covers, as
/// (left, top, right, bottom) view pixels; windows given the same way. Each window that overlaps
/// cuts the rectangle down to its largest uncovered side. The whole safe area when nothing
/// overlaps, and that too when a window covers all of it (there is nowhere better to look).
glm::vec4 free_view_rect(glm::vec2 view, const SafeArea& safe,
                         const std::vector<glm::vec4>& windows);

/// The point of `plane` (within its extent) nearest to where `ray` meets the plane's surface
/// extended: where the ray hits it when it does, else the closest point of its edge. The plane's
/// centre when the ray runs parallel to it or meets it behind the camera.
glm::vec3 nearest_on_plane(const ar::Plane& plane, const camera::Ray& ray);

}  // namespace posable::app
