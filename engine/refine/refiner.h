// The one refinement loop. Every engine of the Delaunay Refinement family (§2.3, §4.1,
// §5.1, §6.1, §6.2) is this loop with four policies — how a segment is split
// (engine/policies/split_*.h), which triangles are bad (quality_*.h), which point a bad
// triangle proposes (steiner_*.h), what an encroached segment makes of that point
// (encroachment.h) — and an observer of what it does (engine/refine/observer.h: the event
// log, which costs nothing when unused, and the shrinking-subsegment diagnostics); no engine
// copies it. Each step returns how the run must end if it must (the precision floor is a
// value returned by the step that hits it, never a flag left for later).
//
// Representation and why it is faithful. The thesis's mesh is the Delaunay triangulation
// of the committed points over the convex hull Ω, with the current segments kept beside
// it. We keep one triangulation of the whole hull in which the current segments are
// constrained edges (holes and exterior are only flagged, never deleted, so a point across a
// hole still counts). A current segment s = ab is then encroached by *some* committed point
// if and only if an apex of a triangle beside it lies in its diametral disc (open or closed,
// the encroachment policy's choice, kernel::DiametralDisc), in the following sense: (1) an
// encroaching apex is an encroaching committed point; (2) if no current segment has an
// encroaching apex, every constrained edge has both opposite angles below π/2 (closed disc)
// or at most π/2 (open disc) and so is locally Delaunay, every other edge is locally Delaunay
// by construction, so the triangulation is Delaunay; and each segment, a Delaunay edge whose
// opposite angles are so bounded, has an empty diametral disc of the same kind (on each side
// the half-disc lies inside the circumcircle of the triangle there, and that circumcircle is
// empty). So (CONFORMALITY) always splits a truly encroached
// segment and stops exactly when none is encroached; which encroached segment goes first is
// the thesis's free choice (§2.3: "the heuristics involved ... are not relevant"), here FIFO.
// During (QUALITY) the triangulation is Delaunay, and a circumcenter p encroaches segment
// ab only if p lies in the circumcircle of a triangle beside ab (the half of the diametral
// disc on the apex's side lies inside that circumcircle when the apex angle is acute), so
// all segments p encroaches are found among the edges of p's Bowyer–Watson conflict
// region, searched across constrained edges. Such a p is not committed (and a p that
// encroaches nothing lies in the domain, by the argument of Claim 2.3.1 applied to each
// segment), and inserting a p that encroaches nothing flips no constrained edge, so the
// constrained insertion equals the unconstrained one.
//
// Chew's first algorithm (§1.2; engine/policies/encroachment_chew.h) is this loop with an
// encroachment policy under which nothing encroaches: (CONFORMALITY) never runs, every
// circumcenter is committed into the constrained Delaunay triangulation, and the argument
// above that a committed point lies in the domain is replaced by Chew's lemma; a circumcenter
// its triangle does not reach (beyond a segment) is counted (kReportHidden), committed when
// it lies in the domain and rejected otherwise, on a segment included (RejectReason::OnSegment).
//
// Budgets: every run ends with a status (engine/core/status.h): ok, budget-exhausted
// (--max-steiner, --time-limit), interrupted (a signal, engine/core/interrupt.h) or precision-floor (a new point would coincide with, or land
// within a few units in the last place of, an existing point, or a split would fold the
// mesh).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/interrupt.h"
#include "engine/core/status.h"
#include "engine/kernel/constructions.h"
#include "engine/kernel/predicates.h"
#include "engine/mesh/triangulation.h"
#include "engine/policies/encroachment.h"
#include "engine/policies/quality.h"
#include "engine/policies/split.h"
#include "engine/refine/bucket_queue.h"
#include "engine/refine/events.h"
#include "engine/refine/observer.h"
#include "engine/state/refine_state.h"

