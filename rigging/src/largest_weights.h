#pragma once
// The few largest weights of a vertex among all the bones' (its influences in the skin).

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace posable::rigging {

/// Inserts the values of row[0..b) that are not below `from` (every value, NaN included, where
/// `from` is -inf) one by one, in index order, into `w`, a list kept sorted largest first, with
/// their indices into `ids`: a value goes after those equal to it, so that ties keep the lower
/// index first. The smallest listed weight is never below 0, so a value not above it is either
/// not positive or would not rank.
template <int K>
void insert_largest(const float* row, int b, float from, std::array<float, K>& w,
                    std::array<int, K>& ids) {
  float floor = w[K - 1];
  for (int c = 0; c < b; ++c) {
    const float v = row[c];
    if (v < from || v <= floor) continue;
    int k = K - 1;
    while (k > 0 && v > w[k - 1]) {
      w[k] = w[k - 1];
      ids[k] = ids[k - 1];
      --k;
    }
    w[k] = v;
    ids[k] = c;
    floor = w[K - 1];
  }
}

namespace detail {

// Puts the larger of a and b first.
template <class T>
inline void order_pair(T& a, T& b) {
  const T high = a < b ? b : a;
  const T low = a < b ? a : b;
  a = high;
  b = low;
}

// Sorts a[0..8) largest first with a sorting network (19 comparisons, the same whatever the
// values: nothing for the processor to mispredict). No NaN.
template <class T>
inline void sort8_descending(T* a) {
  order_pair(a[0], a[2]);
  order_pair(a[1], a[3]);
  order_pair(a[4], a[6]);
  order_pair(a[5], a[7]);
  order_pair(a[0], a[4]);
  order_pair(a[1], a[5]);
  order_pair(a[2], a[6]);
  order_pair(a[3], a[7]);
  order_pair(a[0], a[1]);
  order_pair(a[2], a[3]);
  order_pair(a[4], a[5]);
  order_pair(a[6], a[7]);
  order_pair(a[2], a[4]);
  order_pair(a[3], a[5]);
  order_pair(a[1], a[4]);
  order_pair(a[3], a[6]);
  order_pair(a[1], a[2]);
  order_pair(a[3], a[4]);
  order_pair(a[5], a[6]);
}

// The 8 largest of a[0..16) into a[0..8), largest first: each half sorted, then the larger of
// a[i] and a[15 - i] is among the 8 largest of both.
template <class T>
inline void largest8_of16(T* a) {
  sort8_descending(a);
  sort8_descending(a + 8);
  for (int i = 0; i < 8; ++i) a[i] = a[i] < a[15 - i] ? a[15 - i] : a[i];
  sort8_descending(a);
}

// The 8th largest of a[0..16) (which it reorders): the smallest of the 8 largest as above.
template <class T>
inline T eighth_of16(T* a) {
  sort8_descending(a);
  sort8_descending(a + 8);
  T low = a[0] < a[15] ? a[15] : a[0];
  for (int i = 1; i < 8; ++i) {
    const T high = a[i] < a[15 - i] ? a[15 - i] : a[i];
    low = high < low ? high : low;
  }
  return low;
}

}  // namespace detail

/// The 8 largest positive values of row[0..b) into `w`, largest first, ties lower index first,
/// with their indices into `ids`; slots left over hold 0 with index 0. The same as
/// insert_largest() of the whole row into an empty list, value for value (NaN included), without
/// its branches. The largest value of each of 16 lanes (index mod 16) is a value of its own, so
/// the row's 8th largest is at least their 8th largest, and only values that high can rank:
/// heat weights fall off fast with the distance to a bone, so those are seldom more than 16.
/// They are ranked as 64-bit keys (a positive float's bits order as the float, and the index
/// goes below them, inverted so that the lower index is the larger key) by sorting networks.
/// Rows of up to 32 values take the insertion itself: it is as fast there. `key` is scratch for
/// max(b + 1, 16) keys.
inline void largest_weights(const float* row, int b, std::uint64_t* key, std::array<float, 8>& w,
                            std::array<int, 8>& ids) {
  constexpr int lanes = 16;
  w = {};
  ids = {};
  if (b <= 2 * lanes) {  // a short row: most of it would be candidates, and inserting is as fast
    insert_largest<8>(row, b, -std::numeric_limits<float>::infinity(), w, ids);
    return;
  }
  std::array<float, lanes> top;
  top.fill(-std::numeric_limits<float>::infinity());
  bool nan = false;
  int i = 0;
#if defined(__SSE2__)
  {
    __m128 top4[4];
    for (__m128& t : top4) t = _mm_set1_ps(-std::numeric_limits<float>::infinity());
    __m128 unordered = _mm_setzero_ps();
    for (; i + lanes <= b; i += lanes) {
      for (int q = 0; q < 4; ++q) {
        const __m128 v = _mm_loadu_ps(row + i + 4 * q);
        top4[q] = _mm_max_ps(top4[q], v);
        unordered = _mm_or_ps(unordered, _mm_cmpunord_ps(v, v));
      }
    }
    for (int q = 0; q < 4; ++q) _mm_storeu_ps(top.data() + 4 * q, top4[q]);
    nan = _mm_movemask_ps(unordered) != 0;
  }
#endif
  for (int l = 0; i < b; ++i, l = (l + 1) % lanes) {
    const float v = row[i];
    top[l] = top[l] < v ? v : top[l];
    nan = nan || v != v;
  }
  if (nan) {  // comparisons with NaN order nothing: the plain insertion, whatever it makes
    insert_largest<8>(row, b, -std::numeric_limits<float>::infinity(), w, ids);
    return;
  }
  // The 8th largest lane value where it is positive (a positive float's bits order as it does),
  // else 0: then every positive value is a candidate.
  std::array<std::uint32_t, lanes> top_bits{};
  for (int l = 0; l < lanes; ++l) {
    if (top[l] > 0.0f) std::memcpy(&top_bits[l], &top[l], sizeof(float));
  }
  const std::uint32_t threshold_bits = detail::eighth_of16(top_bits.data());
  float threshold;
  std::memcpy(&threshold, &threshold_bits, sizeof(float));
  int count = 0;  // the candidates' keys
  const auto add = [&](int c) {
    std::uint32_t bits;
    std::memcpy(&bits, &row[c], sizeof(bits));
    key[count++] = std::uint64_t{bits} << 32 | ~static_cast<std::uint32_t>(c);
  };
  int c = 0;
#if defined(__SSE2__)
  // A mask of the candidates among 16 values at a time: most blocks hold none, or one or two.
  const __m128 at_least = _mm_set1_ps(threshold);
  const __m128 zero = _mm_setzero_ps();
  const auto mask4 = [&](int at) {
    const __m128 v = _mm_loadu_ps(row + at);
    return _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(v, at_least), _mm_cmpgt_ps(v, zero)));
  };
  for (; c + 16 <= b; c += 16) {
    unsigned mask = static_cast<unsigned>(mask4(c) | mask4(c + 4) << 4 | mask4(c + 8) << 8 |
                                          mask4(c + 12) << 12);
    for (; mask != 0; mask &= mask - 1) add(c + __builtin_ctz(mask));
  }
#endif
  for (; c < b; ++c) {
    const float v = row[c];
    if ((v >= threshold) & (v > 0.0f)) add(c);
  }
  if (count > lanes) {  // seldom: one lane held many of the largest
    insert_largest<8>(row, b, threshold, w, ids);
    return;
  }
  // Below every candidate's key, and read back as weight 0 at index 0.
  constexpr std::uint64_t none = 0xffffffffu;
  for (int pad = count; pad < lanes; ++pad) key[pad] = none;
  if (count <= 12) {
    // The first 8 sorted, then each other one passed down them: it takes the place of the first
    // it is larger than, and what is pushed out goes on down.
    detail::sort8_descending(key);
    for (int extra = 8; extra < count; ++extra) {
      std::uint64_t x = key[extra];
      for (int k = 0; k < 8; ++k) detail::order_pair(key[k], x);
    }
  } else {
    detail::largest8_of16(key);
  }
  for (int k = 0; k < 8; ++k) {
    const auto bits = static_cast<std::uint32_t>(key[k] >> 32);
    std::memcpy(&w[k], &bits, sizeof(bits));
    ids[k] = static_cast<int>(~static_cast<std::uint32_t>(key[k]));
  }
}

}  // namespace posable::rigging
