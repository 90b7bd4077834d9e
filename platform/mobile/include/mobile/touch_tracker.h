#pragma once
// Turns a phone's finger reports into the core's touch events (posing/touch.h): each finger gets
// an id of its own from Began to Ended or Cancelled, even when the OS reuses its own key for the
// next finger (Android reuses pointer ids at once, iOS may reuse a UITouch's address), and every
// finger the core heard begin hears an end, even when the OS forgets to send one.
//
// Thread: not thread-safe; used on the thread that calls App::touch.

#include <posing/touch.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace posable::mobile {

class TouchTracker {
 public:
  /// A finger landed. `key` is the OS's name for it (Android pointer id, UITouch address). A
  /// finger still down under the same key lost its end: it is cancelled first.
  void began(std::uint64_t key, glm::vec2 position, float radius, double time,
             std::vector<posing::TouchEvent>& out);
  /// A finger moved. One that was never seen to begin (it landed before the view had the
  /// input) begins here.
  void moved(std::uint64_t key, glm::vec2 position, float radius, double time,
             std::vector<posing::TouchEvent>& out);
  /// A finger lifted; nothing for one never seen.
  void ended(std::uint64_t key, glm::vec2 position, float radius, double time,
             std::vector<posing::TouchEvent>& out);
  /// The OS took a finger away; nothing for one never seen.
  void cancelled(std::uint64_t key, double time, std::vector<posing::TouchEvent>& out);
  /// Cancels every finger down (the app goes to the background, the view goes away).
  void cancel_all(double time, std::vector<posing::TouchEvent>& out);

  [[nodiscard]] std::size_t down() const { return fingers_.size(); }

 private:
  struct Finger {
    std::uint64_t key = 0;
    std::int64_t id = 0;
    glm::vec2 position{0.0f};
    float radius = 0.0f;
  };
  Finger* find(std::uint64_t key);

  std::vector<Finger> fingers_;
  std::int64_t next_id_ = 1;
};

}  // namespace posable::mobile