namespace drlab::refine {

using state::RefineState;
using state::Subsegment;

enum class BadOrder { Fifo, Lifo, WorstFirst, ShortestEdge };
inline constexpr EnumName<BadOrder> kBadOrderNames[] = {{BadOrder::Fifo, "fifo"},
                                                        {BadOrder::Lifo, "lifo"},
                                                        {BadOrder::WorstFirst, "worst-first"},
                                                        {BadOrder::ShortestEdge, "shortest-edge"}};

// A snapshot for progress reports on long runs (`drlab mesh --progress`).
struct RefineProgress {
  std::uint64_t steps = 0;
  std::size_t vertices = 0;
  std::size_t queued_splits = 0;     // encroached subsegments waiting for (CONFORMALITY)
  std::size_t queued_triangles = 0;  // bad triangles waiting for (QUALITY), stale ones included
  double shortest_subsegment = 0;    // 0 before the first split
  double elapsed_s = 0;
};

struct RefineOptions {
  std::uint64_t max_steiner = 1000000;
  double time_limit_s = 60;
  BadOrder order = BadOrder::Fifo;  // EngineOptions::order
  // (QUALITY): when a circumcenter encroaches several current segments, split all of them
  // (Ruppert) or only the first found.
  bool split_all_encroached = true;
  // The queue of bad triangles drops entries that went stale (Refiner::live) when it would
  // otherwise grow, once it holds this many; SIZE_MAX: never. No step depends on it.
  std::size_t queue_compaction_from = 4096;
  // Units in the last place below which a new point is "closer to an existing point than
  // the coordinates can resolve".
  double precision_floor_ulps = 8;
  // Called about every progress_interval_s seconds of the run when set (never otherwise).
  std::function<void(const RefineProgress&)> progress;
  double progress_interval_s = 1.0;
};

// What a precision floor could not resolve, as numbers (run.json's "precision_floor"):
// the length of the subsegment being split (or, for a triangle's point, the triangle's
// shortest edge) and, when the new point was placed, its distance to the nearest vertex.
struct FloorFacts {
  std::string_view what;  // "split" or "circumcenter"
  double length = 0;
  double nearest_distance = -1;  // -1: the point was not placed
};

// Why a run stopped before its termination condition.
struct Stop {
  RunStatus status;
  std::string detail;
  FloorFacts floor{};
};

struct RefineStatus {
  RunStatus status = RunStatus::Ok;
  std::string detail;
  std::uint64_t steps = 0;
  FloorFacts floor{};  // set when status is precision-floor
};

template <class Split, class Quality, class Steiner, class Encroach, class Sink>
class Refiner {
 public:
  Refiner(mesh::Triangulation& tri, RefineState& state, Split split, Quality quality, Steiner steiner,
          Encroach encroach, RunObserver<Sink>& observer, RefineOptions options)
      : tri_(tri),
        st_(state),
        split_(split),
        quality_(quality),
        steiner_(steiner),
        encroach_(encroach),
        obs_(observer),
        opt_(options),
        fifo_compact_at_(options.queue_compaction_from) {}

  // Runs (CONFORMALITY) before (QUALITY) until neither applies or a budget ends the run.
  // `last_step` is the step of the last event before refinement (the input points').
  RefineStatus run(std::uint64_t last_step) {
    step_ = last_step;
    t0_ = std::chrono::steady_clock::now();
    steiner_at_start_ = st_.vertices.size();
    // The first pass below queues every bad triangle of the starting triangulation, so the
    // queue's array would grow through all its sizes up to about that many at once, each
    // growth leaving the previous array behind as a hole (6 MB of holes in the heap at the
    // end of the 200,000-vertex coastline's loop); room for one entry per slot is reserved
    // instead (address space: what is never written is never resident).
    if (opt_.order == BadOrder::ShortestEdge) bad_buckets_.reserve(tri_.tri_slots());
    if (opt_.order == BadOrder::WorstFirst) bad_heap_.reserve(tri_.tri_slots());
    for (std::uint32_t s = 0; s < st_.subsegments.size(); ++s) check_subsegment(s);
    for (mesh::TriId t = 0; t < tri_.tri_slots(); ++t) consider_triangle(t);
    RefineStatus status;
    double next_progress = opt_.progress_interval_s;
    for (std::uint64_t iter = 0;; ++iter) {
      if ((iter & 63) == 0) {
        const double t = elapsed();
        if (t > opt_.time_limit_s) {
          status = {RunStatus::BudgetExhausted, "time limit of " + std::to_string(opt_.time_limit_s) + " s reached"};
          break;
        }
        if (opt_.progress && t >= next_progress) {
          opt_.progress({step_, st_.vertices.size(), encroached_.size(),
                         bad_size(),
                         obs_.shrink().shortest(), t});
          next_progress = t + opt_.progress_interval_s;
        }
      }
      if (interrupt_requested()) {
        status = {RunStatus::Interrupted, "interrupted by signal " + std::to_string(interrupt_signal()) + " after " +
                                              std::to_string(st_.vertices.size() - steiner_at_start_) + " Steiner points"};
        break;
      }
      if (st_.vertices.size() - steiner_at_start_ >= opt_.max_steiner) {
        status = {RunStatus::BudgetExhausted, "Steiner point limit of " + std::to_string(opt_.max_steiner) + " reached"};
        break;
      }
      std::optional<Stop> stop;
      if (!encroached_.empty()) {
        stop = conformality_step();
      } else if (!bad_empty()) {
        stop = quality_step();
      } else {
        break;
      }
      if (stop) {
        status = {stop->status, std::move(stop->detail), 0, stop->floor};
        break;
      }
    }
    status.steps = step_;
    return status;
  }

