#pragma once
// One background thread for the editing session's file work (loading models, saves, exports,
// screenshots), so that the frame loop never waits on a file.
//
// A task runs on the worker and returns a completion, which runs on the owner's thread in the
// next poll(); completions carry results back without locks in the caller. Tasks run one at a
// time in the order posted, so a file written by one task is whole before a later task refers
// to it. A coalesced task replaces a queued one of the same key that has not started: while a
// drag or a slider keeps asking for saves, only the latest state is written.
//
// Thread: construct, post, poll and wait on one thread (the owner's); tasks run on the worker.
// The destructor finishes every queued task (nothing asked for is lost) and joins; completions
// of tasks that finish then are dropped. Tasks must not throw: an exception that escapes one is
// caught and reported through error_count() and last_error().

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace posable::editor {

class IoWorker {
 public:
  using Completion = std::function<void()>;
  using Task = std::function<Completion()>;

  IoWorker();
  ~IoWorker();
  IoWorker(const IoWorker&) = delete;
  IoWorker& operator=(const IoWorker&) = delete;

  /// Queues `task` behind everything posted so far.
  void post(Task task);
  /// Queues `task`, or replaces the queued, not yet started task posted with the same `key`
  /// (keeping that task's place in the queue).
  void post_coalesced(int key, Task task);

  /// Runs the completions of finished tasks, in the order their tasks ran. Cheap.
  void poll();
  /// True when nothing is queued or running (completions may still wait for poll()).
  [[nodiscard]] bool idle() const;
  /// Blocks until idle, then polls. Not for the frame loop: for shutdown, pause and tests.
  void wait_idle();

  /// Tasks that threw; the message of the last one.
  [[nodiscard]] std::uint64_t error_count() const;
  [[nodiscard]] std::string last_error() const;

 private:
  struct Entry {
    int key = -1;  // -1: not coalesced
    Task task;
  };
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::deque<Entry> queue_;
  std::vector<Completion> completions_;
  bool running_ = false;  // a task is executing
  bool stop_ = false;
  std::uint64_t errors_ = 0;
  std::string last_error_;
  std::thread thread_;
};

}  // namespace posable::editor
