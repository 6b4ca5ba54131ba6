// The step Definition 2.5.1's lfs and Chapter VII's lfs_T share: given the candidate features
// about x with their exact squared distances, the smallest closed disc about x that meets
// two disjoint features. Sorted by distance (stable, so ties keep the caller's deterministic
// order), it is the distance of the first feature disjoint from some feature before it (any
// disjoint pair's larger distance is that of its later member); only features incident to
// one another are passed over, so this is O(k log k) for k candidates, not the k^2 of all
// pairs. The caller must have every feature within the answer among the candidates (its
// search window proves that).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace drlab::verify {

// `visited` holds (feature, squared distance) and is sorted here; returns the indices (k, i),
// k < i, of the pair found in the sorted order, or nothing when no two are disjoint.
template <class Feature, class Distance, class Disjoint>
std::optional<std::pair<std::size_t, std::size_t>> nearest_disjoint_pair(
    std::vector<std::pair<Feature, Distance>>& visited, const Disjoint& disjoint) {
  std::stable_sort(visited.begin(), visited.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  for (std::size_t i = 0; i < visited.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (disjoint(visited[k].first, visited[i].first)) return std::pair<std::size_t, std::size_t>(k, i);
    }
  }
  return std::nullopt;
}

}  // namespace drlab::verify