  // Frees the queues and scratch space of run() (the counts stay); run() must not be called again.
  void release_work() {
    std::deque<PendingSplit>().swap(encroached_);
    std::deque<BadEntry>().swap(bad_fifo_);
    std::vector<HeapEntry>().swap(bad_heap_);
    bad_buckets_.release();
    for (auto* v : {&touched_copy_, &fan_, &stack_, &visited_, &near_visit_}) std::vector<mesh::TriId>().swap(*v);
    std::vector<std::uint32_t>().swap(found_);
    std::vector<policies::EncroachedSegment>().swap(found_segments_);
  }

  [[nodiscard]] std::uint64_t rejected_count() const { return rejected_; }
  // Rejected circumcenters by reason (indexed by RejectReason).
  [[nodiscard]] std::uint64_t rejected_count(RejectReason r) const { return rejected_by_[static_cast<int>(r)]; }
  // Encroachment policies with kReportHidden (chew): circumcenters committed although their
  // triangle is not in their constrained conflict region (see encroachment_chew.h).
  [[nodiscard]] std::uint64_t hidden_committed_count() const { return hidden_committed_; }

 private:
  struct PendingSplit {
    std::uint32_t sub;
    SplitCause cause;
    Index by;                 // Encroached: the encroaching vertex
    std::uint64_t cause_step; // Yield: the rejected circumcenter's step
  };
  // A queued bad triangle: its slot and the slot's version when it was queued (8 bytes: the
  // queue of a coarse input's refinement holds most of its triangles at once -- a million
  // entries on the 200,000-vertex coastline). The triangulation rewrites slots (flips,
  // splits), bumps each rewritten slot's version (mesh::Tri::version) and reports the slot in
  // last_touched(), where after_insertion() queues the new triangle if it is bad, so an entry
  // whose version is no longer the slot's is stale. (The versions were a per-slot array of the
  // refiner's, bumped there for the same slots; in the record's padding they cost nothing.)
  // (A 16-bit version wraps after 65,536 rewrites of one slot while an entry waits; the entry
  // then names a live triangle, which quality_step assesses again before it attacks it, so the
  // wrap can reorder the queue, never attack a good triangle.)
  struct BadEntry {
    mesh::TriId tri;
    std::uint16_t version;
  };
  struct HeapEntry {  // worst-first
    BadEntry e;
    double key;          // smallest angle
    std::uint64_t order; // insertion order, for deterministic ties
    bool operator<(const HeapEntry& o) const {  // std::push_heap: largest first
      if (key != o.key) return key > o.key;
      return order > o.order;
    }
  };

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  static Stop floor(std::string detail, FloorFacts facts) {
    return {RunStatus::PrecisionFloor, std::move(detail), facts};
  }
  static double shortest_edge(const Point2 (&p)[3]) {
    return std::min({kernel::distance(p[0], p[1]), kernel::distance(p[1], p[2]), kernel::distance(p[2], p[0])});
  }

  // --- encroachment -----------------------------------------------------------------
  // An apex beside subsegment s inside its diametral disc (the policy's), or kNoIndex.
  Index encroacher(const Subsegment& s) const {
    mesh::TriId left = mesh::kNoTri, right = mesh::kNoTri;
    if (!tri_.triangles_beside(s.a, s.b, left, right)) return kNoIndex;
    const Point2& a = tri_.point(s.a);
    const Point2& b = tri_.point(s.b);
    for (mesh::TriId t : {left, right}) {
      const mesh::Tri& tr = tri_.tri(t);
      for (Index v : tr.v) {
        if (v == s.a || v == s.b || v == mesh::kGhost) continue;
        if (encroach_.encroaches(tri_.point(v), a, b)) return v;
      }
    }
    return kNoIndex;
  }

