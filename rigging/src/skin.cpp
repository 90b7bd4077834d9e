#include <rigging/skin.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <unordered_map>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "edge_adjacency.h"
#include "largest_weights.h"
#include "parallel.h"
#include "union_find.h"

namespace posable::rigging {

// Heat reaches every vertex a little; weights below this do not count as influences.
constexpr float significant_weight = 1e-3f;

std::vector<std::array<int, 2>> unique_edges(const Eigen::MatrixX3i& triangles) {
  const int n = triangles.size() > 0 ? triangles.maxCoeff() + 1 : 0;
  // Bucketed by the lower end, then each bucket sorted and made unique.
  std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int e = 0; e < 3; ++e) {
      ++first[std::min(triangles(t, e), triangles(t, (e + 1) % 3)) + 1];
    }
  }
  for (int v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<int> upper(static_cast<std::size_t>(first[n]));
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      for (int e = 0; e < 3; ++e) {
        const int a = triangles(t, e);
        const int c = triangles(t, (e + 1) % 3);
        upper[fill[std::min(a, c)]++] = std::max(a, c);
      }
    }
  }
  std::vector<std::array<int, 2>> edges;
  edges.reserve(upper.size() / 2 + 1);
  for (int v = 0; v < n; ++v) {
    const auto begin = upper.begin() + first[v];
    const auto end = upper.begin() + first[v + 1];
    std::sort(begin, end);
    for (auto c = begin; c != end; ++c) {
      if ((c == begin || *c != *(c - 1)) && *c != v) edges.push_back({v, *c});
    }
  }
  return edges;
}

namespace {

// Each vertex's place in the order a breadth-first search along `edges` (each once, ascending)
// reaches the vertices from vertex 0 (and from the lowest vertex not reached, part after part).
std::vector<int> search_places(const std::vector<std::array<int, 2>>& edges, int n) {
  const EdgeAdjacency<> adjacency = edge_adjacency(edges, n);
  const std::vector<int>& first = adjacency.first;
  const std::vector<int>& next = adjacency.neighbour;
  std::vector<int> place(static_cast<std::size_t>(n), -1);
  int reached = 0;
  std::vector<int> queue(static_cast<std::size_t>(n));
  for (int start = 0; start < n; ++start) {
    if (place[start] >= 0) continue;
    place[start] = reached;
    queue[reached++] = start;
    for (int taken = place[start]; taken < reached; ++taken) {
      const int v = queue[taken];
      for (int e = first[v]; e < first[v + 1]; ++e) {
        if (place[next[e]] >= 0) continue;
        place[next[e]] = reached;
        queue[reached++] = next[e];
      }
    }
  }
  return place;
}

Skin limited_skin_of(WeightMatrix weights, const std::vector<std::array<int, 2>>& edges,
                     const std::vector<int>* search_place, const std::vector<int>& part_of,
                     const std::vector<int>& welded_of, WeightStats& stats, int threads);

}  // namespace

SkinEdges skin_edges(const Eigen::MatrixX3i& triangles, int vertices) {
  return skin_edges(unique_edges(triangles), vertices);
}

SkinEdges skin_edges(std::vector<std::array<int, 2>> edges, int vertices) {
  SkinEdges out;
  out.edges = std::move(edges);
  out.search_place = search_places(out.edges, vertices);
  return out;
}

Skin limited_skin(WeightMatrix weights, const Eigen::MatrixX3i& triangles,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats, int threads) {
  return limited_skin_of(std::move(weights), unique_edges(triangles), nullptr, part_of, welded_of,
                         stats, threads);
}

Skin limited_skin(WeightMatrix weights, const std::vector<std::array<int, 2>>& edges,
                  const std::vector<int>& part_of, const std::vector<int>& welded_of,
                  WeightStats& stats, int threads) {
  return limited_skin_of(std::move(weights), edges, nullptr, part_of, welded_of, stats, threads);
}

Skin limited_skin(WeightMatrix weights, const SkinEdges& edges, const std::vector<int>& part_of,
                  const std::vector<int>& welded_of, WeightStats& stats, int threads) {
  return limited_skin_of(std::move(weights), edges.edges, &edges.search_place, part_of, welded_of,
                         stats, threads);
}

