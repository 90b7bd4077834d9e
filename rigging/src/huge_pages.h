#pragma once
// Huge pages for the large arrays a rig writes fresh: the first write to each 4 KiB page of new
// memory costs a fault, and a first rig at 50k vertices writes some 150 MB. Linux backs memory
// with 2 MiB pages (one fault each) only where a program asks, as here.

#include <cstddef>
#include <vector>

namespace posable::rigging {

/// Asks that the 2 MiB pages lying wholly inside [data, data + bytes) be huge pages when first
/// written. Call it before the first write: pages already written keep their size. Where the
/// system has no such pages, or declines, nothing changes; no result ever depends on it.
void prefer_huge_pages(const void* data, std::size_t bytes);

/// The same for the storage of a dense Eigen matrix or a std::vector (anything with data() and
/// size()).
template <class Array>
void prefer_huge_pages(const Array& array) {
  prefer_huge_pages(array.data(), sizeof(*array.data()) * static_cast<std::size_t>(array.size()));
}

/// Reserves room for `count` elements in an empty `v`, storage that prefers huge pages.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t count) {
  v.reserve(count);
  prefer_huge_pages(v.data(), sizeof(T) * count);
}

/// `count` value-initialised elements in storage that prefers huge pages.
template <class T>
std::vector<T> vector_on_huge_pages(std::size_t count) {
  std::vector<T> v;
  reserve_on_huge_pages(v, count);
  v.resize(count);
  return v;
}

}  // namespace posable::rigging
