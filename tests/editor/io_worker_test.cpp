// The editing session's I/O thread: tasks run in order off the caller's thread, completions come
// back on it, queued saves coalesce, and nothing asked for is lost when it goes.
#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <editor/io_worker.h>

using posable::editor::IoWorker;

TEST(IoWorker, RunsTasksInOrderAndCompletesOnTheCallersThread) {
  IoWorker worker;
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<int> ran;
  std::vector<std::thread::id> task_threads;
  for (int i = 0; i < 5; ++i) {
    worker.post([&task_threads]() -> IoWorker::Completion {
      task_threads.push_back(std::this_thread::get_id());
      return nullptr;
    });
    worker.post([i, &ran, caller]() -> IoWorker::Completion {
      return [i, &ran, caller] {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        ran.push_back(i);
      };
    });
  }
  worker.wait_idle();
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3, 4}));
  for (const std::thread::id& id : task_threads) EXPECT_NE(id, caller);
}

TEST(IoWorker, AQueuedCoalescedTaskIsReplacedByTheNewestButARunningOneIsNot) {
  IoWorker worker;
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<bool> started{false};
  worker.post([gate, &started]() -> IoWorker::Completion {
    started = true;
    gate.wait();
    return nullptr;
  });
  while (!started) std::this_thread::yield();
  std::vector<int> written;
  for (int i = 0; i < 10; ++i) {
    worker.post_coalesced(7, [i, &written]() -> IoWorker::Completion {
      written.push_back(i);
      return nullptr;
    });
  }
  EXPECT_FALSE(worker.idle());
  release.set_value();
  worker.wait_idle();
  EXPECT_EQ(written, std::vector<int>{9});
}

TEST(IoWorker, ThrowingTasksAreCaughtAndCounted) {
  IoWorker worker;
  worker.post([]() -> IoWorker::Completion { throw std::runtime_error("disk on fire"); });
  bool after = false;
  worker.post([&after]() -> IoWorker::Completion { return [&after] { after = true; }; });
  worker.wait_idle();
  EXPECT_EQ(worker.error_count(), 1u);
  EXPECT_EQ(worker.last_error(), "disk on fire");
  EXPECT_TRUE(after);
}

TEST(IoWorker, FinishesEveryQueuedTaskBeforeItGoes) {
  std::atomic<int> done{0};
  {
    IoWorker worker;
    for (int i = 0; i < 20; ++i) {
      worker.post([&done]() -> IoWorker::Completion {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++done;
        return nullptr;
      });
    }
  }
  EXPECT_EQ(done.load(), 20);
}