  void check_subsegment(std::uint32_t s) {
    const Subsegment& sub = st_.subsegments[s];
    if (!sub.alive) return;
    const Index by = encroacher(sub);
    if (by != kNoIndex) encroached_.push_back({s, SplitCause::Encroached, by, 0});
  }

  // --- bad triangles -----------------------------------------------------------------
  std::size_t bad_size() const {
    switch (opt_.order) {
      case BadOrder::WorstFirst: return bad_heap_.size();
      case BadOrder::ShortestEdge: return bad_buckets_.size();
      default: return bad_fifo_.size();
    }
  }
  bool bad_empty() const { return bad_size() == 0; }

  void consider_triangle(mesh::TriId t) {
    const mesh::Tri& tr = tri_.tri(t);
    if (tr.is_ghost() || tr.outside) return;
    Point2 p[3] = {tri_.point(tr.v[0]), tri_.point(tr.v[1]), tri_.point(tr.v[2])};
    const auto view = policies::TriangleView::make(tr.v, p);
    if (!quality_.assess(st_, view).bad) return;
    const BadEntry e{t, tr.version};
    const auto is_live = [this](const BadEntry& x) { return live(x); };
    if (opt_.order == BadOrder::WorstFirst) {
      if (bad_heap_.size() == bad_heap_.capacity() && bad_heap_.size() >= opt_.queue_compaction_from) {
        // Which entries are popped, and in which order, does not depend on the heap's layout:
        // (key, order) is a strict total order. As BucketQueue::make_room: grown by half
        // when the compaction freed less than a quarter, so that it is amortised.
        const std::size_t n = bad_heap_.size();
        std::erase_if(bad_heap_, [this](const HeapEntry& x) { return !live(x.e); });
        std::make_heap(bad_heap_.begin(), bad_heap_.end());
        if (bad_heap_.size() > n - n / 4) bad_heap_.reserve(n + n / 2);
      }
      bad_heap_.push_back({e, view.min_angle(), bad_counter_++});  // only this order needs the angle itself
      std::push_heap(bad_heap_.begin(), bad_heap_.end());
    } else if (opt_.order == BadOrder::ShortestEdge) {
      if (bad_buckets_.size() >= opt_.queue_compaction_from) bad_buckets_.make_room(is_live);
      bad_buckets_.push(e, std::min({kernel::squared_distance(p[0], p[1]), kernel::squared_distance(p[1], p[2]),
                                     kernel::squared_distance(p[2], p[0])}));
    } else {
      if (bad_fifo_.size() >= fifo_compact_at_) {
        std::erase_if(bad_fifo_, [this](const BadEntry& x) { return !live(x); });  // keeps the order
        fifo_compact_at_ = std::max(2 * bad_fifo_.size(), opt_.queue_compaction_from);
      }
      bad_fifo_.push_back(e);
    }
  }

  // Whether pop_bad would attack a queued entry's triangle: the slot has not been rewritten
  // since the entry was queued (its version is the slot's) and is in the domain. An entry that
  // is not live never becomes live again (a rewritten slot's version only grows, up to the
  // 16-bit wrap described at BadEntry), so the queues drop such entries when they would
  // otherwise grow (consider_triangle) rather than keep them until they are popped: on the
  // 50,000-vertex coastline most of the entries ever queued were stale by the time they were
  // popped (the bucket queue's pool was 4.7 MB, the largest part of the run's peak after the
  // triangles; docs/performance.md). Dropping an entry that pop_bad would skip changes no
  // step of the run.
  [[nodiscard]] bool live(const BadEntry& e) const {
    const mesh::Tri& tr = tri_.tri(e.tri);
    return tr.version == e.version && !tr.outside;
  }

  bool pop_bad(BadEntry& e) {
    if (opt_.order == BadOrder::ShortestEdge) {
      e = bad_buckets_.pop();
    } else if (opt_.order == BadOrder::WorstFirst) {
      std::pop_heap(bad_heap_.begin(), bad_heap_.end());
      e = bad_heap_.back().e;
      bad_heap_.pop_back();
    } else if (opt_.order == BadOrder::Lifo) {
      e = bad_fifo_.back();
      bad_fifo_.pop_back();
    } else {
      e = bad_fifo_.front();
      bad_fifo_.pop_front();
    }
    return live(e);
  }

