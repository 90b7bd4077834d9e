// Running out of memory inside rigging is a failed rig with a message, never an exception that
// leaves the module (it would end the worker thread, and the app with it). This executable
// replaces the global operator new so that the n-th large allocation fails, for every n, at
// every stage of Rigger::create and Rigger::rig, on the calling thread or on one of the threads
// rigging starts.
//
// Only large allocations (16 KiB and more) fail: they are what runs out on a phone (arrays sized
// by the mesh), and Embree, whose small internal allocations happen inside its own task
// scheduler, does not survive an exception thrown in the middle of building its hierarchy.

#include <rigging/rig.h>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "shapes.h"

namespace {

constexpr std::size_t large = std::size_t{16} * 1024;
std::atomic<long> large_left{-1};  // large allocations before the one that fails; -1: none

}  // namespace

// GCC sees malloc under this operator new and free under the deletes once they are inlined, and
// takes the pair for a mismatch; they are the same allocator.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  if (size >= large) {
    long left = large_left.load();
    while (left >= 0 && !large_left.compare_exchange_weak(left, left - 1)) {
    }
    if (left == 0) throw std::bad_alloc();  // large_left is now -1: only this one fails
  }
  if (void* p = std::malloc(size > 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): every form the library
// may pair with the deletes below must come from the same malloc.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return ::operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace posable::rigging {
namespace {

// Fails large allocation n of `body` (on any thread) for n = 0, 1, 2, ... until body makes
// fewer; every result must be a success or a failure that says memory ran out. Returns how many
// allocations failed.
template <class Body>
int fail_each_large_allocation(Body body) {
  for (long n = 0;; ++n) {
    large_left = n;
    decltype(body()) result;
    try {
      result = body();
    } catch (const std::exception& e) {
      large_left = -1;
      ADD_FAILURE() << "large allocation " << n << " failed and " << e.what() << " escaped";
      return static_cast<int>(n);
    }
    const bool failed_one = large_left == -1;
    large_left = -1;
    if (!failed_one) {
      EXPECT_TRUE(result.ok()) << result.error;
      return static_cast<int>(n);
    }
    // A failure that says why: "ran out of memory while ..." from the guard, or Embree's own
    // out-of-memory code (4) where Embree's allocation was the one that failed.
    if (!result.ok()) {
      EXPECT_TRUE(result.error.find("ran out of memory") != std::string::npos ||
                  result.error.find("Embree error 4") != std::string::npos)
          << "large allocation " << n << ": " << result.error;
    }
  }
}

TEST(OutOfMemory, CreateAndRigFailWithAMessageInsteadOfThrowing) {
  const test::Shape s = test::capsule({0, 0, 0}, 0.2, 1.0, 24, 32);
  ASSERT_GT(s.vertex_count(), 700);
  const RigInput input{s.positions, s.triangles};
  const int create_failures = fail_each_large_allocation([&] { return Rigger::create(input); });
  EXPECT_GT(create_failures, 5);
  std::cout << "  Rigger::create: each of " << create_failures << " large allocations failed\n";

  RiggerResult made = Rigger::create(input);
  ASSERT_TRUE(made.ok()) << made.error;
  const Rigger& rigger = *made.rigger;
  const int rig_failures = fail_each_large_allocation([&] { return rigger.rig(6); });
  EXPECT_GT(rig_failures, 2);
  std::cout << "  Rigger::rig: each of " << rig_failures << " large allocations failed\n";
  // The rigger is whole after all those failures.
  const RigResult after = rigger.rig(6);
  ASSERT_TRUE(after.ok()) << after.error;
  EXPECT_EQ(after.rig.weights.size(), static_cast<std::size_t>(s.vertex_count()));
}

}  // namespace
}  // namespace posable::rigging
