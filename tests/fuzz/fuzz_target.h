#pragma once
// One fuzz target per file, each the reader of one kind of outside data. Built with libFuzzer
// (the `fuzz` preset) every file becomes an executable of its own; in every other build all of
// them are compiled into fuzz_regression_tests, which runs each on the files that once broke it
// (tests/data/bad/fuzz/<target>/). A target returns 0 and must never crash, hang or leak, whatever
// the bytes.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <scene/import.h>

namespace posable::fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

/// Registers a target for the regression test (a no-op under libFuzzer).
bool register_target(const char* name, Target target);

/// Writes the input to `name` in a folder of this process's own (in memory where the system has
/// one) and returns its path. The folder is the same for every call.
std::filesystem::path write_input(const std::string& name, const std::uint8_t* data,
                                  std::size_t size);

/// The folder write_input writes into.
std::filesystem::path scratch_folder();

/// Import limits small enough that a fuzzer's memory limit (2 GB) is never the finding.
scene::ImportLimits fuzz_limits();

/// Loads the input as a model file with extension `ext` (".obj" ...).
int load_as(const std::uint8_t* data, std::size_t size, const char* ext);

}  // namespace posable::fuzz

#ifdef POSABLE_LIBFUZZER
#define POSABLE_FUZZ_TARGET(name) \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#else
#define POSABLE_FUZZ_TARGET(name)                                     \
  static int fuzz_##name(const std::uint8_t* data, std::size_t size); \
  [[maybe_unused]] static const bool registered_##name =              \
      posable::fuzz::register_target(#name, &fuzz_##name);            \
  static int fuzz_##name(const std::uint8_t* data, std::size_t size)
#endif