  // After an insertion: re-examine what changed. A constrained edge of a touched triangle
  // is queued when an apex on either side encroaches it (what check_subsegment decides,
  // read off the two triangles at hand instead of looking the edge up again).
  void after_insertion() {
    touched_copy_ = tri_.last_touched();
    for (mesh::TriId t : touched_copy_) {
      const mesh::Tri& tr = tri_.tri(t);
      for (int i = 0; i < 3; ++i) {
        if (!tr.is_constrained(i)) continue;
        const Index a = tr.v[mesh::next3(i)], b = tr.v[mesh::prev3(i)];
        const Point2& pa = tri_.point(a);
        const Point2& pb = tri_.point(b);
        const Index other = tri_.apex_across(t, i);
        const bool encroached = (tr.v[i] != mesh::kGhost && encroach_.encroaches(tri_.point(tr.v[i]), pa, pb)) ||
                                (other != mesh::kGhost && encroach_.encroaches(tri_.point(other), pa, pb));
        if (!encroached) continue;
        const int s = st_.subsegment(a, b);
        // The queued encroacher is only a hint: conformality_step looks it up again.
        if (s >= 0) encroached_.push_back({static_cast<std::uint32_t>(s), SplitCause::Encroached, kNoIndex, 0});
      }
      consider_triangle(t);
    }
  }

  // The nearest other vertex to v, as the event log states it (docs/events.md: the insertion
  // radius of §2.5, and what drlab verify's replay recomputes). Chosen by exact distance
  // comparison, the smaller id among equally near ones: a circumcenter is all but equidistant
  // from its triangle's corners, and rounded distances would make the choice among them a
  // rounding accident.
  //
  // A nearest neighbour is a Delaunay neighbour: for u nearest to v, the closed disc with
  // diameter vu holds no other vertex (one there would be nearer than u, the angle it sees vu
  // under being at least 90°), so vu is an edge of every Delaunay triangulation, ties included.
  // When the triangulation is Delaunay (`delaunay`: the conforming engines after committing a
  // circumcenter while no segment is encroached, see the policy's kDelaunayWhenNoneEncroached)
  // the fan of v is therefore enough. Otherwise it is only constrained Delaunay: while a
  // subsegment is encroached (before (CONFORMALITY) has split it, so after every split), and
  // always for miller and chew, a nearer vertex can hide behind a constrained edge, outside v's
  // fan (verify's replay found such logs). The fan's nearest then only bounds the distance d;
  // the search visits every triangle that meets the closed disc of radius d about v, crossing
  // constrained edges too (the triangles meeting a disc form a connected set inside the hull),
  // and takes the exact nearest of their corners. (The disc walk was a fifth of a ruppert run
  // on the 50,000-vertex coastline when made after every insertion.)
  std::pair<Index, double> nearest_neighbour(Index v, bool delaunay = false) {
    tri_.triangles_around(v, fan_);
    const Point2& pv = tri_.point(v);
    Index best = kNoIndex;
    const auto consider = [&](Index u) {
      if (u == v || u == mesh::kGhost || u == best) return;
      if (best == kNoIndex) {
        best = u;
        return;
      }
      const kernel::Sign s = kernel::compare_distance(pv, tri_.point(u), tri_.point(best));
      if (s == kernel::Sign::Negative || (s == kernel::Sign::Zero && u < best)) best = u;
    };
    for (mesh::TriId t : fan_) {
      for (Index u : tri_.tri(t).v) consider(u);
    }
    if (best == kNoIndex) return {kNoIndex, std::numeric_limits<double>::infinity()};
    if (delaunay) return {best, kernel::distance(tri_.point(best), pv)};
    // Candidates only (the choice above is exact): an edge is crossed when its distance from
    // v, in doubles, is within a relative 1e-9 of d. Distances by hypot, not squares: near the
    // precision floor (ping-pong halves down to 1e-307) squared lengths underflow to 0, and a
    // reach of 0 that every edge meets made the walk visit the whole mesh after every split
    // (ping-pong took 16 s instead of 0.2 s).
    const double reach = kernel::distance(tri_.point(best), pv) * (1 + 1e-9);
    const auto edge_meets_disc = [&](const Point2& a, const Point2& b) {
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      double t = len2 > 0 ? ((pv.x - a.x) * dx + (pv.y - a.y) * dy) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      return std::hypot(a.x + t * dx - pv.x, a.y + t * dy - pv.y) <= reach;
    };
    near_visit_.assign(fan_.begin(), fan_.end());
    for (std::size_t k = 0; k < near_visit_.size(); ++k) {
      const mesh::Tri& tr = tri_.tri(near_visit_[k]);
      for (int i = 0; i < 3; ++i) {
        const Index a = tr.v[(i + 1) % 3], b = tr.v[(i + 2) % 3];
        if (a == mesh::kGhost || b == mesh::kGhost) continue;
        const mesh::TriId u = tr.n[i];
        if (tri_.tri(u).is_ghost() || std::find(near_visit_.begin(), near_visit_.end(), u) != near_visit_.end()) continue;
        if (!edge_meets_disc(tri_.point(a), tri_.point(b))) continue;
        near_visit_.push_back(u);
        for (Index w : tri_.tri(u).v) consider(w);
      }
    }
    return {best, kernel::distance(tri_.point(best), pv)};
  }