namespace {

// `search_place` as search_places() gives it, or null: then it is found here where needed.
Skin limited_skin_of(WeightMatrix weights, const std::vector<std::array<int, 2>>& edges,
                     const std::vector<int>* search_place, const std::vector<int>& part_of,
                     const std::vector<int>& welded_of, WeightStats& stats, int threads) {
  assert(weights.cols() <= 65536);
  constexpr int k_max = max_influences;
  const auto n = static_cast<int>(weights.rows());
  const auto b = static_cast<int>(weights.cols());
  std::vector<std::array<int, k_max>> id(static_cast<std::size_t>(n));
  std::vector<SkinWeights> top(static_cast<std::size_t>(n));
  std::vector<double> total(static_cast<std::size_t>(n), 0.0);
  std::vector<std::uint8_t> filled(static_cast<std::size_t>(n));  // slots with a weight above 0
  // Each vertex's top k on its own; the counts are combined in chunk order afterwards.
  constexpr int grain = 2048;
  const int chunks = chunk_count(n, grain);
  std::vector<int> more_than_4(static_cast<std::size_t>(chunks), 0);
  std::vector<int> over_limit(static_cast<std::size_t>(chunks), 0);
  parallel_chunks(n, grain, threads, [&](int chunk, int begin, int end) {
    // Each row's total is a sum in column order, which waits on each addition in turn: four rows
    // are summed side by side, each in its own order, so that the waits overlap.
    int i = begin;
    for (; i + 4 <= end; i += 4) {
      const float* r0 = weights.row(i).data();
      const float* r1 = weights.row(i + 1).data();
      const float* r2 = weights.row(i + 2).data();
      const float* r3 = weights.row(i + 3).data();
      double t0 = 0.0, t1 = 0.0, t2 = 0.0, t3 = 0.0;
      for (int j = 0; j < b; ++j) {
        t0 += r0[j];
        t1 += r1[j];
        t2 += r2[j];
        t3 += r3[j];
      }
      total[i] = t0;
      total[i + 1] = t1;
      total[i + 2] = t2;
      total[i + 3] = t3;
    }
    for (; i < end; ++i) {
      const float* row = weights.row(i).data();
      double t = 0.0;
      for (int j = 0; j < b; ++j) t += row[j];
      total[i] = t;
    }
    std::vector<std::uint64_t> key(static_cast<std::size_t>(std::max(b + 1, 16)));
    for (i = begin; i < end; ++i) {
      const float* row = weights.row(i).data();
      int significant = 0;
      for (int c = 0; c < b; ++c) significant += row[c] >= significant_weight ? 1 : 0;
      largest_weights(row, b, key.data(), top[i], id[i]);
      int positive = 0;
      for (const float x : top[i]) positive += x > 0.0f ? 1 : 0;
      filled[i] = static_cast<std::uint8_t>(positive);
      if (significant > 4) ++more_than_4[chunk];
      if (significant > k_max) ++over_limit[chunk];
    }
  });
  for (int c = 0; c < chunks; ++c) {
    stats.vertices_with_more_than_4 += more_than_4[c];
    stats.vertices_over_limit += over_limit[c];
  }
  weights.resize(0, 0);  // all that is needed of it is in `top` now: its memory goes

  // Where a joint's small weight ranks among a vertex's 8 largest only here and there, those
  // islands are cut; the pieces where it is large stay. Influence slots that share a joint across
  // an edge are joined.
  UnionFind pieces(n * k_max);
  // Where `joint` is among the first `count` of `slots`, or -1.
  const auto slot_of = [](const std::array<int, k_max>& slots, int count, int joint) {
#if defined(__SSE2__)
    static_assert(k_max == 8);
    const __m128i want = _mm_set1_epi32(joint);
    __m128i low;
    __m128i high;
    std::memcpy(&low, slots.data(), sizeof(low));
    std::memcpy(&high, slots.data() + 4, sizeof(high));
    const int found = (_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(low, want))) |
                       _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(high, want))) << 4) &
                      ((1 << count) - 1);
    return found != 0 ? __builtin_ctz(static_cast<unsigned>(found)) : -1;
#else
    for (int m = 0; m < count; ++m) {
      if (slots[m] == joint) return m;
    }
    return -1;
