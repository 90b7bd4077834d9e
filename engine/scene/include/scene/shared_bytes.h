#pragma once
// Bytes that never change once made, shared by every copy: a model is copied for each rig (the
// rig worker skins its own copy), and its images are most of its memory. A 4096x4096 texture is
// 64 MB decoded; copying it for every handle count would make the slider wait on memory, and
// keep a copy alive per rig in flight.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace posable::scene {

class SharedBytes {
 public:
  SharedBytes() = default;
  /// Takes the bytes (a value, like the vector it replaces; empty holds nothing).
  SharedBytes(std::vector<std::uint8_t> bytes)  // NOLINT(google-explicit-constructor)
      : bytes_(bytes.empty()
                   ? nullptr
                   : std::make_shared<const std::vector<std::uint8_t>>(std::move(bytes))) {}

  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_ ? *bytes_ : none(); }
  [[nodiscard]] const std::uint8_t* data() const { return bytes().data(); }
  [[nodiscard]] std::size_t size() const { return bytes().size(); }
  [[nodiscard]] bool empty() const { return size() == 0; }
  [[nodiscard]] std::uint8_t operator[](std::size_t i) const { return bytes()[i]; }
  [[nodiscard]] auto begin() const { return bytes().begin(); }
  [[nodiscard]] auto end() const { return bytes().end(); }
  void clear() { bytes_.reset(); }

  /// Whether both are copies of one set of bytes (not merely equal ones): what a renderer asks to
  /// keep a texture it has uploaded already.
  [[nodiscard]] bool same_as(const SharedBytes& other) const { return bytes_ == other.bytes_; }

  friend bool operator==(const SharedBytes& a, const SharedBytes& b) {
    return a.same_as(b) || a.bytes() == b.bytes();
  }
  friend bool operator==(const SharedBytes& a, const std::vector<std::uint8_t>& b) {
    return a.bytes() == b;
  }

 private:
  static const std::vector<std::uint8_t>& none() {
    static const std::vector<std::uint8_t> empty;
    return empty;
  }

  std::shared_ptr<const std::vector<std::uint8_t>> bytes_;
};

}  // namespace posable::scene
