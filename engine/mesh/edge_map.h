// A map from undirected edges (two vertex ids) to small values, flat: open addressing with
// linear probing in one array of keys and one of values, no node per entry. It replaced the
// node-based std::unordered_map<uint64_t, ...> of the triangulation's constraint markers and of
// the refinement's subsegment-of-edge index: those cost about 40 bytes an entry (a 24-byte
// node, the allocator's header and a bucket pointer), this one 12 bytes a slot at a load of
// 1/2 to 3/4, so 16 to 24 an entry (on the 200,000-vertex coastline the two maps were 15 MB of
// the run's peak; docs/performance.md). The capacity is any size, not a power of two (a slot's
// home is the hash scaled to the capacity), so growth is by half rather than doubling.
//
// Deletion shifts the following entries of the probe run back (no tombstones), so a lookup
// never scans further than the run its key is in. Iteration (for_each) visits slots in table
// order, which depends on the history of insertions and deletions: callers whose output
// depends on the order sort first (Triangulation::to_mesh).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::mesh {

template <class V>
class EdgeMap {
 public:
  // The key of edge ab (the same for ba).
  static std::uint64_t key(Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
  }
  static Index key_from(std::uint64_t k) { return static_cast<Index>(k >> 32); }
  static Index key_to(std::uint64_t k) { return static_cast<Index>(k & 0xFFFFFFFFU); }

  [[nodiscard]] const V* find(Index a, Index b) const {
    const std::size_t i = slot_of(key(a, b));
    return i == kNotFound ? nullptr : &values_[i];
  }
  [[nodiscard]] bool contains(Index a, Index b) const { return find(a, b) != nullptr; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }

  // Inserts edge ab with value v, or sets its value when it is there already.
  void set(Index a, Index b, V v) {
    const std::uint64_t k = key(a, b);
    if (keys_.empty() || 4 * (size_ + 1) > 3 * keys_.size()) grow(size_ + 1);
    std::size_t i = home(k);
    while (keys_[i] != kEmpty) {
      if (keys_[i] == k) {
        values_[i] = v;
        return;
      }
      i = next(i);
    }
    keys_[i] = k;
    values_[i] = v;
    ++size_;
  }

  // Removes edge ab; false when it is not there.
  bool erase(Index a, Index b) {
    std::size_t i = slot_of(key(a, b));
    if (i == kNotFound) return false;
    // Backward shift: move back every later entry of the run that may live at i (its home is
    // not cyclically inside (i, j]), so that no lookup meets a gap before its key.
    for (std::size_t j = next(i); keys_[j] != kEmpty; j = next(j)) {
      const std::size_t h = home(keys_[j]);
      const std::size_t from_home = (j + keys_.size() - h) % keys_.size();
      const std::size_t from_gap = (j + keys_.size() - i) % keys_.size();
      if (from_home >= from_gap) {
        keys_[i] = keys_[j];
        values_[i] = values_[j];
        i = j;
      }
    }
    keys_[i] = kEmpty;
    --size_;
    return true;
  }

  // Room for n entries without rehashing.
  void reserve(std::size_t n) {
    if (4 * n > 3 * keys_.size()) rehash(n + n / 3 + 1);
  }
  void clear() {
    std::vector<std::uint64_t>().swap(keys_);
    std::vector<V>().swap(values_);
    size_ = 0;
  }

  // f(a, b, value) for every entry, a < b, in table order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (keys_[i] != kEmpty) f(key_from(keys_[i]), key_to(keys_[i]), values_[i]);
    }
  }

 private:
  // No edge has this key: it would join vertex 0xFFFFFFFF to itself.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::size_t kNotFound = ~std::size_t{0};

  // Fibonacci hashing; its high 32 bits scaled to the capacity (which stays below 2^32).
  [[nodiscard]] std::size_t home(std::uint64_t k) const {
    const std::uint64_t h = (k * 0x9E3779B97F4A7C15ULL) >> 32;
    return static_cast<std::size_t>((h * keys_.size()) >> 32);
  }
  [[nodiscard]] std::size_t next(std::size_t i) const { return i + 1 == keys_.size() ? 0 : i + 1; }
  [[nodiscard]] std::size_t slot_of(std::uint64_t k) const {
    if (keys_.empty()) return kNotFound;
    for (std::size_t i = home(k); keys_[i] != kEmpty; i = next(i)) {
      if (keys_[i] == k) return i;
    }
    return kNotFound;
  }
  void grow(std::size_t n) {
    const std::size_t by_half = keys_.size() + keys_.size() / 2;
    const std::size_t needed = n + n / 3 + 1;
    rehash(std::max<std::size_t>({by_half, needed, 16}));
  }
  void rehash(std::size_t capacity) {
    std::vector<std::uint64_t> old_keys(capacity, kEmpty);
    std::vector<V> old_values(capacity);
    old_keys.swap(keys_);
    old_values.swap(values_);
    for (std::size_t j = 0; j < old_keys.size(); ++j) {
      if (old_keys[j] == kEmpty) continue;
      std::size_t i = home(old_keys[j]);
      while (keys_[i] != kEmpty) i = next(i);
      keys_[i] = old_keys[j];
      values_[i] = old_values[j];
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<V> values_;
  std::size_t size_ = 0;
};

}  // namespace drlab::mesh
