#include <base/huge_page_heap.h>

#include <unistd.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace posable {

#if defined(__GLIBC__) && defined(__linux__)

namespace {

// A sanitizer's runtime brings its own allocator, which the tunable does not reach.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif
#else
constexpr bool sanitized = false;
#endif

}  // namespace

void restart_with_huge_page_heap(char** argv) {
  if (sanitized || argv == nullptr) return;
  constexpr std::string_view tunable = "glibc.malloc.hugetlb";
  const char* set = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> before = set ? std::optional<std::string>(set) : std::nullopt;
  if (before && before->find(tunable) != std::string::npos) return;
  const std::string value =
      (before && !before->empty() ? *before + ":" : std::string()) + std::string(tunable) + "=1";
  // The program's own file, as a path: under an emulator such as qemu-user the emulated
  // program's, where "/proc/self/exe" itself would name the emulator.
  std::string self(4096, '\0');
  const ssize_t length = readlink("/proc/self/exe", self.data(), self.size());
  if (length <= 0 || static_cast<std::size_t>(length) >= self.size()) return;
  self.resize(static_cast<std::size_t>(length));
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv(self.c_str(), argv);
  // Still here: the exec failed. The program goes on as it is, without huge pages.
  if (before) {
    setenv("GLIBC_TUNABLES", before->c_str(), 1);
  } else {
    unsetenv("GLIBC_TUNABLES");
  }
}

#else

void restart_with_huge_page_heap(char** /*argv*/) {}

#endif

}  // namespace posable
