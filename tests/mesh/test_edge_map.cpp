// The flat edge map (engine/mesh/edge_map.h) against std::map on random insertions,
// assignments and deletions: lookups in both orientations, sizes, and the entries it iterates.
// Deletions that left a gap in a probe run (instead of shifting the run back) would lose
// entries here, as would growth that did not move every entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "engine/mesh/edge_map.h"

namespace {

using drlab::Index;
using drlab::mesh::EdgeMap;

TEST(EdgeMap, FollowsAnOrderedMapOnRandomOperations) {
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    // Few vertices, so that keys collide, runs are long and deletions shift them.
    const Index vertices = 20 + seed * 13;
    EdgeMap<int> m;
    std::map<std::pair<Index, Index>, int> ref;
    if (seed % 3 == 0) m.reserve(50);
    for (int step = 0; step < 4000; ++step) {
      Index a = rng() % vertices, b = rng() % vertices;
      if (a == b) continue;
      const auto k = std::minmax(a, b);
      const int v = static_cast<int>(rng() % 1000) - 500;
      switch (rng() % 4) {
        case 0:
        case 1:
          m.set(a, b, v);
          ref[k] = v;
          break;
        case 2:
          EXPECT_EQ(m.erase(a, b), ref.erase(k) == 1) << seed;
          break;
        default: {
          const int* got = m.find(b, a);
          const auto it = ref.find(k);
          ASSERT_EQ(got != nullptr, it != ref.end()) << seed;
          if (got != nullptr) {
            EXPECT_EQ(*got, it->second);
          }
        }
      }
      ASSERT_EQ(m.size(), ref.size()) << seed << " " << step;
    }
    for (const auto& [k, v] : ref) {
      const int* got = m.find(k.first, k.second);
      ASSERT_NE(got, nullptr);
      EXPECT_EQ(*got, v);
    }
    std::vector<std::tuple<Index, Index, int>> all;
    m.for_each([&](Index a, Index b, int v) { all.emplace_back(a, b, v); });
    std::sort(all.begin(), all.end());
    std::vector<std::tuple<Index, Index, int>> want;
    for (const auto& [k, v] : ref) want.emplace_back(k.first, k.second, v);
    EXPECT_EQ(all, want) << seed;
    // Emptied by deletions only, it finds nothing.
    for (const auto& [k, v] : ref) EXPECT_TRUE(m.erase(k.second, k.first));
    EXPECT_TRUE(m.empty());
    for (Index a = 0; a < vertices; ++a) EXPECT_FALSE(m.contains(a, (a + 1) % vertices));
  }
}

TEST(EdgeMap, LargeIdsAndTheGhostVertex) {
  EdgeMap<std::uint32_t> m;
  const Index ghost = static_cast<Index>(-2);
  m.set(ghost, 0, 7);
  m.set(0xFFFFFFFFu, ghost, 8);  // kNoIndex and the ghost: still not the empty key
  m.set(3, 0xFFFFFFFFu, 9);
  EXPECT_EQ(*m.find(0, ghost), 7u);
  EXPECT_EQ(*m.find(ghost, 0xFFFFFFFFu), 8u);
  EXPECT_EQ(*m.find(0xFFFFFFFFu, 3), 9u);
  EXPECT_EQ(m.size(), 3u);
}

}  // namespace
