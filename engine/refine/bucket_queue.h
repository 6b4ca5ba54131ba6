// The bad-triangle queue of `--order shortest-edge`: Triangle 1.6's (enqueuebadtriang). A
// triangle goes into the bucket of its squared shortest edge by half-powers of two (the
// binary exponent of l² doubled, plus one past √2), the bucket of the shortest edges is served
// first, and each bucket is first in, first out. The thesis leaves the order of (QUALITY) free
// (§2.3: "the heuristics involved ... are not relevant"); this one is why Triangle makes fewer
// points than a single FIFO: small triangles near the boundary are split before the large
// ones around them, whose circumcenters the small ones' points would otherwise crowd
// (drlab's measurement on the 50,000-vertex coastline: 137,742 triangles against FIFO's
// 144,604; docs/performance.md).
//
// Constant time per operation: entries live in one pool with a free list (no allocation
// once the pool has grown to the queue's largest size), buckets are intrusive lists, and the
// first nonempty bucket is found through a bitmap of 64-bit words.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

namespace drlab::refine {

template <class Entry>
class BucketQueue {
 public:
  // The bucket of a squared length l2 >= 0 (0 and subnormals share the lowest buckets).
  static int bucket_of(double l2) {
    if (!(l2 > 0)) return 0;
    int e = 0;
    const double m = std::frexp(l2, &e);  // l2 = m 2^e, m in [0.5, 1); e in [-1073, 1024]
    const int b = 2 * (e + kExponentBias) + (m > 0.7071067811865476 ? 1 : 0);
    return b < 0 ? 0 : (b >= kBuckets ? kBuckets - 1 : b);
  }

  void push(const Entry& e, double squared_length) {
    const int b = bucket_of(squared_length);
    std::uint32_t slot;
    if (free_ != kNone) {
      slot = free_;
      free_ = pool_[slot].next;
      pool_[slot] = {e, kNone};
    } else {
      slot = static_cast<std::uint32_t>(pool_.size());
      pool_.push_back({e, kNone});
    }
    if (tail_[b] == kNone) {
      head_[b] = slot;
      bits_[b >> 6] |= std::uint64_t{1} << (b & 63);
    } else {
      pool_[tail_[b]].next = slot;
    }
    tail_[b] = slot;
    if (b < lowest_) lowest_ = b;
    ++size_;
  }

  // The first entry of the lowest nonempty bucket; the queue must not be empty.
  Entry pop() {
    int b = lowest_;
    if (head_[b] == kNone) b = lowest_ = first_nonempty(b);
    const std::uint32_t slot = head_[b];
    const Entry e = pool_[slot].entry;
    head_[b] = pool_[slot].next;
    if (head_[b] == kNone) {
      tail_[b] = kNone;
      bits_[b >> 6] &= ~(std::uint64_t{1} << (b & 63));
    }
    pool_[slot].next = free_;
    free_ = slot;
    --size_;
    return e;
  }

  [[nodiscard]] bool empty() const { return size_ == 0; }
  void reserve(std::size_t n) { pool_.reserve(n); }

  // Drops every entry keep() rejects; the others keep their order (each bucket stays first
  // in, first out), so pop() returns the kept entries exactly as it would have. Returns how
  // many were dropped; their slots go to the free list.
  template <class Keep>
  std::size_t compact(Keep keep) {
    std::size_t dropped = 0;
    for (int w = 0; w < static_cast<int>(std::size(bits_)); ++w) {
      for (std::uint64_t word = bits_[w]; word != 0; word &= word - 1) {
        const int b = (w << 6) + std::countr_zero(word);
        std::uint32_t last = kNone;
        for (std::uint32_t slot = head_[b]; slot != kNone;) {
          const std::uint32_t next = pool_[slot].next;
          if (keep(pool_[slot].entry)) {
            last = slot;
          } else {
            if (last == kNone) {
              head_[b] = next;
            } else {
              pool_[last].next = next;
            }
            pool_[slot].next = free_;
            free_ = slot;
            ++dropped;
          }
          slot = next;
        }
        tail_[b] = last;
        if (last == kNone) bits_[w] &= ~(std::uint64_t{1} << (b & 63));
      }
    }
    size_ -= dropped;
    return dropped;
  }
  // Called before a push: when the pool is full, first drops what keep() rejects, and grows
  // it by half (not std::vector's doubling) only when that freed less than a quarter. A
  // queue whose entries go stale while they wait (a refinement's bad triangles, rewritten
  // by later insertions) then holds about its live entries instead of every entry ever
  // pushed and not yet popped; each compaction is paid for by the quarter of the pool's
  // pushes (or the half of its growth) before the next.
  template <class Keep>
  void make_room(Keep keep) {
    if (free_ != kNone || pool_.size() < pool_.capacity()) return;
    const std::size_t n = pool_.size();
    if (compact(keep) < n / 4) pool_.reserve(n + n / 2 + 64);
  }
  // Empties the queue and frees its pool.
  void release() {
    std::vector<Node>().swap(pool_);
    free_ = kNone;
    for (int b = 0; b < kBuckets; ++b) head_[b] = tail_[b] = kNone;
    for (auto& w : bits_) w = 0;
    lowest_ = kBuckets - 1;
    size_ = 0;
  }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  static constexpr int kExponentBias = 1080;  // frexp's exponents of squared doubles, made >= 0
  static constexpr int kBuckets = 2 * (1080 + 1030);
  static constexpr std::uint32_t kNone = 0xffffffffu;

  int first_nonempty(int from) const {
    for (int w = from >> 6; w < static_cast<int>(std::size(bits_)); ++w) {
      std::uint64_t word = bits_[w];
      if (w == (from >> 6)) word &= ~std::uint64_t{0} << (from & 63);
      if (word != 0) return (w << 6) + std::countr_zero(word);
    }
    return kBuckets - 1;  // unreachable while the queue is not empty
  }

  struct Node {
    Entry entry;
    std::uint32_t next;  // the next in its bucket, or in the free list
  };
  std::vector<Node> pool_;
  std::uint32_t free_ = kNone;
  std::uint32_t head_[kBuckets] = {};
  std::uint32_t tail_[kBuckets] = {};
  std::uint64_t bits_[(kBuckets + 63) / 64] = {};
  int lowest_ = kBuckets - 1;
  std::size_t size_ = 0;

 public:
  BucketQueue() {
    for (int b = 0; b < kBuckets; ++b) head_[b] = tail_[b] = kNone;
  }
};

}  // namespace drlab::refine
