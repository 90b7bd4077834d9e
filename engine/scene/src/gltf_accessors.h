#pragma once
// Reading a glTF accessor's elements with every range checked: tinygltf hands over accessors,
// buffer views and buffers as the file states them, and trusts them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace posable::scene::detail {

// A checked view of an accessor's elements.
struct AccessorView {
  const std::uint8_t* base = nullptr;  // null: all zeros before sparse values
  std::size_t stride = 0;
  std::size_t count = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;
};

/// Checks accessor `index` (its buffer view, buffer, stride, count and sparse part all in range)
/// and describes it in `out`; returns the problem or empty.
std::string check_accessor(const tinygltf::Model& m, int index, AccessorView& out);

/// Reads a checked accessor as doubles, `components` per element, sparse values applied
/// (normalized integers as their fractions).
std::string read_accessor(const tinygltf::Model& m, int index, std::vector<double>& values,
                          int& components);

}  // namespace posable::scene::detail
