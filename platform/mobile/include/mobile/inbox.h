#pragma once
// Messages from the OS's own threads to the GL thread: on Android the activity's Java callbacks
// (a permission answered, a document picked) run on the UI thread, while the native glue and the
// app core live on the glue's thread, which takes them out once per turn of its loop.
//
// Thread-safe: post() from any thread, take() from one.

#include <mutex>
#include <utility>
#include <vector>

namespace posable::mobile {

template <class Message>
class Inbox {
 public:
  void post(Message message) {
    const std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back(std::move(message));
  }
  /// Every message posted so far, oldest first; the inbox is empty after.
  std::vector<Message> take() {
    std::vector<Message> out;
    const std::lock_guard<std::mutex> lock(mutex_);
    out.swap(messages_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<Message> messages_;
};

}  // namespace posable::mobile
