#include "verify/events/event_replay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "verify/exact.h"
#include "verify/lfs/rtree.h"
#include "verify/mesh/verifier.h"

namespace drlab::verify {

namespace {

using json = Json;
using basic::edge_key;
using basic::Part;
using basic::ulp_of;
namespace bg = rtree::bg;
namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;

// The logged doubles (radius, nearest_distance) are the engine's rounded square roots: each
// is accepted when it is within kLengthUlps units in its last place of the exact length (a
// sqrt of a rounded squared distance is within about 2).
constexpr double kLengthUlps = 4;

// Is the logged length `l` within kLengthUlps ulps of sqrt(exact2), or `extra` more? Exact:
// compares squares.
bool length_matches(double l, const Rational& exact2, double extra = 0) {
  if (!(l >= 0)) return false;
  const double slack = kLengthUlps * ulp_of(l) + extra;
  const Rational lo = l > slack ? Rational(l) - Rational(slack) : Rational(0);
  const Rational hi = Rational(l) + Rational(slack);
  return lo * lo <= exact2 && exact2 <= hi * hi;
}

// A box that contains the diametral disc of ab: the square about its (rounded) center with
// half-side a little over (|dx| + |dy|)/2 >= the radius. Only chooses candidates.
BBox disc_box(const Point2& a, const Point2& b) {
  const Point2 c{0.5 * a.x + 0.5 * b.x, 0.5 * a.y + 0.5 * b.y};
  const double h = (std::abs(a.x - b.x) + std::abs(a.y - b.y)) * 0.5000001 + 4 * ulp_of(std::max(std::abs(c.x), std::abs(c.y)));
  return rtree::outward_window(c, h);
}

}  // namespace

bool open_segment_meets(const Point2& p, const Point2& q, const Point2& a, const Point2& b) {
  const int o1 = exact::orient(p, q, a), o2 = exact::orient(p, q, b);
  if (o1 != 0 || o2 != 0) {
    // The lines meet in one point X (or ab lies strictly on one side: o1 o2 > 0). X is on the
    // closed ab iff o1 o2 <= 0, and inside the open pq iff p and q lie strictly on opposite
    // sides of ab's line (o3 o4 < 0; o3 = 0 puts X at p, o4 = 0 at q).
    if (o1 * o2 > 0) return false;
    const int o3 = exact::orient(a, b, p), o4 = exact::orient(a, b, q);
    return o3 * o4 < 0;
  }
  // All four on one line: compare along the coordinate pq varies in (exact: the coordinates
  // of points on one line are ordered alike along it). Open (lo, hi) against closed [l, h].
  const bool use_x = p.x != q.x;
  const auto c = [&](const Point2& v) { return use_x ? v.x : v.y; };
  const double lo = std::min(c(p), c(q)), hi = std::max(c(p), c(q));
  return std::max(c(a), c(b)) > lo && std::min(c(a), c(b)) < hi;
}

namespace {

using SubValue = std::pair<BBox, std::uint64_t>;
struct SubValueEqual {
  bool operator()(const SubValue& x, const SubValue& y) const { return x.second == y.second; }
};
struct SubValueIndexable {
  using result_type = BBox;
  const BBox& operator()(const SubValue& v) const { return v.first; }
};

class Replayer {
 public:
  Replayer(const Pslg& input, const TriMesh& mesh, const EventLog& log, const Options& options)
      : in_(input), mesh_(mesh), log_(log), opt_(options) {
    for (std::size_t s = 0; s < in_.segments.size(); ++s) {
      const Segment& sg = in_.segments[s];
      add_sub(sg.a, sg.b, static_cast<int>(s), input_point_coords(sg.a), input_point_coords(sg.b));
      if (opt_.engine == "miller") {
        input_tree_.insert(SubValue{rtree::box_of(input_point_coords(sg.a), input_point_coords(sg.b)), s});
      }
    }
  }

  EventReplay run();

