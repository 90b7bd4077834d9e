#include <rigging/skin.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "largest_weights.h"
#include "shapes.h"

namespace posable::rigging {
namespace {

TEST(Skin, UniqueEdgesTakeEachEdgeOnceLowerEndFirst) {
  Eigen::MatrixX3i triangles(3, 3);
  triangles << 0, 1, 2,  //
      2, 1, 3,           // shares 1-2 with the first, the other way round
      3, 1, 2;           // the same edges again, as a duplicate face would
  const std::vector<std::array<int, 2>> expected = {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(unique_edges(triangles), expected);
}

TEST(Skin, SameSkinFromEdgesOrTrianglesOnAnyThreads) {
  // A sphere with random weights for 30 joints, sparse as heat weights are, so that islands form
  // and are cut; over 8192 vertices, so that two threads join the pieces of two ranges of them.
  const test::Shape s = test::uv_sphere({0, 0, 0}, 1.0, 80, 128);
  const int n = s.vertex_count();
  ASSERT_GT(n, 8192);
  const Eigen::MatrixX3i triangles = s.triangle_matrix();
  constexpr int joints = 30;
  WeightMatrix weights = WeightMatrix::Zero(n, joints);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < joints; ++j) {
      const float x = unit(random);
      weights(i, j) = x > 0.7f ? x : x * 1e-4f;
    }
    weights.row(i) /= weights.row(i).sum();
  }
  const std::vector<int> part_of(static_cast<std::size_t>(n), 0);
  std::vector<int> welded_of(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) welded_of[i] = i;
  WeightStats from_triangles, from_edges;
  const Skin a = limited_skin(weights, triangles, part_of, welded_of, from_triangles, 1);
  const Skin b = limited_skin(weights, unique_edges(triangles), part_of, welded_of, from_edges, 2);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.weights, b.weights);
  // The edges with their search order, found once, on 1 to 3 threads.
  const SkinEdges edges = skin_edges(triangles, n);
  ASSERT_EQ(edges.edges, unique_edges(triangles));
  ASSERT_EQ(edges.search_place.size(), static_cast<std::size_t>(n));
  for (const int threads : {1, 2, 3}) {
    WeightStats from_skin_edges;
    const Skin c = limited_skin(weights, edges, part_of, welded_of, from_skin_edges, threads);
    EXPECT_EQ(a.joints, c.joints);
    EXPECT_EQ(a.weights, c.weights);
    EXPECT_EQ(from_triangles.max_cut_as_islands, from_skin_edges.max_cut_as_islands);
    EXPECT_EQ(from_triangles.mean_cut_as_islands, from_skin_edges.mean_cut_as_islands);
  }
  EXPECT_EQ(from_triangles.max_dropped, from_edges.max_dropped);
  EXPECT_EQ(from_triangles.mean_dropped, from_edges.mean_dropped);
  EXPECT_EQ(from_triangles.vertices_with_more_than_4, from_edges.vertices_with_more_than_4);
  EXPECT_EQ(from_triangles.vertices_over_limit, from_edges.vertices_over_limit);
  EXPECT_GT(from_triangles.vertices_over_limit, 0);
  // Each vertex keeps its 8 largest, largest first, renormalized.
  for (int i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (int k = 0; k < max_influences; ++k) {
      sum += a.weights[i][k];
      if (k > 0) {
        EXPECT_LE(a.weights[i][k], a.weights[i][k - 1]);
      }
    }
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
  }
}

TEST(Skin, LargestWeightsAreThoseOfTheInsertion) {
  // Rows as heat weights are (a few large, the rest falling off fast), with ties, zeros of both
  // signs, negatives, subnormals, infinities and NaN, and rows where one lane (index mod 16)
  // holds most of the largest, of every length around the lanes' and the blocks' sizes.
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float specials[] = {0.0f,
                            -0.0f,
                            -0.25f,
                            std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::min() / 4,
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(),
                            0.5f,
                            1e-3f};
  std::vector<std::uint64_t> key(320);
  int rows = 0;
  for (const int b : {1, 2, 7, 8, 9, 15, 16, 17, 31, 32, 33, 40, 47, 48, 49, 60, 100, 257}) {
    for (int trial = 0; trial < 400; ++trial) {
      std::vector<float> row(static_cast<std::size_t>(b));
      const int kind = trial % 5;
      for (int j = 0; j < b; ++j) {
        float x = std::exp(-30.0f * unit(random));
        if (kind == 1) x = std::round(x * 8.0f) / 8.0f;  // many ties, many zeros
        if (kind == 2 && j % 16 == 3) x += 1.0f;         // one lane holds the largest
        if (kind == 3 && unit(random) < 0.1f) x = specials[random() % 7];
        if (kind == 4 && unit(random) < 0.02f) x = specials[random() % 10];
        row[j] = x;
      }
      std::array<float, 8> expected_w{};
      std::array<int, 8> expected_ids{};
      insert_largest<8>(row.data(), b, -std::numeric_limits<float>::infinity(), expected_w,
                        expected_ids);
      std::array<float, 8> w;
      std::array<int, 8> ids;
      largest_weights(row.data(), b, key.data(), w, ids);
      ++rows;
      for (int k = 0; k < 8; ++k) {
        // Bit for bit (NaN included, and the sign of zero).
        std::uint32_t got, want;
        std::memcpy(&got, &w[k], sizeof(got));
        std::memcpy(&want, &expected_w[k], sizeof(want));
        ASSERT_EQ(got, want) << "b " << b << " trial " << trial << " slot " << k;
        ASSERT_EQ(ids[k], expected_ids[k]) << "b " << b << " trial " << trial << " slot " << k;
      }
    }
  }
  EXPECT_EQ(rows, 18 * 400);
}

