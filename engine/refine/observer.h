// What the refinement loop reports about each operation, and who listens: the event sink
// (engine/refine/events.h: the log, or nothing) and the shrinking-subsegment tracker (the
// §2.4 diagnostics of run.json). The loop states facts — this point was committed on that
// subsegment for that reason, nearest to that vertex — and the observer builds the records,
// so event construction is not the loop's business and a NullSink run builds no event at all
// (every `if constexpr (Sink::kEnabled)` block compiles away).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernel/constructions.h"
#include "engine/policies/quality.h"
#include "engine/refine/events.h"
#include "engine/state/refine_state.h"

namespace drlab::refine {

// Every new minimum of the shortest subsegment over the run.
struct ShrinkRecord {
  std::uint64_t step;
  double length;
  int input_segment;
};

class ShrinkTracker {
 public:
  void observe(std::uint64_t step, double piece, int input_segment) {
    if (records_.empty() || piece < records_.back().length) records_.push_back({step, piece, input_segment});
  }
  [[nodiscard]] double shortest() const { return records_.empty() ? 0.0 : records_.back().length; }
  [[nodiscard]] const std::vector<ShrinkRecord>& records() const { return records_; }
  // run.json's engine_report.diagnostics: the shortest subsegment, samples of its history,
  // and the shrinking cycle of §2.4 when there is one (which input segments and vertices it
  // runs through and the shrink ratio per cycle).
  [[nodiscard]] nlohmann::json diagnostics(const state::RefineState& st) const;

 private:
  std::vector<ShrinkRecord> records_;
};

// A point placed on a subsegment: what the loop knows when it commits one.
struct SplitFacts {
  std::uint64_t step;
  Index vertex;
  Point2 p;  // as committed (split_edge may move a rounded point by an ulp)
  VertexKind kind;
  const state::Subsegment& sub;
  double radius;
  double shorter_piece;
  bool imaginary_split;     // §6.1: an off-center split of an imaginary input segment
  SplitCause cause;
  Index cause_vertex;       // Encroached: the encroaching vertex
  std::uint64_t cause_step; // Yield / NoYield: the circumcenter's step
  Index nearest;
  double nearest_distance;
  // The input segment the log names: the input file's (after a Chapter IV augmenter the loop
  // refines the augmented pieces, `sub.input_segment` indexing them; the log keeps naming the
  // input's own segment, as its `augment` operations do). -1: sub.input_segment.
  int logged_segment = -1;
};

// A point (QUALITY) proposed for a triangle, committed or not.
struct TrianglePointFacts {
  std::uint64_t step;
  Index vertex;  // kNoIndex when rejected
  Point2 p;
  const Index (&tri)[3];
  const policies::TriangleView& view;
  int bad_corner;  // the verdict's corner, -1: the smallest angle
  std::span<const std::uint32_t> encroached;
  Index nearest = kNoIndex;
  double nearest_distance = 0;
};

template <class Sink>
class RunObserver {
 public:
  explicit RunObserver(Sink& sink) : sink_(sink) {}

  void input_point(std::uint64_t step, Index v, const Point2& p) {
    if constexpr (Sink::kEnabled) {
      Event e;
      e.step = step;
      e.kind = EventKind::Input;
      e.id = v;
      e.p = p;
      sink_.record(e);
    }
  }

  // A point placed before refinement (an augmenting point of Chapter IV, Chew's pre-split):
  // no nearest neighbour is logged, and it does not count as a refinement split.
  void preprocessing_split(std::uint64_t step, Index v, const Point2& p, VertexKind kind, int input_segment, Index a,
                           Index b, double radius, SplitCause cause) {
    if constexpr (Sink::kEnabled) {
      Event e;
      e.step = step;
      e.kind = event_kind(kind);
      e.id = v;
      e.p = p;
      e.input_segment = input_segment;
      e.sub_a = a;
      e.sub_b = b;
      e.radius = radius;
      e.cause = cause;
      sink_.record(e);
    }
  }

  void split(const SplitFacts& f) {
    shrink_.observe(f.step, f.shorter_piece, f.sub.input_segment);
    if constexpr (Sink::kEnabled) {
      Event e;
      e.step = f.step;
      e.kind = event_kind(f.kind);
      e.id = f.vertex;
      e.p = f.p;
      e.input_segment = f.logged_segment >= 0 ? f.logged_segment : f.sub.input_segment;
      e.sub_a = f.sub.a;
      e.sub_b = f.sub.b;
      e.radius = f.radius;
      e.imaginary = f.imaginary_split;
      e.cause = f.cause;
      e.cause_vertex = f.cause_vertex;
      e.cause_step = f.cause_step;
      e.nearest = f.nearest;
      e.nearest_distance = f.nearest_distance;
      sink_.record(e);
    }
  }

  void triangle_point(const TrianglePointFacts& f, VertexKind kind, const state::RefineState& st) {
    if constexpr (Sink::kEnabled) {
      Event e = triangle_event(f, st);
      e.kind = event_kind(kind);
      e.nearest = f.nearest;
      e.nearest_distance = f.nearest_distance;
      sink_.record(e);
    }
  }

  void rejected(const TrianglePointFacts& f, RejectReason reason, const state::RefineState& st) {
    if constexpr (Sink::kEnabled) {
      Event e = triangle_event(f, st);
      e.kind = EventKind::Rejected;
      e.reject_reason = reason;
      sink_.record(e);
    }
  }

  [[nodiscard]] const ShrinkTracker& shrink() const { return shrink_; }

 private:
  // The event names the smallest angle and the edge opposite it (the shortest, decided
  // exactly), and also the angle that made the triangle bad when that is another one. Only the event log needs these angles,
  // so only it pays for the atan2s.
  static Event triangle_event(const TrianglePointFacts& f, const state::RefineState& st) {
    const policies::TriangleView& view = f.view;
    int k = view.shortest_edge_corner();
    // Among exactly equal shortest edges, the one whose angle made the triangle bad: the first
    // of a tie may be the one (QUALITY') skips, and the log must not name it as attacked.
    if (f.bad_corner >= 0 && f.bad_corner != k && view.compare_opposite_edges(f.bad_corner, k) == kernel::Sign::Zero) {
      k = f.bad_corner;
    }
    Event ev;
    ev.step = f.step;
    ev.id = f.vertex;
    ev.p = f.p;
    for (int i = 0; i < 3; ++i) ev.tri[i] = f.tri[i];
    ev.circumradius = kernel::distance(f.p, view.p[0]);
    ev.short_a = f.tri[(k + 1) % 3];
    ev.short_b = f.tri[(k + 2) % 3];
    ev.min_angle_deg = kernel::degrees(view.angle(k));
    const int corner = f.bad_corner;
    // Named apart when its edge is exactly longer than the shortest (so its angle is larger: the
    // smallest was skipped by (QUALITY')); an exact tie names an equally small angle already.
    if (corner >= 0 && corner != k && view.compare_opposite_edges(corner, k) == kernel::Sign::Positive) {
      ev.bad_a = f.tri[(corner + 1) % 3];
      ev.bad_b = f.tri[(corner + 2) % 3];
      ev.bad_angle_deg = kernel::degrees(view.angle(corner));
    }
    for (std::uint32_t s : f.encroached) ev.encroached.emplace_back(st.subsegments[s].a, st.subsegments[s].b);
    return ev;
  }

  Sink& sink_;
  ShrinkTracker shrink_;
};

}  // namespace drlab::refine