  // d within precision_floor_ulps ulps of p's coordinates, or -- near the origin, where ulps
  // shrink without limit -- within precision_floor_ulps times the least normal double: past
  // that the neighbourhood's coordinates are subnormal, with fewer than 53 significant bits,
  // and rounding rather than the algorithm decides what happens. (A cycle around an input
  // point at the origin, Figure 7's recursion, halves down to there: with the floor at the
  // least subnormal ulp instead, ruppert's cycle ran on to 1e-321 and ended `ok` because
  // 8-bit midpoints no longer encroached, which is not the thesis's algorithm terminating.)
  bool below_precision_floor(const Point2& p, double d) const {
    constexpr double kEps = std::numeric_limits<double>::epsilon();
    const double scale = std::max({std::fabs(p.x), std::fabs(p.y), std::numeric_limits<double>::min() / kEps});
    return d <= opt_.precision_floor_ulps * kEps * scale;
  }

  // --- (CONFORMALITY) ----------------------------------------------------------------
  std::optional<Stop> conformality_step() {
    const PendingSplit job = encroached_.front();
    encroached_.pop_front();
    const Subsegment& sub = st_.subsegments[job.sub];
    if (!sub.alive) return std::nullopt;
    Index by = job.by;
    if (job.cause == SplitCause::Encroached) {
      // Re-check: the encroaching point may have been separated from s since it was queued.
      by = encroacher(sub);
      if (by == kNoIndex) return std::nullopt;
    }
    return split_subsegment(job.sub, job.cause, by, job.cause_step);
  }

  std::optional<Stop> split_subsegment(std::uint32_t s, SplitCause cause, Index by, std::uint64_t cause_step) {
    const Subsegment sub = st_.subsegments[s];
    const Point2 a = tri_.point(sub.a), b = tri_.point(sub.b);
    const policies::SplitChoice choice = split_.choose(st_, sub, a, b);
    if (choice.p == a || choice.p == b) {
      return floor("split point of subsegment " + std::to_string(sub.a) + "-" + std::to_string(sub.b) +
                   " coincides with an endpoint (length " + fmt(kernel::distance(a, b)) + ")",
                   {"split", kernel::distance(a, b)});
    }
    const mesh::InsertResult r = tri_.split_edge(sub.a, sub.b, choice.p);
    if (!r.inserted && r.vertex != kNoIndex) {
      // The rounded split point is an existing vertex (one less than an ulp off the segment,
      // inside its span): §2.3's split cannot be made at representable coordinates.
      return floor("split point of subsegment " + std::to_string(sub.a) + "-" + std::to_string(sub.b) +
                       " rounds onto vertex " + std::to_string(r.vertex) + " (length " +
                       fmt(kernel::distance(a, b)) + ")",
                   {"split", kernel::distance(a, b), 0.0});
    }
    if (!r.inserted) {
      return floor("cannot split subsegment " + std::to_string(sub.a) + "-" + std::to_string(sub.b) + " (length " +
                   fmt(kernel::distance(a, b)) + ") at its rounded split point without folding the mesh",
                   {"split", kernel::distance(a, b)});
    }
    ++step_;
    const Index m = r.vertex;
    st_.set_vertex(m, choice.kind, sub.input_segment, sub.imaginary_segment);
    st_.split_subsegment(s, m, choice.child_stage, choice.children_imaginary, choice.t);
    const auto [nearest, nd] = nearest_neighbour(m);
    const double piece = std::min(kernel::distance(a, choice.p), kernel::distance(choice.p, b));
    const bool imaginary_split = sub.imaginary && choice.kind == state::VertexKind::SegmentOffCenter;
    const int original = st_.input_segments[static_cast<std::size_t>(sub.input_segment)].original;
    obs_.split({step_, m, tri_.point(m), choice.kind, sub, choice.radius, piece, imaginary_split, cause, by, cause_step,
                nearest, nd, original});
    if (below_precision_floor(tri_.point(m), nd)) {
      return floor("split point " + std::to_string(m) + " is " + fmt(nd) + " from vertex " + std::to_string(nearest),
                   {"split", kernel::distance(a, b), nd});
    }
    after_insertion();
    return std::nullopt;
  }

