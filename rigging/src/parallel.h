#pragma once
// Fork-join loops over index ranges on plain std::threads. Work is cut into the same chunks
// whatever the thread count, each chunk writes only its own outputs, and anything combined across
// chunks is combined in chunk order afterwards, so results never depend on how many threads ran.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace posable::rigging {

/// The thread count to use for a requested one: 0 means one per hardware thread.
inline int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// Calls f(chunk, begin, end) for the chunks of [0, count) of at most `grain` indices (the last
/// may be shorter), spread over `threads` threads, the calling thread included. Returns when all
/// are done. f must touch only what its chunk owns. If f throws (std::bad_alloc, say), no
/// further chunks start, and once every thread has stopped the first exception is rethrown on
/// the calling thread: nothing thrown ever ends a thread. Where a thread can't be started, the
/// threads that could do the work.
template <class F>
void parallel_chunks(int count, int grain, int threads, F&& f) {
  if (count <= 0) return;
  grain = std::max(grain, 1);
  const int chunks = (count + grain - 1) / grain;
  const int workers = std::clamp(threads, 1, chunks);
  // Threads take the next chunk as they come free (which thread runs a chunk changes nothing).
  std::atomic<int> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  const auto run = [&] {
    try {
      for (int c = next++; c < chunks; c = next++) {
        f(c, c * grain, std::min(count, (c + 1) * grain));
      }
    } catch (...) {
      next = chunks;
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  if (workers > 1) {
    try {
      pool.reserve(static_cast<std::size_t>(workers - 1));
      for (int w = 1; w < workers; ++w) pool.emplace_back(run);
    } catch (...) {  // no memory or no thread: fewer threads do the work
    }
  }
  run();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

/// Number of chunks parallel_chunks makes of `count` indices at `grain`.
inline int chunk_count(int count, int grain) {
  return count <= 0 ? 0 : (count + std::max(grain, 1) - 1) / std::max(grain, 1);
}

/// Runs a() on the calling thread and b() on another (or both here, in order, when threads is 1
/// or no thread can be started). What either throws is rethrown here once both have finished
/// (a's first).
template <class A, class B>
void run_both(int threads, A&& a, B&& b) {
  if (threads <= 1) {
    a();
    b();
    return;
  }
  std::exception_ptr b_failure;
  std::thread other;
  try {
    other = std::thread([&] {
      try {
        b();
      } catch (...) {
        b_failure = std::current_exception();
      }
    });
  } catch (...) {
    a();
    b();
    return;
  }
  try {
    a();
  } catch (...) {
    other.join();
    throw;
  }
  other.join();
  if (b_failure) std::rethrow_exception(b_failure);
}

}  // namespace posable::rigging