 private:
  struct Sub {
    Index a, b;
    int segment;
    BBox box;  // its entry in sub_tree_
  };
  Point2 input_point_coords(Index v) const { return v < in_.points.size() ? in_.points[v] : Point2{}; }
  // The map and the R-tree hold the same keys, always: a subsegment that is already current is
  // replaced in both (on a log that matches its input, input_section_mismatch, the ids of a
  // split are fresh and this never happens; an entry left in the tree without its map entry was
  // issue 26's unordered_map::at, exit 3, on another input's log).
  void add_sub(Index a, Index b, int segment, const Point2& pa, const Point2& pb) {
    const std::uint64_t key = edge_key(a, b);
    if (subs_.count(key) > 0) remove_sub(key);
    const BBox box = disc_box(pa, pb);
    subs_[key] = Sub{a, b, segment, box};
    sub_tree_.insert(SubValue{box, key});
  }
  void remove_sub(std::uint64_t key) {
    const auto it = subs_.find(key);
    sub_tree_.remove(SubValue{it->second.box, key});
    subs_.erase(it);
  }
  // Does p encroach ab, in the run's disc (closed: on the circle counts)?
  bool encroaches(const Point2& a, const Point2& b, const Point2& p) const {
    const int s = exact::diametral_sign(a, b, p);
    return opt_.disc == Disc::Closed ? s <= 0 : s < 0;
  }
  // Keys of the current subsegments p encroaches.
  std::vector<std::uint64_t> encroached_by(const Point2& p) const {
    std::vector<std::uint64_t> out;
    std::vector<SubValue> hits;
    sub_tree_.query(bgi::intersects(BPoint(p.x, p.y)), std::back_inserter(hits));
    for (const SubValue& h : hits) {
      const auto it = subs_.find(h.second);
      if (it == subs_.end()) continue;  // cannot happen (add_sub keeps both in step); never an exception
      const Sub& s = it->second;
      if (s.a >= r_.points.size() || s.b >= r_.points.size()) continue;  // an input segment's point not yet logged
      if (encroaches(r_.points[s.a], r_.points[s.b], p)) out.push_back(h.second);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  // Claim 2.3.1's hypotheses (ReplayedEvent::some_encroached, delaunay). `encroached_` holds
  // the current subsegments encroached by a committed point other than their endpoints, kept
  // from the moment every input point is committed (`tracking_`): a new subsegment is tested
  // against the committed points in its disc, a new point against the subsegments whose disc
  // holds it.
  bool encroached_by_committed(const Sub& s) const {
    const Point2& a = r_.points[s.a];
    const Point2& b = r_.points[s.b];
    std::vector<std::pair<BPoint, Index>> hits;
    point_tree_.query(bgi::intersects(s.box), std::back_inserter(hits));
    return std::any_of(hits.begin(), hits.end(), [&](const auto& h) {
      return h.second != s.a && h.second != s.b && encroaches(a, b, r_.points[h.second]);
    });
  }
  void start_tracking() {
    for (const auto& [key, sub] : subs_) {
      if (sub.a >= r_.points.size() || sub.b >= r_.points.size()) return;  // an endpoint not committed yet
    }
    for (const auto& [key, sub] : subs_) {
      if (encroached_by_committed(sub)) encroached_.insert(key);
    }
    tracking_ = true;
  }
  void track_new_sub(Index a, Index b) {
    const std::uint64_t key = edge_key(a, b);
    if (encroached_by_committed(subs_.at(key))) encroached_.insert(key);
  }
  void track_new_point(Index id, const Point2& p) {
    for (std::uint64_t key : encroached_by(p)) {
      const Sub& s = subs_.at(key);
      if (s.a != id && s.b != id) encroached_.insert(key);
    }
  }
  // Does a committed point lie strictly inside the circumcircle of tri (all committed)? Empty
  // when the corners are collinear. The circumcenter and radius are exact rationals; a box
  // rounded outward around the disc proposes the candidates, exact incircle decides.
  std::optional<bool> circumcircle_empty(const Index (&tri)[3]) const {
    const Point2& a = r_.points[tri[0]];
    Point2 b = r_.points[tri[1]], c = r_.points[tri[2]];
    const int o = exact::orient(a, b, c);
    if (o == 0) return std::nullopt;
    if (o < 0) std::swap(b, c);
    Rational ox, oy, r2;
    exact::circumcenter(a, b, c, ox, oy);
    const Rational ux = ox - Rational(a.x), uy = oy - Rational(a.y);
    r2 = ux * ux + uy * uy;
    const double r_hi = outward::up(std::sqrt(outward::rational_up(r2)));
    const BBox box(BPoint(outward::down(outward::rational_down(ox) - r_hi), outward::down(outward::rational_down(oy) - r_hi)),
                   BPoint(outward::up(outward::rational_up(ox) + r_hi), outward::up(outward::rational_up(oy) + r_hi)));
    std::vector<std::pair<BPoint, Index>> hits;
    point_tree_.query(bgi::intersects(box), std::back_inserter(hits));
    for (const auto& [bp, id] : hits) {
      if (id == tri[0] || id == tri[1] || id == tri[2]) continue;
      if (exact::incircle(a, b, c, r_.points[id]) > 0) return false;
    }
    return true;
  }
  // The nearest committed point to p that `accept` admits, exact, the smaller id on ties, and
  // its squared distance's enclosure. Every admitted point lies within `reach` of p (a
  // committed point that is admitted is known to be that near; kInf: ask the R-tree for the
  // nearest point, which is then admitted). The square window of that half-side proposes the
  // candidates; outward enclosures decide, exact rationals break what they cannot.
  template <class Accept>
  std::pair<Index, outward::Interval> nearest(const Point2& p, Accept&& accept, double reach) const {
    if (point_tree_.empty()) return {kNoIndex, {0, 0}};
    const BPoint q(p.x, p.y);
    if (!(reach < outward::kInf)) {
      std::vector<std::pair<BPoint, Index>> one;
      point_tree_.query(bgi::nearest(q, 1), std::back_inserter(one));
      const Point2& v = r_.points[one[0].second];
      reach = outward::sqrt(outward::squared_distance(p.x, p.y, v.x, v.y)).hi;
    }
    std::vector<std::pair<BPoint, Index>> hits;
    point_tree_.query(bgi::intersects(rtree::outward_window(p, outward::up(reach * (1 + 1e-12)))),
                      std::back_inserter(hits));
    double best_hi = outward::kInf;
    std::vector<std::pair<Index, outward::Interval>> cand;
    for (const auto& [bp, id] : hits) {
      if (!accept(id)) continue;
      const Point2& v = r_.points[id];
      const outward::Interval d2 = outward::squared_distance(p.x, p.y, v.x, v.y);
      best_hi = std::min(best_hi, d2.hi);
      cand.emplace_back(id, d2);
    }
    std::erase_if(cand, [&](const auto& c) { return c.second.lo > best_hi; });
    if (cand.empty()) return {kNoIndex, {0, 0}};
    if (cand.size() == 1) return cand[0];
    Rational best, d;
    std::size_t pick = 0;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      exact::squared_distance(p, r_.points[cand[i].first], d);
      if (i == 0 || d < best || (d == best && cand[i].first < cand[pick].first)) {
        best = d;
        pick = i;
      }
    }
    return cand[pick];
  }
  // §6.2's visibility between a split point p on input segment `segment` and committed
  // point q: both on an input segment (q an endpoint of p's, or split from it), or the open
  // segment pq meets no input segment. p's own input segment, and q's when q was split from
  // one, are not tested: each point lies on its own (a rounded split point within the
  // conformality tolerance of it), and the open segment from a point of a segment meets that
  // segment only along it, which the thesis's first clause covers when q is on it too.
  bool visible_from_split(const Point2& p, int segment, Index q) const {
    const Segment& s = in_.segments[static_cast<std::size_t>(segment)];
    if (q == s.a || q == s.b || r_.segment[q] == segment) return true;
    const Point2& v = r_.points[q];
    std::vector<SubValue> hits;
    input_tree_.query(bgi::intersects(rtree::box_of(p, v)), std::back_inserter(hits));
    for (const SubValue& h : hits) {
      const int t = static_cast<int>(h.second);
      if (t == segment || t == r_.segment[q]) continue;
      const Segment& o = in_.segments[h.second];
      if (open_segment_meets(p, v, in_.points[o.a], in_.points[o.b])) return false;
    }
    return true;
  }
  json event_json(const LoggedEvent& e) const {
    json j{{"step", e.step}, {"line", e.line}, {"kind", to_string(e.kind)}, {"x", e.p.x}, {"y", e.p.y}};
    if (e.id != kNoIndex) j["id"] = e.id;
    return j;
  }
  static bool on_list(const std::vector<std::pair<Index, Index>>& list, Index a, Index b) {
    return std::any_of(list.begin(), list.end(), [&](const auto& s) { return edge_key(s.first, s.second) == edge_key(a, b); });
  }

  const Pslg& in_;
  const TriMesh& mesh_;
  const EventLog& log_;
  const Options& opt_;
  EventReplay r_;
  std::size_t off_centers_ = 0;  // committed so far
  bool tracking_tried_ = false;
  bool tracking_ = false;  // encroached_ is kept (every input point committed)
  std::unordered_set<std::uint64_t> encroached_;
  std::unordered_map<std::uint64_t, Sub> subs_;
  bgi::rtree<SubValue, bgi::quadratic<16>, SubValueIndexable, SubValueEqual> sub_tree_;
  bgi::rtree<std::pair<BPoint, Index>, bgi::quadratic<16>> point_tree_;
  // The input segments' boxes, keyed by segment index (miller runs only: visibility).
  bgi::rtree<SubValue, bgi::quadratic<16>, SubValueIndexable, SubValueEqual> input_tree_;
};

EventReplay Replayer::run() {
  Part ids{"ids", "committed points take the ids 0, 1, 2, ... in commit order; the input points come first, "
                  "each at its input coordinates"};
  Part near{"nearest", "each logged nearest previously committed point is the exact nearest (the smaller id on ties)"};
  Part near_d{"nearest_distance", "each logged nearest_distance is |p - nearest| (within 4 ulps)"};
  Part sub{"subsegment", "each split names a current subsegment of the logged input segment, and the new point lies "
                         "strictly between its endpoints, on it (within --segment-tol / --segment-ulps)"};
  Part rad{"radius", "each split's radius is half the subsegment (for segment-offcenter, the shorter piece), within "
                     "4 ulps"};
  Part enc_by{"encroached_by", "each `encroached_by` point was committed and lies in the subsegment's diametral disc"};
  Part yield{"yield", "each `yield_to_step` names an earlier circumcenter (rejected for yield, committed for "
                      "no-yield) that listed the split subsegment as encroached"};
  Part tri{"triangle", "each circumcenter's triangle has committed corners"};
  Part rej{"rejected_encroaches", "each circumcenter rejected as `encroaches` encroaches every subsegment it lists "
                                  "(at least one), each of them current"};
  Part com{"committed_encroaches", "each committed circumcenter encroaches exactly the current subsegments it lists "
                                   "(none, for the engines that yield)"};
  Part fin{"final_set", "the replayed point set, id by id, is the mesh's vertex set, exactly"};
  std::size_t not_listed = 0;  // rejected: encroached subsegments the log did not list (a policy)
  // Chew's first algorithm has no encroachment (engine/policies/encroachment_chew.h): its
  // circumcenters list none because nothing is tested, which is no claim about the discs.
  const bool no_encroachment = opt_.engine == "chew";
  if (no_encroachment) com.extra["not_claimed"] = "chew has no encroachment rule: its circumcenters list none";

  const auto& events = log_.events;
  r_.events.resize(events.size());
  bool stopped = false;
  // A log of another input (its input section is not this input's points): its later ids name
  // other points than the replay's, so nothing of it is decidable here. (drlab verify refuses
  // such a log before the replay, exit 2: verify/report/verify_cli.cpp.)
  if (const auto m = input_section_mismatch(log_, in_)) {
    ids.add([&] { return json{{"line", m->line}, {"problem", m->message}}; });
    stopped = true;
  }
  for (std::size_t i = 0; i < events.size() && !stopped; ++i) {
    const LoggedEvent& e = events[i];
    ReplayedEvent& out = r_.events[i];
    const bool committed = e.kind != LoggedKind::Rejected;
    if (committed && e.id != r_.points.size()) {
      ids.add([&] {
        json w = event_json(e);
        w["expected_id"] = r_.points.size();
        return w;
      });
      stopped = true;  // the ids no longer name the replay's points: nothing further is decidable
      break;
    }
    // Inputs come first (the ids part): at the first other event every input point is
    // committed, and the encroached subsegments are tracked from there on.
    if (e.kind != LoggedKind::Input && !tracking_tried_) {
      tracking_tried_ = true;
      start_tracking();
    }
    std::optional<std::pair<Index, Index>> split_of;  // a split's subsegment
    if (e.kind != LoggedKind::Input) {  // the input section was checked above
      // Every point the algorithm commits or attempts: its nearest committed predecessor.
      std::tie(out.nearest, out.nearest_d2) = nearest(e.p, [](Index) { return true; }, outward::kInf);
      if (committed && e.nearest != kNoIndex) {
        if (e.nearest != out.nearest) {
          near.add([&] {
            json w = event_json(e);
            w["logged_nearest"] = e.nearest;
            w["exact_nearest"] = out.nearest;
            return w;
          });
        } else {
          Rational d2;
          exact::squared_distance(e.p, r_.points[out.nearest], d2);
          if (!length_matches(e.nearest_distance, d2)) {
            near_d.add([&] {
              json w = event_json(e);
              w["logged"] = e.nearest_distance;
              w["exact_squared"] = basic::rational_json(d2);
              return w;
            });
          }
        }
      }
    }
    if (is_split(e.kind)) {
      const auto it = subs_.find(edge_key(e.sub_a, e.sub_b));
      if (it == subs_.end() || it->second.segment != e.input_segment || e.sub_a >= r_.points.size() ||
          e.sub_b >= r_.points.size()) {
        sub.add([&] {
          json w = event_json(e);
          w["subsegment"] = json::array({e.sub_a, e.sub_b});
          w["problem"] = it == subs_.end() ? "not a current subsegment" : "on another input segment";
          return w;
        });
      } else {
        out.input_segment = e.input_segment;
        const Point2& a = r_.points[e.sub_a];
        const Point2& b = r_.points[e.sub_b];
        if (e.kind == LoggedKind::Midpoint) {
          // The subsegment's endpoints (on p's own input segment, so never provoking) are at
          // distance r = |ab|/2: the nearest unprovoking point is no farther.
          const double reach = outward::sqrt(outward::squared_distance(a.x, a.y, b.x, b.y)).hi * 0.5;
          std::tie(out.nearest_unprovoking, out.unprovoking_d2) = nearest(
              e.p, [&](Index q) { return !provokes_as_adjoining_midpoint(in_, r_, q, e.input_segment, e.sub_a, e.sub_b); },
              outward::up(reach));
          out.nearest_unprovoking_split = out.nearest_unprovoking;
          out.unprovoking_split_d2 = out.unprovoking_d2;
          if (off_centers_ > 0) {
            std::tie(out.nearest_unprovoking_split, out.unprovoking_split_d2) = nearest(
                e.p,
                [&](Index q) {
                  return !provokes_as_adjoining_midpoint(in_, r_, q, e.input_segment, e.sub_a, e.sub_b, true);
                },
                outward::up(reach));
          }
          if (opt_.engine == "miller") {
            // The subsegment's endpoints are on p's input segment, so visible and within r:
            // the same reach. The nearest points found above are kept when visible.
            const auto visible = [&](Index q) { return visible_from_split(e.p, e.input_segment, q); };
            if (out.nearest != kNoIndex && visible(out.nearest)) {
              out.nearest_visible = out.nearest;
              out.visible_d2 = out.nearest_d2;
            } else {
              std::tie(out.nearest_visible, out.visible_d2) = nearest(e.p, visible, outward::up(reach));
            }
            if (out.nearest_unprovoking != kNoIndex && visible(out.nearest_unprovoking)) {
              out.nearest_visible_unprovoking = out.nearest_unprovoking;
              out.visible_unprovoking_d2 = out.unprovoking_d2;
            } else {
              std::tie(out.nearest_visible_unprovoking, out.visible_unprovoking_d2) = nearest(
                  e.p,
                  [&](Index q) {
                    return visible(q) &&
                           !provokes_as_adjoining_midpoint(in_, r_, q, e.input_segment, e.sub_a, e.sub_b);
                  },
                  outward::up(reach));
            }
          }
        }
        // On ab, strictly between a and b, within the conformality check's tolerance.
        Rational c, l2;
        exact::cross(a, b, e.p, c);
        exact::squared_distance(a, b, l2);
        const double u = opt_.segment_ulps * ulp_of(std::max(std::abs(e.p.x), std::abs(e.p.y)));
        const Rational t2 = std::max(Rational(opt_.segment_tol) * Rational(opt_.segment_tol) * l2, Rational(u) * Rational(u));
        const bool between = exact::dot_sign(a, b, a, e.p) > 0 && exact::dot_sign(b, a, b, e.p) > 0;
        if (!between || c * c > t2 * l2) {
          sub.add([&] {
            json w = event_json(e);
            w["subsegment"] = json::array({e.sub_a, e.sub_b});
            w["problem"] = between ? "off the subsegment" : "not strictly between its endpoints";
            return w;
          });
        }
        Rational want;
        if (e.kind == LoggedKind::SegmentOffCenter) {
          Rational pa, pb;
          exact::squared_distance(e.p, a, pa);
          exact::squared_distance(e.p, b, pb);
          want = std::min(pa, pb);
        } else {
          want = l2 / 4;
        }
        // A Chapter IV augmenter places its points where its construction says (not at the
        // midpoint), so only refinement's radii are claims about the split.
        // The radius is the length the engine meant; the point is its rounded image, which
        // moves each piece by at most an ulp of its coordinates (segment_ulps of them).
        const double moved = std::max(1.0, opt_.segment_ulps) * ulp_of(std::max(std::abs(e.p.x), std::abs(e.p.y)));
        if (e.kind != LoggedKind::Augment && !length_matches(e.radius, want, e.kind == LoggedKind::Midpoint ? 0 : 2 * moved)) {
          rad.add([&] {
            json w = event_json(e);
            w["logged"] = e.radius;
            w["exact_squared"] = basic::rational_json(want);
            return w;
          });
        }
        if (e.cause == LoggedCause::Encroached) {
          if (e.encroached_by >= r_.points.size() || !encroaches(a, b, r_.points[e.encroached_by])) {
            enc_by.add([&] {
              json w = event_json(e);
              w["encroached_by"] = e.encroached_by;
              w["problem"] = e.encroached_by >= r_.points.size() ? "not committed" : "outside the diametral disc";
              return w;
            });
          }
        }
        if (e.has_yield_step) {
          const bool ok = e.yield_to_step < i &&
                          events[e.yield_to_step].kind ==
                              (e.cause == LoggedCause::Yield ? LoggedKind::Rejected : LoggedKind::Circumcenter) &&
                          on_list(events[e.yield_to_step].encroached, e.sub_a, e.sub_b);
          if (!ok) {
            yield.add([&] {
              json w = event_json(e);
              w["yield_to_step"] = e.yield_to_step;
              return w;
            });
          }
        }
        encroached_.erase(it->first);
        remove_sub(it->first);
        add_sub(e.sub_a, e.id, e.input_segment, a, e.p);
        add_sub(e.id, e.sub_b, e.input_segment, e.p, b);
        split_of = std::make_pair(e.sub_a, e.sub_b);
      }
    }
    if (e.kind == LoggedKind::Circumcenter || e.kind == LoggedKind::Rejected) {
      if (std::any_of(std::begin(e.tri), std::end(e.tri), [&](Index v) { return v >= r_.points.size(); })) {
        tri.add([&] { return event_json(e); });
      } else {
        out.delaunay = circumcircle_empty(e.tri);
      }
      if (tracking_) out.some_encroached = !encroached_.empty();
      const std::vector<std::uint64_t> actual = encroached_by(e.p);
      out.encroaches = actual.size();
      std::vector<std::uint64_t> listed;
      for (const auto& [a, b] : e.encroached) listed.push_back(edge_key(a, b));
      std::sort(listed.begin(), listed.end());
      if (e.kind == LoggedKind::Rejected && e.reason == "encroaches") {
        const bool ok = !listed.empty() && std::includes(actual.begin(), actual.end(), listed.begin(), listed.end());
        if (!ok) {
          rej.add([&] {
            json w = event_json(e);
            w["listed"] = listed.size();
            w["actually_encroached"] = actual.size();
            return w;
          });
        }
        not_listed += actual.size() - std::min(actual.size(), listed.size());
      } else if (e.kind == LoggedKind::Circumcenter && listed != actual && !no_encroachment) {
        com.add([&] {
          json w = event_json(e);
          w["listed"] = listed.size();
          w["actually_encroached"] = actual.size();
          return w;
        });
      }
    }
    if (committed) {
      out.id = e.id;
      r_.points.push_back(e.p);
      r_.kind.push_back(e.kind);
      if (e.kind == LoggedKind::SegmentOffCenter) ++off_centers_;
      r_.step.push_back(e.step);
      r_.segment.push_back(is_split(e.kind) ? out.input_segment : -1);
      r_.radius.push_back(is_split(e.kind) ? e.radius : 0.0);
      r_.event.push_back(i);
      point_tree_.insert({BPoint(e.p.x, e.p.y), e.id});
      if (tracking_) {
        if (split_of) {  // the two new pieces, now that their endpoints are committed
          track_new_sub(split_of->first, e.id);
          track_new_sub(e.id, split_of->second);
        }
        track_new_point(e.id, e.p);
      }
    }
  }
  r_.complete = !stopped && !log_.truncated;
  if (!r_.complete) {
    fin.undecidable = true;
    fin.extra["not_decided"] = log_.truncated ? "the log was cut by its size budget" : "the replay stopped early";
  } else {
    if (r_.points.size() != mesh_.points.size()) {
      fin.add([&] { return json{{"replayed_points", r_.points.size()}, {"mesh_vertices", mesh_.points.size()}}; });
    }
    for (std::size_t v = 0; v < std::min(r_.points.size(), mesh_.points.size()); ++v) {
      if (!(r_.points[v] == mesh_.points[v])) {
        fin.add([&] {
          return json{{"id", v}, {"replayed", {r_.points[v].x, r_.points[v].y}}, {"mesh", {mesh_.points[v].x, mesh_.points[v].y}}};
        });
      }
    }
  }
  rej.extra["encroached_not_listed"] = not_listed;

  std::vector<Part*> parts{&ids, &near, &near_d, &sub, &rad, &enc_by, &yield, &tri, &rej, &com, &fin};
  CheckResult& c = r_.check;
  c.name = "event-replay";
  c.what = "the event log, replayed with the verifier's own exact structures, makes only true claims and ends in the "
           "mesh's point set";
  c.passed = std::all_of(parts.begin(), parts.end(), [](const Part* p) { return p->passed(); });
  {
    std::size_t failures = 0, undecided = 0;
    for (const Part* p : parts) {
      failures += p->count;
      undecided += p->undecidable ? 1 : 0;
    }
    set_decided(c, failures, undecided);
  }
  std::size_t defects = 0, committed = 0, rejected = 0;
  for (const Part* p : parts) defects += p->count;
  for (const LoggedEvent& e : events) (e.kind == LoggedKind::Rejected ? rejected : committed) += 1;
  json pj = json::array();
  for (const Part* p : parts) {
    pj.push_back(p->to_json());
    if (!p->passed() && c.witness.is_null() && !p->witnesses.empty()) c.witness = p->witnesses[0];
  }
  c.worst = json{{"defects", defects}};
  c.details = json{{"log", log_.path},
                   {"schema", kEventLogSchema},
                   {"events", events.size()},
                   {"committed", committed},
                   {"rejected", rejected},
                   {"truncated", log_.truncated},
                   {"disc", opt_.disc == Disc::Closed ? "closed" : "open"},
                   {"parts", pj}};
  c.summary = std::to_string(events.size()) + " events replayed (" + std::to_string(committed) + " committed, " +
              std::to_string(rejected) + " rejected), " + std::to_string(defects) + " false claim(s)" +
              (r_.complete ? "" : ", replay incomplete");
  return std::move(r_);
}

}  // namespace

bool provokes_as_adjoining_midpoint(const Pslg& input, const EventReplay& r, Index q, int segment, Index a, Index b,
                                    bool off_center_too) {
  if (q >= r.kind.size()) return false;
  if (r.kind[q] != LoggedKind::Midpoint && !(off_center_too && r.kind[q] == LoggedKind::SegmentOffCenter)) return false;
  const int t = r.segment[q];
  if (t < 0 || t == segment || segment < 0) return false;
  const Segment& s1 = input.segments[static_cast<std::size_t>(segment)];
  const Segment& s2 = input.segments[static_cast<std::size_t>(t)];
  const bool adjoining = s1.a == s2.a || s1.a == s2.b || s1.b == s2.a || s1.b == s2.b;
  return adjoining && exact::diametral_sign(r.points[a], r.points[b], r.points[q]) <= 0;
}

EventReplay replay_event_log(const Pslg& input, const TriMesh& mesh, const EventLog& log, const Options& options) {
  return Replayer(input, mesh, log, options).run();
}

}  // namespace drlab::verify
