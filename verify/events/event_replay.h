// Issue #12, requirement 1: an independent replay of a run's event log (verify/events/event_log.h)
// inside the verifier, with its own exact structures and no engine code. It rebuilds, step by
// step, what the thesis's proofs talk about --
//   * the committed point set (ids in commit order),
//   * for each committed or attempted point its nearest previously committed point, exact
//     (the smaller id among equally near ones, as the log promises),
//   * the current segments (§2.3: the input segments, split into subsegments as the log says),
// -- and checks every claim the log makes against them: the logged nearest point and its
// distance, that a split subsegment is current and the new point lies on it, the radius
// (half the subsegment; for an off-center split the shorter piece, §6.1), that an
// `encroached_by` point lies in the diametral disc, that a `yield` names a rejected
// circumcenter that listed the subsegment, that a rejected circumcenter really encroaches the
// subsegments it lists and a committed one exactly those it lists (none for the Delaunay
// engines), and that the final point set is the mesh's.
//
// Issue #22, requirement 1: it is also an independent re-execution. It keeps its own
// triangulation of the committed points with the current subsegments as constraints
// (verify/events/replay_triangulation.h: CGAL, exact predicates) and re-derives every claim of
// every circumcenter event just before it: the point is its triangle's circumcenter, the
// triangle is in the mesh then (constrained Delaunay, a cocircular tie counted as present, in
// the domain), its logged measures are its own, it fails the run's quality test (κ; (QUALITY')
// with its skip condition; size bounds; Chew's R > h) at the angle named, (CONFORMALITY) had
// nothing to do (the engines that yield), a committed one lies where it may and a rejection's
// reason is true; after the last event of a run that ended ok, nothing the log omits was
// required (event_replay.cpp, Replayer::final_state). Each disagreement is a defect of the
// check "event-replay"; the per-event inequality checks (verify/events/event_checks.h) read the
// replayed facts, never the log's own claims.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/events/event_log.h"
#include "verify/lfs/outward.h"
#include "verify/verify.h"

namespace drlab::verify {

// What the replay recomputed for one event of the log.
struct ReplayedEvent {
  Index id = kNoIndex;       // the committed vertex (kNoIndex: rejected)
  Index nearest = kNoIndex;  // nearest previously committed point, exact (kNoIndex: none yet)
  outward::Interval nearest_d2{0, 0};  // encloses its squared distance
  // Midpoints: the nearest previously committed point that did not provoke p as a midpoint
  // on an adjoining input segment (Lemma 2.5.4, Theorem 5.4.4: "q provokes p" when q lies in
  // the closed diametral disc of p's subsegment), and its squared distance's enclosure.
  Index nearest_unprovoking = kNoIndex;
  outward::Interval unprovoking_d2{0, 0};
  // The same with off-center points counted among the provoking points (Theorem 6.1.5: "a
  // midpoint or off-center point on an adjoining input segment"); equal to the above until
  // the log has committed an off-center point.
  Index nearest_unprovoking_split = kNoIndex;
  outward::Interval unprovoking_split_d2{0, 0};
  // Midpoints of a miller run (Options::engine "miller"; kNoIndex otherwise): the same two
  // nearest points among those visible to p (§6.2: "both points are on an input segment, or
  // the open line segment between the two points does not intersect any segment of the
  // input"; Theorem 6.2.3 is about visible q only): the nearest visible q, and the nearest
  // visible q that did not provoke p as an adjoining midpoint.
  Index nearest_visible = kNoIndex;
  outward::Interval visible_d2{0, 0};
  Index nearest_visible_unprovoking = kNoIndex;
  outward::Interval visible_unprovoking_d2{0, 0};
  // Splits: the input segment of the subsegment split (-1 when the subsegment was not current).
  int input_segment = -1;
  // Circumcenters (committed and rejected): how many current subsegments p encroaches
  // (in the run's diametral disc, Options::disc).
  std::size_t encroaches = 0;
  // Circumcenters (committed and rejected), just before the event, decided by the replay from
  // its own state (never from the log's word); empty when it cannot decide: before every
  // input point is committed, after the replay stopped, or for a triangle whose corners are
  // not committed or are collinear.
  //   some_encroached: a current subsegment is encroached by a committed point (its open or
  //                    closed diametral disc as run, Options::disc, holds one other than its
  //                    endpoints) -- Claim 2.3.1's "no current segment is encroached";
  //   delaunay:        no committed point lies strictly inside the triangle's circumcircle
  //                    (exact incircle) -- Claim 2.3.1's "the Delaunay Property with respect
  //                    to committed points".
  std::optional<bool> some_encroached;
  std::optional<bool> delaunay;
};

struct EventReplay {
  CheckResult check;  // "event-replay": every claim of the log, recomputed
  bool complete = false;  // the whole log was replayed (not cut, no id out of order)
  std::vector<ReplayedEvent> events;  // one per logged event
  // Per committed vertex id.
  std::vector<Point2> points;
  std::vector<LoggedKind> kind;
  std::vector<std::uint64_t> step;
  std::vector<int> segment;        // input segment of a split point, -1 otherwise
  std::vector<double> radius;      // the split's logged radius (checked), 0 otherwise
  std::vector<std::size_t> event;  // index of the event that committed it
};

// Is committed point q a midpoint on an input segment adjoining (sharing an endpoint with, and
// other than) input segment `segment` that lies in the closed diametral disc of ab? Lemma 2.5.4's
// and Theorem 5.4.4's first case: q "provoked" the midpoint of ab as an adjoining midpoint.
// `off_center_too`: an off-center point there counts as well (Theorem 6.1.5's second case).
bool provokes_as_adjoining_midpoint(const Pslg& input, const EventReplay& r, Index q, int segment, Index a, Index b,
                                    bool off_center_too = false);

// §6.2's visibility, exactly: does the open segment pq meet the closed segment ab? (Proper
// crossings, an endpoint of ab inside pq, and collinear overlaps all count; touching at p or q
// does not.) Used by the replay for miller runs; exposed for its tests.
bool open_segment_meets(const Point2& p, const Point2& q, const Point2& a, const Point2& b);

// Replays `log` against `input` (the PSLG the run meshed: DIR/domain.poly) and the final
// `mesh`. Options::disc says which diametral disc the run's encroachment test uses;
// segment_tol / segment_ulps how far a split point may lie off its subsegment (as the
// conformality check allows).
EventReplay replay_event_log(const Pslg& input, const TriMesh& mesh, const EventLog& log, const Options& options);

}  // namespace drlab::verify
