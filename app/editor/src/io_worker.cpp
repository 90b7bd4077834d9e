#include <editor/io_worker.h>

#include <exception>
#include <utility>

namespace posable::editor {

IoWorker::IoWorker() : thread_([this] { run(); }) {}

IoWorker::~IoWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void IoWorker::post(Task task) {
  {
    const std::lock_guard lock(mutex_);
    queue_.push_back({-1, std::move(task)});
  }
  wake_.notify_one();
}

void IoWorker::post_coalesced(int key, Task task) {
  {
    const std::lock_guard lock(mutex_);
    for (Entry& entry : queue_) {
      if (entry.key == key) {
        entry.task = std::move(task);
        return;
      }
    }
    queue_.push_back({key, std::move(task)});
  }
  wake_.notify_one();
}

void IoWorker::poll() {
  std::vector<Completion> ready;
  {
    const std::lock_guard lock(mutex_);
    ready.swap(completions_);
  }
  for (Completion& completion : ready) {
    if (completion) completion();
  }
}

bool IoWorker::idle() const {
  const std::lock_guard lock(mutex_);
  return queue_.empty() && !running_;
}

void IoWorker::wait_idle() {
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return queue_.empty() && !running_; });
  }
  poll();
}

std::uint64_t IoWorker::error_count() const {
  const std::lock_guard lock(mutex_);
  return errors_;
}

std::string IoWorker::last_error() const {
  const std::lock_guard lock(mutex_);
  return last_error_;
}

void IoWorker::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, with everything asked for done
    Task task = std::move(queue_.front().task);
    queue_.pop_front();
    running_ = true;
    lock.unlock();
    Completion completion;
    std::string error;
    try {
      completion = task();
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {
      error = "unknown error";
    }
    lock.lock();
    running_ = false;
    if (!error.empty()) {
      ++errors_;
      last_error_ = error;
    }
    if (completion) completions_.push_back(std::move(completion));
    if (queue_.empty()) done_.notify_all();
  }
}

}  // namespace posable::editor
