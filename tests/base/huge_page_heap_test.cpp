// The huge-page heap: a program restarts once with glibc's tunable added after the user's own
// settings, keeps its arguments, and leaves a value the user chose alone.

#include <base/huge_page_heap.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace posable {
namespace {

// Whether this build's probe is expected to restart: glibc's own allocator, natively (an
// emulator's exec of the program may not reach the emulator again).
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__) && \
    !defined(POSABLE_EMULATED)
constexpr bool restarts_here = true;
#else
constexpr bool restarts_here = false;
#endif

// The probe's output when run with `environment` (words for env(1)) and two arguments.
std::string probe(const std::string& environment) {
  const std::string line =
      "env " + environment + " " POSABLE_EMULATOR " '" POSABLE_PROBE "' one 'two words' 2>&1";
  FILE* pipe = popen(line.c_str(), "r");
  if (!pipe) return {};
  std::string output;
  char chunk[1024];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0) output.append(chunk, n);
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  return output;
}

std::string expected(int starts, const std::string& tunables) {
  std::string out;
  for (int i = 0; i < starts; ++i) out += "start\n";
  return out + "argument one\nargument two words\ntunables " + tunables + "\n";
}

// Expects the probe run with `environment` to start twice, the second time with `restarted` as
// its tunables; or, where this build is not expected to restart and did not, once with
// `unchanged`.
void expect_restart(const std::string& environment, const std::string& restarted,
                    const std::string& unchanged) {
  const std::string out = probe(environment);
  if (restarts_here || out.rfind("start\nstart\n", 0) == 0) {
    EXPECT_EQ(out, expected(2, restarted));
  } else {
    EXPECT_EQ(out, expected(1, unchanged));
  }
}

TEST(HugePageHeap, RestartsOnceWithTheTunableAndTheSameArguments) {
  expect_restart("-u GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", "(unset)");
}

TEST(HugePageHeap, AddsTheTunableAfterTheUsersOwn) {
  expect_restart("GLIBC_TUNABLES=glibc.malloc.arena_max=2",
                 "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1", "glibc.malloc.arena_max=2");
}

TEST(HugePageHeap, LeavesTheUsersOwnValueAndDoesNotRestart) {
  EXPECT_EQ(probe("GLIBC_TUNABLES=glibc.malloc.hugetlb=0"), expected(1, "glibc.malloc.hugetlb=0"));
}

}  // namespace
}  // namespace posable
