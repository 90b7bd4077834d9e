// A program that asks for the huge-page heap as posable-rig does, then says what it was started
// with: one "start" line per time main() began, then its arguments and GLIBC_TUNABLES.
#include <cstdio>
#include <cstdlib>

#include <base/huge_page_heap.h>

int main(int argc, char** argv) {
  std::printf("start\n");
  std::fflush(stdout);
  posable::restart_with_huge_page_heap(argv);
  for (int i = 1; i < argc; ++i) std::printf("argument %s\n", argv[i]);
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  std::printf("tunables %s\n", tunables ? tunables : "(unset)");
  return 0;
}