TEST(Skin, IslandsAreCutAsComponentsOfEachJointsRegion) {
  // Against a plain search of each joint's region, component by component, on a sphere with
  // random heat-like weights (so that regions fall into pieces) in two parts, on 1 and 2 threads.
  const test::Shape s = test::uv_sphere({0, 0, 0}, 1.0, 80, 128);
  const int n = s.vertex_count();
  const Eigen::MatrixX3i triangles = s.triangle_matrix();
  constexpr int joints = 40;
  WeightMatrix weights(n, joints);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < joints; ++j) weights(i, j) = std::exp(-12.0f * unit(random));
    weights.row(i) /= weights.row(i).sum();
  }
  std::vector<int> part_of(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) part_of[i] = s.positions[3 * i + 2] > 0.3f ? 1 : 0;
  std::vector<int> welded_of(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) welded_of[i] = i;
  // Each vertex's 8 largest, and who neighbours whom.
  std::vector<std::vector<int>> top(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::vector<int> order(joints);
    for (int j = 0; j < joints; ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return weights(i, a) > weights(i, b); });
    top[i].assign(order.begin(), order.begin() + max_influences);
  }
  std::vector<std::vector<int>> next(static_cast<std::size_t>(n));
  for (const auto& [a, c] : unique_edges(triangles)) {
    next[a].push_back(c);
    next[c].push_back(a);
  }
  const auto holds = [&](int v, int j) {
    return std::find(top[v].begin(), top[v].end(), j) != top[v].end();
  };
  std::vector<std::vector<char>> kept(static_cast<std::size_t>(n), std::vector<char>(joints, 0));
  int cut = 0;
  for (int j = 0; j < joints; ++j) {
    std::vector<int> piece(static_cast<std::size_t>(n), -1);
    std::vector<std::vector<int>> pieces;
    for (int v = 0; v < n; ++v) {
      if (piece[v] >= 0 || !holds(v, j)) continue;
      pieces.emplace_back();
      std::vector<int> stack = {v};
      piece[v] = static_cast<int>(pieces.size()) - 1;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        pieces.back().push_back(u);
        for (const int w : next[u]) {
          if (piece[w] < 0 && holds(w, j)) {
            piece[w] = piece[v];
            stack.push_back(w);
          }
        }
      }
    }
    for (int part = 0; part < 2; ++part) {
      std::vector<int> in_part;
      bool owned = false;
      for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
        if (part_of[pieces[p][0]] != part) continue;
        in_part.push_back(p);
        for (const int v : pieces[p]) owned = owned || top[v][0] == j;
      }
      int heaviest = -1;
      float heaviest_weight = -1.0f;
      for (const int p : in_part) {
        bool own = false;
        float most = 0.0f;
        for (const int v : pieces[p]) {
          own = own || top[v][0] == j;
          most = std::max(most, weights(v, j));
        }
        if (owned && own) {
          for (const int v : pieces[p]) kept[v][j] = 1;
        }
        cut += owned && !own ? 1 : 0;
        if (most > heaviest_weight) {  // pieces come lowest vertex first: ties keep the first
          heaviest_weight = most;
          heaviest = p;
        }
      }
      if (!owned && heaviest >= 0) {
        for (const int v : pieces[heaviest]) kept[v][j] = 1;
      }
      if (!owned && !in_part.empty()) cut += static_cast<int>(in_part.size()) - 1;
    }
  }
  EXPECT_GT(cut, 0);
  for (const int threads : {1, 2}) {
    WeightStats stats;
    const Skin skin = limited_skin(weights, triangles, part_of, welded_of, stats, threads);
    for (int v = 0; v < n; ++v) {
      std::vector<int> expected;
      for (const int j : top[v]) {
        if (kept[v][j]) expected.push_back(j);
      }
      for (int k = 0; k < max_influences; ++k) {
        const bool used = k < static_cast<int>(expected.size());
        ASSERT_EQ(skin.joints[v][k], used ? expected[k] : 0) << "vertex " << v << " slot " << k;
        if (!used) {
          ASSERT_EQ(skin.weights[v][k], expected.empty() && k == 0 ? 1.0f : 0.0f);
        }
      }
    }
  }
}

}  // namespace
}  // namespace posable::rigging
