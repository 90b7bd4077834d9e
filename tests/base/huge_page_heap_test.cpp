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
constexpr bool expect_restart = true;
#else
constexpr bool expect_restart = false;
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

TEST(HugePageHeap, RestartsOnceWithTheTunableAndTheSameArguments) {
  const std::string out = probe("-u GLIBC_TUNABLES");
  if (expect_restart || out.rfind("start\nstart\n", 0) == 0) {
    EXPECT_EQ(out, expected(2, "glibc.malloc.hugetlb=1"));
  } else {
    EXPECT_EQ(out, expected(1, "(unset)"));
  }
}

TEST(HugePageHeap, AddsTheTunableAfterTheUsersOwn) {
  const std::string out = probe("GLIBC_TUNABLES=glibc.malloc.arena_max=2");
  if (expect_restart || out.rfind("start\nstart\n", 0) == 0) {
    EXPECT_EQ(out, expected(2, "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"));
  } else {
    EXPECT_EQ(out, expected(1, "glibc.malloc.arena_max=2"));
  }
}

TEST(HugePageHeap, LeavesTheUsersOwnValueAndDoesNotRestart) {
  EXPECT_EQ(probe("GLIBC_TUNABLES=glibc.malloc.hugetlb=0"), expected(1, "glibc.malloc.hugetlb=0"));
}

}  // namespace
}  // namespace posable