  // --- (QUALITY) ---------------------------------------------------------------------
  std::optional<Stop> quality_step() {
    BadEntry e{};
    if (!pop_bad(e)) return std::nullopt;
    const mesh::Tri tr = tri_.tri(e.tri);
    Point2 p[3] = {tri_.point(tr.v[0]), tri_.point(tr.v[1]), tri_.point(tr.v[2])};
    const auto view = policies::TriangleView::make(tr.v, p);
    const policies::Verdict verdict = quality_.assess(st_, view);
    if (!verdict.bad) return std::nullopt;
    const Point2 c = steiner_.choose(view);
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) {
      // The triangle is so small or so flat that its point over- or underflows.
      return floor("circumcenter of triangle " + triangle_name(tr) + " is not representable",
                   {"circumcenter", shortest_edge(p)});
    }
    const mesh::Location loc = tri_.locate(c, e.tri);
    encroached_by_point(c, loc, found_);
    found_segments_.clear();
    for (std::uint32_t s : found_) found_segments_.push_back({tri_.point(st_.subsegments[s].a), tri_.point(st_.subsegments[s].b)});
    const policies::EncroachDecision decision = encroach_.decide(p, c, found_segments_);
    RejectReason reject = RejectReason::None;
    if (decision == policies::EncroachDecision::RejectAndSplit) {
      reject = RejectReason::Encroaches;
    } else if (loc.kind == mesh::Location::Kind::Outside || loc.kind == mesh::Location::Kind::Empty) {
      reject = RejectReason::OutsideHull;
    } else if (loc.kind == mesh::Location::Kind::OnVertex) {
      reject = RejectReason::Precision;  // the point rounds onto an existing vertex
    } else if (tri_.tri(loc.tri).outside) {
      reject = RejectReason::OutsideDomain;
    } else if (loc.kind == mesh::Location::Kind::OnEdge && tri_.tri(loc.tri).is_constrained(loc.index)) {
      // Inserting it would split a segment outside the split policy. The engines that
      // reject encroaching points never get here (a point inside a segment is inside its
      // diametral disc, open or closed); for chew it is a hidden circumcenter that cannot
      // be committed (encroachment_chew.h).
      reject = RejectReason::OnSegment;
    }
    bool hidden = false;
    if constexpr (requires { Encroach::kReportHidden; }) {
      // The search above stopped at constrained edges, so visited_ is the conflict region
      // of the constrained insertion of c: the triangle is hidden from c when not in it.
      hidden = loc.kind != mesh::Location::Kind::Empty &&
               std::find(visited_.begin(), visited_.end(), e.tri) == visited_.end();
    }
    const TrianglePointFacts facts{step_ + 1, kNoIndex, c, tr.v, view, verdict.corner, found_};
    if (reject != RejectReason::None) {
      ++step_;
      ++rejected_;
      ++rejected_by_[static_cast<int>(reject)];
      obs_.rejected(facts, reject, st_);
      if (reject == RejectReason::Precision) {
        return floor("circumcenter of triangle " + triangle_name(tr) + " rounds onto an existing vertex",
                     {"circumcenter", shortest_edge(p)});
      }
      if (!found_.empty()) {
        const std::size_t n = opt_.split_all_encroached ? found_.size() : 1;
        for (std::size_t i = 0; i < n; ++i) encroached_.push_back({found_[i], SplitCause::Yield, kNoIndex, step_});
        // The triangle is reconsidered once the segments are split (§2.3, Figure 4(l)).
        consider_triangle(e.tri);
      }
      return std::nullopt;
    }
    const mesh::InsertResult r = tri_.insert(c, loc.tri);
    if (!r.inserted) {
      return floor("circumcenter rounds onto vertex " + std::to_string(r.vertex), {"circumcenter", shortest_edge(p)});
    }
    ++step_;
    if (hidden) ++hidden_committed_;
    st_.set_vertex(r.vertex, Steiner::kKind, -1);
    // Delaunay before (no segment was encroached: quality_step runs only then) and after (c
    // encroaches nothing), when the policy says so: the fan holds the nearest neighbour.
    bool delaunay = false;
    if constexpr (requires { Encroach::kDelaunayWhenNoneEncroached; }) {
      delaunay = Encroach::kDelaunayWhenNoneEncroached && encroached_.empty() && found_.empty();
    }
    const auto [nearest, nd] = nearest_neighbour(r.vertex, delaunay);
    TrianglePointFacts committed = facts;
    committed.vertex = r.vertex;
    committed.nearest = nearest;
    committed.nearest_distance = nd;
    obs_.triangle_point(committed, Steiner::kKind, st_);
    // CommitThenSplit (§6.2, no yield): "commit to p, and then split every segment" it
    // encroaches; for Commit the list is empty.
    for (std::uint32_t s : found_) encroached_.push_back({s, SplitCause::NoYield, kNoIndex, step_});
    if (below_precision_floor(c, nd)) {
      return floor("circumcenter " + std::to_string(r.vertex) + " is " + fmt(nd) + " from vertex " +
                       std::to_string(nearest),
                   {"circumcenter", shortest_edge(p), nd});
    }
    after_insertion();
    return std::nullopt;
  }

