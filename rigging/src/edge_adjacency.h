#pragma once
// Each vertex's neighbours along a mesh's edges, in compressed rows.

#include <array>
#include <cstddef>
#include <vector>

namespace posable::rigging {

// The neighbours of vertex v are neighbour[first[v]] to neighbour[first[v + 1] - 1]. Built from
// edges listed each once and sorted, as prepare_mesh lists them, each vertex's run holds its
// lower neighbours, ascending, then its higher ones, ascending: as the columns of a symmetric
// sparse matrix of that pattern hold their rows, less the diagonal. `Index` is the graph
// library's (METIS's idx_t, say).
template <typename Index = int>
struct EdgeAdjacency {
  std::vector<Index> first;      // n + 1
  std::vector<Index> neighbour;  // two per edge
};

template <typename Index = int>
EdgeAdjacency<Index> edge_adjacency(const std::vector<std::array<int, 2>>& edges, int n) {
  EdgeAdjacency<Index> out;
  out.first.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& [a, b] : edges) {
    ++out.first[a + 1];
    ++out.first[b + 1];
  }
  for (int v = 0; v < n; ++v) out.first[v + 1] += out.first[v];
  out.neighbour.resize(static_cast<std::size_t>(out.first[n]));
  std::vector<Index> next(out.first.begin(), out.first.end() - 1);
  for (const auto& [a, b] : edges) {
    out.neighbour[next[a]++] = b;
    out.neighbour[next[b]++] = a;
  }
  return out;
}

}  // namespace posable::rigging
