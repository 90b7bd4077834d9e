#include <mobile/view_geometry.h>

#include <algorithm>

namespace posable::mobile {

app::SafeArea android_safe_area(glm::ivec2 window_size, glm::ivec4 content_rect, float view_scale) {
  // content_rect: left, top, right, bottom (ARect's order).
  const auto edge = [&](int covered, int size) {
    return static_cast<float>(std::clamp(covered, 0, std::max(size, 0))) * view_scale;
  };
  if (content_rect.z <= content_rect.x || content_rect.w <= content_rect.y) return {};
  app::SafeArea safe;
  safe.left = edge(content_rect.x, window_size.x);
  safe.top = edge(content_rect.y, window_size.y);
  safe.right = edge(window_size.x - content_rect.z, window_size.x);
  safe.bottom = edge(window_size.y - content_rect.w, window_size.y);
  return safe;
}

app::SafeArea ios_safe_area(float top, float left, float bottom, float right, float content_scale) {
  const auto edge = [&](float points) { return std::max(points, 0.0f) * content_scale; };
  app::SafeArea safe;
  safe.top = edge(top);
  safe.left = edge(left);
  safe.bottom = edge(bottom);
  safe.right = edge(right);
  return safe;
}

}  // namespace posable::mobile
