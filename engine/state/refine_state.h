// The vocabulary of Delaunay refinement that the policies and the loop share, below both
// (core ← kernel ← mesh ← state ← policies ← refine ← engines): what kind of point a vertex
// is, the current segments ("subsegments") and what the loop knows about each vertex beyond
// the triangulation: its kind and, for a point on a segment, its input segment and that
// segment's input endpoints (§5.1: "the algorithm maintains, for every midpoint, a pointer
// to the two input points which are endpoints of the input segment containing the
// midpoint").
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/enum_table.h"
#include "engine/core/pslg.h"
#include "engine/kernel/constructions.h"
#include "engine/mesh/edge_map.h"

namespace drlab::state {

// What a committed point is. §2.3 distinguishes midpoints from circumcenters; §6.1 adds
// off-center points on segments of the imaginary input ("not to be treated as a midpoint,
// even if it happens to be the midpoint of a segment"); Chapter IV adds augmenting points;
// Üngör's off-centers of triangles (engine/policies/steiner_offcenter.h) are OffCenter;
// Chew's algorithm pre-splits segments into pieces of uniform length before refining (its
// points are neither Chapter IV's augmenting points nor midpoints). SegmentOffCenter is
// §6.1's point on a segment, named so that "off-center" stays free for Üngör's off-centers
// of triangles.
enum class VertexKind : std::uint8_t { Input, Augment, Presplit, Midpoint, SegmentOffCenter, Circumcenter, OffCenter };

inline constexpr EnumName<VertexKind> kVertexKindNames[] = {
    {VertexKind::Input, "input"},
    {VertexKind::Augment, "augment"},
    {VertexKind::Presplit, "presplit"},
    {VertexKind::Midpoint, "midpoint"},
    {VertexKind::SegmentOffCenter, "segment-offcenter"},
    {VertexKind::Circumcenter, "circumcenter"},
    {VertexKind::OffCenter, "offcenter"},
};
constexpr std::string_view to_string(VertexKind k) { return name_of(kVertexKindNames, k); }

// 12 bytes: one per vertex of the run, so the second largest per-vertex record after the
// triangles' (the event step that committed a vertex, 8 bytes more, was kept here once and
// read by nothing; the event log has it).
struct VertexInfo {
  VertexKind kind = VertexKind::Input;
  int input_segment = -1;  // the input segment a segment vertex lies on
  // §6.1: the imaginary input segment a point on a segment lies on (when it was committed).
  int imaginary_segment = -1;
};

inline constexpr std::uint32_t kParamZero = 0, kParamOne = 1;  // RefineState::params' first two

// A current segment of §2.3 ("the set of current segments, initialized as the input").
struct Subsegment {
  Index a = kNoIndex, b = kNoIndex;
  int input_segment = -1;
  // How often its lineage has been split (0 for a whole input segment, saturating at 2):
  // the shell policy (§4.1) tells a first split, a shell split and later midpoint splits
  // apart by it.
  std::uint8_t stage = 0;
  // §6.1: this subsegment is a segment of the imaginary input — an input segment, or a
  // piece of one made by off-center splits only. A midpoint split "finishes" it: its halves
  // are no longer imaginary input segments.
  bool imaginary = true;
  bool alive = true;
  // Where a and b lie on the input segment, exactly: the parameters t0 (of a) and t1 (of b)
  // of the point A + t (B - A) of its input endpoints A, B (0 and 1 for a whole input
  // segment), as ids into RefineState::params (RefineState::param). A split point is computed
  // from them and the input endpoints, never from the rounded endpoints of the subsegment, so
  // that rounding does not accumulate with depth (kernel::point_on_segment). Ids, not the
  // rationals themselves: every whole input segment shares the two of 0 and 1, and the two
  // pieces of a split share their common end's, so a run keeps one GMP rational per split
  // rather than two per subsegment (50,000 input segments were 200,000 GMP allocations and
  // 8 MB before the first step; docs/performance.md).
  std::uint32_t t0 = kParamZero, t1 = kParamOne;
  // The imaginary input segment (RefineState::imaginary_segment) this subsegment lies on.
  int imaginary_segment = -1;
};

// A segment of §6.1's imaginary input: "initialized as the input, and occasionally modified
// by an augmenting procedure" — an off-center split of an imaginary input segment splits it
// in the imaginary input too, and the off-center point becomes an imaginary input point; a
// midpoint split does not split it ("rather it becomes finished"). Without off-center splits
// the imaginary input is the input (after Chapter IV's augmenting, the augmented input).
struct ImaginarySegment {
  Index a = kNoIndex, b = kNoIndex;  // imaginary input points (input or off-center vertices)
  int input_segment = -1;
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
  // §6.1's imaginary input, segment j: the input segment j for j < input_segments.size() (the
  // imaginary input is "initialized as the input", and they are not stored twice: 600 KB on
  // the 50,000-segment coastline, where no engine but the off-center ones ever splits one),
  // then the pieces off-center splits made, in split_imaginary_segments. Read through
  // imaginary_segment(j).
  std::vector<ImaginarySegment> split_imaginary_segments;
  mesh::EdgeMap<std::uint32_t> subsegment_of_edge;  // the current segments by edge (flat: mesh/edge_map.h)
  // The exact parameters of the subsegments' ends (Subsegment::t0, t1): 0 and 1 first.
  std::vector<kernel::SegmentParam> params{kernel::SegmentParam(0), kernel::SegmentParam(1)};
  // The triangulation's vertex coordinates (set by the engine before refining).
  const std::vector<Point2>* points = nullptr;

