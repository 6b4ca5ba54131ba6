// The bad-triangle queue of --order shortest-edge (engine/refine/bucket_queue.h): its order
// (lowest bucket first, first in first out within a bucket) and its compaction, which must
// drop exactly the entries it is told to and leave the others to be popped as they would
// have been.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/refine/bucket_queue.h"

namespace {

using drlab::refine::BucketQueue;

struct Entry {
  std::uint32_t id;
  std::uint16_t version;
};

TEST(BucketQueue, ShortestBucketFirstAndFifoWithinABucket) {
  BucketQueue<Entry> q;
  q.push({0, 0}, 4.0);
  q.push({1, 0}, 1.0);
  q.push({2, 0}, 4.1);  // the bucket of 4.0 (half-powers of two)
  q.push({3, 0}, 1.0);
  q.push({4, 0}, 0.25);
  std::vector<std::uint32_t> got;
  while (!q.empty()) got.push_back(q.pop().id);
  EXPECT_EQ(got, (std::vector<std::uint32_t>{4, 1, 3, 0, 2}));
}

// Random pushes, pops and "rewrites" (which make an id's queued entries stale): a queue that
// compacts whenever make_room lets it pops the same live entries in the same order as one that
// never compacts and skips the stale ones as it pops them, and it stays near the live size.
TEST(BucketQueue, CompactionKeepsTheLiveEntriesInOrderAndBoundsThePool) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    const std::uint32_t ids = 50 + seed * 37;
    std::vector<std::uint16_t> version(ids, 0);
    const auto live = [&](const Entry& e) { return version[e.id] == e.version; };
    BucketQueue<Entry> compacted, plain;
    // The live entries (those of an id's current version) the plain queue holds, per id.
    std::vector<std::size_t> live_of(ids, 0);
    std::size_t n_live = 0, max_live = 0, max_size = 0;
    std::vector<std::uint32_t> from_compacted, from_plain;
    const auto pop_live = [&](BucketQueue<Entry>& q, std::vector<std::uint32_t>& out) {
      while (!q.empty()) {
        const Entry e = q.pop();
        if (live(e)) {
          out.push_back(e.id);
          return true;
        }
      }
      return false;
    };
    for (int step = 0; step < 20000; ++step) {
      const std::uint32_t r = rng() % 10;
      if (r < 5) {
        const std::uint32_t id = rng() % ids;
        const double l2 = std::ldexp(1.0 + (rng() % 8) / 8.0, static_cast<int>(rng() % 6));
        compacted.make_room(live);
        compacted.push({id, version[id]}, l2);
        plain.push({id, version[id]}, l2);
        ++live_of[id];
        ++n_live;
      } else if (r < 8) {
        const std::uint32_t id = rng() % ids;
        ++version[id];  // every queued entry of this id goes stale
        n_live -= live_of[id];
        live_of[id] = 0;
      } else {
        pop_live(compacted, from_compacted);
        if (pop_live(plain, from_plain)) {
          --live_of[from_plain.back()];
          --n_live;
        }
      }
      max_live = std::max(max_live, n_live);
      max_size = std::max(max_size, compacted.size());
      ASSERT_EQ(from_compacted, from_plain) << "seed " << seed << " step " << step;
    }
    while (!plain.empty() || !compacted.empty()) {
      pop_live(compacted, from_compacted);
      pop_live(plain, from_plain);
    }
    EXPECT_EQ(from_compacted, from_plain) << "seed " << seed;
    // Compaction happens when the pool is full and grows it by half only when less than a
    // quarter was stale: the pool never holds much more than twice the live entries.
    EXPECT_LE(max_size, 2 * max_live + 200) << "seed " << seed;
  }
}

TEST(BucketQueue, CompactReturnsHowManyItDropped) {
  BucketQueue<Entry> q;
  for (std::uint32_t i = 0; i < 100; ++i) q.push({i, 0}, static_cast<double>(1 + i % 7));
  EXPECT_EQ(q.compact([](const Entry& e) { return e.id % 3 != 0; }), 34u);
  EXPECT_EQ(q.size(), 66u);
  std::size_t n = 0;
  while (!q.empty()) {
    EXPECT_NE(q.pop().id % 3, 0u);
    ++n;
  }
  EXPECT_EQ(n, 66u);
}

}  // namespace
