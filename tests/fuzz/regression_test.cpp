// Every fuzz target, run on the inputs that once broke it (tests/data/bad/fuzz/<target>/, one file
// each, named after what went wrong; see tests/data/bad/README.md). In the asan preset these run
// under AddressSanitizer and UndefinedBehaviorSanitizer, as the fuzzer found them.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_registry.h"

namespace posable::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegressions, EveryTargetIsBuiltHere) {
  // The targets of this build; the libFuzzer build has the same ones (tests/fuzz/CMakeLists.txt).
  EXPECT_GE(registry().size(), 9u);
  for (const auto& [name, target] : registry()) std::cout << "  " << name << "\n";
}

TEST(FuzzRegressions, EveryFoundInputRunsCleanly) {
  const fs::path root = POSABLE_TEST_DATA "/bad/fuzz";
  std::size_t inputs = 0;
  for (const auto& folder : fs::directory_iterator(root)) {
    if (!folder.is_directory()) continue;
    const std::string name = folder.path().filename().string();
    const auto it = registry().find(name);
    if (it == registry().end()) continue;  // a target this build leaves out (desktop only)
    for (const auto& file : fs::directory_iterator(folder.path())) {
      SCOPED_TRACE(name + "/" + file.path().filename().string());
      const std::vector<std::uint8_t> bytes = read_bytes(file.path());
      const auto start = std::chrono::steady_clock::now();
      EXPECT_EQ(it->second(bytes.data(), bytes.size()), 0);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_LT(seconds, 10.0);  // what the fuzzer calls a hang
      ++inputs;
    }
  }
  EXPECT_GT(inputs, 0u);
}

}  // namespace
}  // namespace posable::fuzz
