// What the refinement loop knows about vertices and subsegments beyond the triangulation:
// each vertex's kind and, for a point on a segment, its input segment and that segment's
// input endpoints (§5.1: "the algorithm maintains, for every midpoint, a pointer to the two
// input points which are endpoints of the input segment containing the midpoint").
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/core/pslg.h"
#include "engine/refine/events.h"

namespace drlab::refine {

struct VertexInfo {
  VertexKind kind = VertexKind::Input;
  int input_segment = -1;  // the input segment a segment vertex lies on
  std::uint64_t step = 0;  // the event step that committed it
};

// A current segment of §2.3 ("the set of current segments, initialized as the input").
struct Subsegment {
  Index a = kNoIndex, b = kNoIndex;
  int input_segment = -1;
  // How often its lineage has been split: 0 for a whole input segment. The shell policy
  // (§4.1) uses it to tell a first split, a shell split and later midpoint splits apart,
  // and it doubles as §6.1's flag "still in the imaginary input" (stage < 2).
  std::uint8_t stage = 0;
  bool alive = true;
};

struct InputSegment {
  Index a = kNoIndex, b = kNoIndex;  // input vertex ids
  int marker = 0;
  int original = -1;                 // with --augment: the input segment this piece is on
};

// Everything a policy may look at; owned by the refinement loop.
struct RefineState {
  std::vector<VertexInfo> vertices;
  std::vector<Subsegment> subsegments;
  std::vector<InputSegment> input_segments;
  std::unordered_map<std::uint64_t, std::uint32_t> subsegment_of_edge;

  static std::uint64_t edge_key(Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
  }
  [[nodiscard]] int subsegment(Index a, Index b) const {
    const auto it = subsegment_of_edge.find(edge_key(a, b));
    return it == subsegment_of_edge.end() ? -1 : static_cast<int>(it->second);
  }
  // An endpoint of the (possibly augmented, Chapter IV) input the loop refines.
  [[nodiscard]] bool is_input_vertex(Index v) const {
    return vertices[v].kind == VertexKind::Input || vertices[v].kind == VertexKind::Augment;
  }
  // Both endpoints of input segments sa and sb, if they share one: the common vertex.
  [[nodiscard]] Index shared_input_endpoint(int sa, int sb) const {
    const InputSegment& s = input_segments[static_cast<std::size_t>(sa)];
    const InputSegment& t = input_segments[static_cast<std::size_t>(sb)];
    if (s.a == t.a || s.a == t.b) return s.a;
    if (s.b == t.a || s.b == t.b) return s.b;
    return kNoIndex;
  }
};

}  // namespace drlab::refine