#endif
  };
  // The pieces are the same whatever order the edges come in (each set's root is its lowest
  // slot), so the vertices are cut into ranges, one per thread: the edges within a range are
  // joined side by side (the sets of a range reach no slot outside it), then those between
  // ranges. The edges come sorted by their lower end, so those from a vertex come together: the
  // roots of its slots are found once for all of them.
  const auto join_from = [&](std::size_t begin, std::size_t end, const auto& take) {
    const int a = edges[begin][0];
    const int na = filled[a];
    std::array<int, k_max> root{};
    bool rooted = false;
    for (std::size_t e = begin; e < end; ++e) {
      const int c = edges[e][1];
      if (!take(c)) continue;
      if (!rooted) {
        for (int k = 0; k < na; ++k) root[k] = pieces.find(a * k_max + k);
        rooted = true;
      }
      const int nc = filled[c];
      const std::array<int, k_max>& to = id[c];
      for (int k = 0; k < na; ++k) {
        // The slot of c that holds a's k-th joint (a joint has one slot per vertex at most).
        const int m = slot_of(to, nc, id[a][k]);
        if (m < 0) continue;
        const int rc = pieces.find(c * k_max + m);
        if (rc != root[k]) root[k] = pieces.link(root[k], rc);
      }
    }
  };
  // Calls f(begin, end) for each run of edges from one vertex.
  const auto for_runs = [&](const auto& f) {
    for (std::size_t e = 0; e < edges.size();) {
      std::size_t run = e + 1;
      while (run < edges.size() && edges[run][0] == edges[e][0]) ++run;
      f(e, run);
      e = run;
    }
  };
  const int ranges = std::clamp(threads, 1, std::max(1, n / 4096));
  // Range r holds the vertices from bound[r] up to bound[r + 1] (for the regions below).
  std::vector<int> bound(static_cast<std::size_t>(ranges) + 1);
  for (int r = 0; r <= ranges; ++r) bound[r] = static_cast<int>(std::int64_t{r} * n / ranges);
  if (ranges == 1) {
    for_runs([&](std::size_t begin, std::size_t end) {
      join_from(begin, end, [](int) { return true; });
    });
  } else {
    // The ranges for the join are of the order a breadth-first search reaches the vertices in:
    // balls on the surface, whose few edges between them are all that is left to join after.
    // (Ranges of vertex numbers can have as many edges between them as within.)
    std::vector<int> found;
    if (search_place == nullptr || search_place->size() != static_cast<std::size_t>(n)) {
      found = search_places(edges, n);
      search_place = &found;
    }
    std::vector<int> range_of(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) {
      const int place = (*search_place)[v];
      int r = 0;
      while (r + 1 < ranges && place >= bound[r + 1]) ++r;
      range_of[v] = r;
    }
    parallel_chunks(ranges, 1, threads, [&](int r, int, int) {
      for_runs([&](std::size_t begin, std::size_t end) {
        if (range_of[edges[begin][0]] != r) return;
        join_from(begin, end, [&](int c) { return range_of[c] == r; });
      });
    });
    for_runs([&](std::size_t begin, std::size_t end) {
      const int r = range_of[edges[begin][0]];
      join_from(begin, end, [&](int c) { return range_of[c] != r; });
    });
  }
  pieces.flatten();
  // A joint's region keeps, in each part of the mesh, the pieces that hold some of its own
  // territory (vertices where it is the largest weight: its bone reaches them through the inside,
  // as both faces of a thin slab or both flanks of a body, which the surface alone does not
  // join), and drops the others: tails of its heat that rank among a vertex's 8 largest again
  // beyond a neighbour's territory, away from the bone. Where a joint is the largest nowhere in a
  // part, its piece there with the largest weight stays.
  //
  // A piece lies in one part, and is owned where it holds a joint's largest weight (the first
  // slot); its root is its lowest slot.
  std::vector<char> piece_owned(static_cast<std::size_t>(n) * k_max, 0);
  for (int v = 0; v < n; ++v) {
    if (filled[v] > 0) piece_owned[static_cast<std::size_t>(pieces.root(v * k_max))] = 1;
  }
  // Per (joint, part): whether a piece there is owned (some vertex there has the joint first),
  // else its heaviest piece: the one with the largest weight of the joint, the lowest root among
  // equals, so that the choice does not depend on the order of the vertices. That is the largest
  // of an order, so each range of vertices finds its own and they are combined after. In a
  // table where that is small (one part, or few), else in a map.
  struct Region {
    bool owned = false;
    float weight = 0.0f;  // of the heaviest piece
    int heaviest = -1;
    void take(bool own, float w, int p) {
      owned = owned || own;
      if (w > weight || (w == weight && p < heaviest)) {
        weight = w;
        heaviest = p;
      }
    }
  };
  const int parts = part_of.empty() ? 1 : 1 + *std::max_element(part_of.begin(), part_of.end());
  const std::int64_t regions = static_cast<std::int64_t>(b) * parts;
  const bool table = regions <= (std::int64_t{1} << 22);
  // A table per range where those are small next to the slots, else one.
  const int region_ranges = table && regions * ranges <= std::int64_t{n} * k_max / 4 ? ranges : 1;
  std::vector<Region> region_table(table ? static_cast<std::size_t>(regions * region_ranges) : 0);
  std::unordered_map<std::int64_t, Region> region_map;
  const auto key_of = [&](int joint, int v) {
    return static_cast<std::int64_t>(joint) * parts + (part_of.empty() ? 0 : part_of[v]);
  };
  parallel_chunks(region_ranges, 1, threads, [&](int r, int, int) {
    Region* own_table = region_table.data() + static_cast<std::ptrdiff_t>(regions) * r;
    const int from = region_ranges == 1 ? 0 : bound[r];
    const int to = region_ranges == 1 ? n : bound[r + 1];
    for (int v = from; v < to; ++v) {
      for (int k = 0; k < filled[v]; ++k) {
        const std::int64_t key = key_of(id[v][k], v);
        Region& region = table ? own_table[key] : region_map[key];
        region.take(k == 0, top[v][k], pieces.root(v * k_max + k));
      }
    }
  });
  for (int r = 1; r < region_ranges; ++r) {
    const Region* other = region_table.data() + static_cast<std::ptrdiff_t>(regions) * r;
    for (std::int64_t key = 0; key < regions; ++key) {
      region_table[key].take(other[key].owned, other[key].weight, other[key].heaviest);
    }
  }
  // Looks up without inserting, so that threads may share the map.
  const auto region_of = [&](int joint, int v) -> const Region& {
    const std::int64_t key = key_of(joint, v);
    if (table) return region_table[static_cast<std::size_t>(key)];
    return region_map.find(key)->second;
  };
  std::vector<SkinJoints> joints(static_cast<std::size_t>(n));
  std::vector<double> dropped_of(static_cast<std::size_t>(n), 0.0);
  std::vector<double> cut_of(static_cast<std::size_t>(n), 0.0);
  parallel_chunks(n, grain, threads, [&](int, int begin, int end) {
    for (int v = begin; v < end; ++v) {
      SkinWeights& w = top[v];
      std::array<int, k_max>& ids = id[v];
      // Cut islands; the rest close up, largest first as before.
      SkinWeights sorted{};
      std::array<int, k_max> sorted_ids{};
      int kept_slots = 0;
      double limited = 0.0;
      for (int k = 0; k < k_max; ++k) {
        if (!(w[k] > 0.0f)) continue;
        limited += w[k];
        const int p = pieces.root(v * k_max + k);
        const Region& r = region_of(ids[k], v);
        if (r.owned ? !piece_owned[static_cast<std::size_t>(p)] : p != r.heaviest) continue;
        sorted[kept_slots] = w[k];
        sorted_ids[kept_slots++] = ids[k];
      }
      double kept = 0.0;
      for (const float x : sorted) kept += x;
      if (total[v] > 0.0) {
        dropped_of[v] = std::max(0.0, 1.0 - limited / total[v]);
        cut_of[v] = std::max(0.0, (limited - kept) / total[v]);
      }
      for (int k = 0; k < k_max; ++k) {
        w[k] = kept > 0.0 ? static_cast<float>(sorted[k] / kept) : (k == 0 ? 1.0f : 0.0f);
        // Unused slots point at the first joint with zero weight, as glTF expects.
        joints[v][k] = static_cast<std::uint16_t>(w[k] > 0.0f ? sorted_ids[k] : 0);
      }
    }
  });
  double dropped_sum = 0.0, cut_sum = 0.0;  // in vertex order, whatever the threads
  for (int v = 0; v < n; ++v) {
    stats.max_dropped = std::max(stats.max_dropped, dropped_of[v]);
    dropped_sum += dropped_of[v];
    stats.max_cut_as_islands = std::max(stats.max_cut_as_islands, cut_of[v]);
    cut_sum += cut_of[v];
  }
  stats.mean_dropped = n > 0 ? dropped_sum / n : 0.0;
  stats.mean_cut_as_islands = n > 0 ? cut_sum / n : 0.0;

  Skin skin;
  skin.joints.resize(welded_of.size());
  skin.weights.resize(welded_of.size());
  for (std::size_t v = 0; v < welded_of.size(); ++v) {
    assert(welded_of[v] >= 0 && welded_of[v] < n);
    skin.joints[v] = joints[welded_of[v]];
    skin.weights[v] = top[welded_of[v]];
  }
  return skin;
}

}  // namespace

}  // namespace posable::rigging