  [[nodiscard]] const kernel::SegmentParam& param(std::uint32_t id) const { return params[id]; }
  // The correctly rounded point at exact parameter t on input segment i.
  [[nodiscard]] Point2 point_on_input(int i, const kernel::SegmentParam& t) const {
    const InputSegment& in = input_segments[static_cast<std::size_t>(i)];
    return kernel::point_on_segment((*points)[in.a], (*points)[in.b], t);
  }
  [[nodiscard]] double input_length(int i) const {
    const InputSegment& in = input_segments[static_cast<std::size_t>(i)];
    const Point2& a = (*points)[in.a];
    const Point2& b = (*points)[in.b];
    return std::hypot(a.x - b.x, a.y - b.y);
  }

  [[nodiscard]] int subsegment(Index a, Index b) const {
    const std::uint32_t* it = subsegment_of_edge.find(a, b);
    return it == nullptr ? -1 : static_cast<int>(*it);
  }
  // Makes every input segment a current segment and an imaginary input segment (§2.3: "the
  // set of current segments, initialized as the input"; §6.1: the imaginary input likewise).
  void start_from_input_segments() {
    subsegments.clear();
    subsegment_of_edge.clear();
    split_imaginary_segments.clear();
    // Room for the splits of a quarter of them without growing: pages never written cost
    // nothing, and growth leaves the old array behind. The index is filled when reserved.
    const std::size_t n = input_segments.size();
    subsegments.reserve(n + n / 4 + 16);
    subsegment_of_edge.reserve(n + n / 8 + 16);
    for (std::size_t i = 0; i < input_segments.size(); ++i) {
      const InputSegment& in = input_segments[i];
      add_subsegment(in.a, in.b, static_cast<int>(i), 0, true, static_cast<int>(i));
    }
  }
  // Adds the current segment (a, b) on input segment `input_segment`; returns its id.
  std::uint32_t add_subsegment(Index a, Index b, int input_segment, std::uint8_t stage, bool imaginary,
                               int imaginary_segment, std::uint32_t t0 = kParamZero, std::uint32_t t1 = kParamOne) {
    const auto id = static_cast<std::uint32_t>(subsegments.size());
    subsegments.push_back({a, b, input_segment, stage, imaginary, true, t0, t1, imaginary_segment});
    subsegment_of_edge.set(a, b, id);
    return id;
  }
  // §2.3's split: the current segment s = (a, b) is retired and its two pieces (a, m) and
  // (m, b) become current segments, on the same input segment; m is at parameter t on it
  // (moved into params).
  // When the pieces stay imaginary input segments (an off-center split of an imaginary input
  // segment, §6.1), the imaginary input segment is split at m as well; otherwise they lie on
  // s's. Returns their ids.
  std::pair<std::uint32_t, std::uint32_t> split_subsegment(std::uint32_t s, Index m, std::uint8_t child_stage,
                                                           bool children_imaginary, kernel::SegmentParam t) {
    const Subsegment old = subsegments[s];
    const auto tm = static_cast<std::uint32_t>(params.size());
    params.push_back(std::move(t));
    subsegments[s].alive = false;
    subsegment_of_edge.erase(old.a, old.b);
    int left_imaginary = old.imaginary_segment, right_imaginary = old.imaginary_segment;
    if (children_imaginary && old.imaginary && old.imaginary_segment >= 0) {
      left_imaginary = static_cast<int>(imaginary_segment_count());
      split_imaginary_segments.push_back({old.a, m, old.input_segment});
      right_imaginary = static_cast<int>(imaginary_segment_count());
      split_imaginary_segments.push_back({m, old.b, old.input_segment});
    }
    const std::uint32_t left =
        add_subsegment(old.a, m, old.input_segment, child_stage, children_imaginary, left_imaginary, old.t0, tm);
    const std::uint32_t right =
        add_subsegment(m, old.b, old.input_segment, child_stage, children_imaginary, right_imaginary, tm, old.t1);
    return {left, right};
  }
  // Frees the current segments, the imaginary input and the parameters once refinement is
  // over (what is reported afterwards reads the vertices and the input segments only).
  void release_current_segments() {
    std::vector<Subsegment>().swap(subsegments);
    subsegment_of_edge.clear();
    std::vector<ImaginarySegment>().swap(split_imaginary_segments);
    std::vector<kernel::SegmentParam>().swap(params);
  }
  // Records what vertex v is (growing the table when v is new).
  void set_vertex(Index v, VertexKind kind, int input_segment, int imaginary_segment = -1) {
    if (vertices.size() <= v) vertices.resize(static_cast<std::size_t>(v) + 1);
    vertices[v] = {kind, input_segment, imaginary_segment};
  }
  // An endpoint of the (possibly augmented, Chapter IV) input the loop refines.
  [[nodiscard]] bool is_input_vertex(Index v) const {
    return vertices[v].kind == VertexKind::Input || vertices[v].kind == VertexKind::Augment;
  }
  // Segment j of the imaginary input (j < imaginary_segment_count()).
  [[nodiscard]] ImaginarySegment imaginary_segment(int j) const {
    const auto k = static_cast<std::size_t>(j);
    if (k < input_segments.size()) return {input_segments[k].a, input_segments[k].b, j};
    return split_imaginary_segments[k - input_segments.size()];
  }
  [[nodiscard]] std::size_t imaginary_segment_count() const {
    return input_segments.size() + split_imaginary_segments.size();
  }
  // The endpoint imaginary input segments sa and sb share, or kNoIndex.
  [[nodiscard]] Index shared_imaginary_endpoint(int sa, int sb) const {
    const ImaginarySegment s = imaginary_segment(sa);
    const ImaginarySegment t = imaginary_segment(sb);
    if (s.a == t.a || s.a == t.b) return s.a;
    if (s.b == t.a || s.b == t.b) return s.b;
    return kNoIndex;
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

}  // namespace drlab::state