  // Every current segment whose diametral disc (the policy's) contains c, searched over the
  // conflict region of c (all triangles whose circumcircle strictly contains c, reached
  // across any edge, constrained or not; see the header comment for why that suffices).
  void encroached_by_point(const Point2& c, const mesh::Location& loc, std::vector<std::uint32_t>& out) {
    out.clear();
    if (loc.kind == mesh::Location::Kind::Empty) return;
    stack_.clear();
    visited_.clear();
    stack_.push_back(loc.tri);
    visited_.push_back(loc.tri);
    while (!stack_.empty()) {
      const mesh::TriId t = stack_.back();
      stack_.pop_back();
      const mesh::Tri& tr = tri_.tri(t);
      for (int i = 0; i < 3; ++i) {
        const Index a = tr.v[mesh::next3(i)], b = tr.v[mesh::prev3(i)];
        if (tr.is_constrained(i)) {
          if (encroach_.encroaches(c, tri_.point(a), tri_.point(b))) {
            const int s = st_.subsegment(a, b);
            if (s >= 0 && std::find(out.begin(), out.end(), static_cast<std::uint32_t>(s)) == out.end()) {
              out.push_back(static_cast<std::uint32_t>(s));
            }
          }
          // Only visible segments count for §6.2: the search does not look past a segment.
          if (!Encroach::kSearchAcrossSegments) continue;
        }
        const mesh::TriId u = tr.n[i];
        if (std::find(visited_.begin(), visited_.end(), u) != visited_.end()) continue;
        if (!tri_.in_conflict(u, c)) continue;
        visited_.push_back(u);
        stack_.push_back(u);
      }
    }
  }

  static std::string triangle_name(const mesh::Tri& tr) {
    return std::to_string(tr.v[0]) + "," + std::to_string(tr.v[1]) + "," + std::to_string(tr.v[2]);
  }

  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
  }

  mesh::Triangulation& tri_;
  RefineState& st_;
  Split split_;
  Quality quality_;
  Steiner steiner_;
  Encroach encroach_;
  RunObserver<Sink>& obs_;
  RefineOptions opt_;
  std::uint64_t step_ = 0;
  std::size_t steiner_at_start_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t rejected_by_[std::size(kRejectReasonNames)] = {};
  std::uint64_t hidden_committed_ = 0;
  std::chrono::steady_clock::time_point t0_;
  std::deque<PendingSplit> encroached_;
  std::deque<BadEntry> bad_fifo_;
  // The fifo/lifo queue's next compaction (consider_triangle): at twice the size the last one
  // left, and not below RefineOptions::queue_compaction_from.
  std::size_t fifo_compact_at_ = 0;
  std::vector<HeapEntry> bad_heap_;  // worst-first: a binary heap (std::push_heap, HeapEntry::operator<)
  BucketQueue<BadEntry> bad_buckets_;  // --order shortest-edge (bucket_queue.h)
  std::uint64_t bad_counter_ = 0;
  std::vector<mesh::TriId> touched_copy_, fan_, stack_, visited_;
  std::vector<mesh::TriId> near_visit_;  // nearest_neighbour: the triangles meeting its disc
  std::vector<std::uint32_t> found_;
  std::vector<policies::EncroachedSegment> found_segments_;
};

}  // namespace drlab::refine
