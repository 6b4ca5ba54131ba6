#include "verify/events/event_replay.h"

#include <algorithm>
#include <array>
#include <set>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "verify/events/replay_triangulation.h"
#include "verify/exact.h"
#include "verify/lfs/rounded.h"
#include "verify/lfs/scaled_distance.h"
#include "verify/lfs/rtree.h"
#include "verify/mesh/angle_bound.h"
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

// Issue #22 req 1: a circumcenter, its circumradius and its angles are constructions the
// engine makes in floating point, so the log's values are rounded images of exact ones. Each is
// checked against the documented computation with a bound on that computation's own rounding,
// never a relative tolerance: the circumcenter inside the outward enclosure of its construction
// (construction_encloses), the circumradius within kLengthUlps of |p - corner| (a hypot), the
// angles within kAngleTolDeg plus the differences' rounding (coordinate_slack over the shortest
// edge). kConstructionTol (1e-9 of the circumradius) remains only where the construction's
// enclosure leaves the normal doubles, and then the part is undecided, never passed.
constexpr double kConstructionTol = 1e-9;
// The logged angles (degrees) are the engine's atan2 of a cross and a dot product of rounded
// differences, times 180/pi: beside the differences' rounding (coordinate_slack over the
// shortest edge, below) the products, atan2 (glibc: within 1 ulp) and the conversion add a few
// ulps of a value at most 180: 64 ulps of 180 bound them with margin. Not a tolerance on the
// claim, a bound on the documented computation's error.
constexpr double kAngleTolDeg = 64 * 0x1p-45;  // 64 ulps of 180 (ulp(180) = 2^-45)
// The shortest edge is not a measurement: the engines decide it exactly (TriangleView::
// shortest_edge_corner, compare_opposite_edges: filtered distance comparisons), so the log's
// short_edge and bad_edge are exact claims and the replay allows no tie but an exact one. Until
// 0f25a39 the log's short_edge came from the atan2 angles (and the adaptive policy's corner
// order from rounded squared lengths), and the replay accepted a "tie" within 2^-40 relative
// plus the coordinates' rounding: 13 of the main job's logs named an edge that was not exactly
// the shortest (chew on the lake 426 times).

// The quality test the run applied (§2.3's κ, §5.1's (QUALITY') with its skip condition, Chew's
// R > h), by the engine's registry name; Unknown for another engine or none.
enum class Rule { Unknown, Ruppert, Adaptive, Chew };
Rule rule_of(const std::string& engine) {
  if (engine == "ruppert" || engine == "ruppert-shells") return Rule::Ruppert;
  if (engine == "adaptive" || engine == "adaptive-shells" || engine == "miller") return Rule::Adaptive;
  if (engine == "chew") return Rule::Chew;
  return Rule::Unknown;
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
      : in_(input), mesh_(mesh), log_(log), opt_(options), rule_(rule_of(options.engine)) {
    yields_ = rule_ == Rule::Ruppert || (rule_ == Rule::Adaptive && opt_.engine != "miller");
    const std::optional<double> kappa =
        rule_ == Rule::Ruppert ? opt_.kappa_deg : (rule_ == Rule::Adaptive ? opt_.kappa_hat_deg : std::nullopt);
    if (kappa && *kappa >= 0 && *kappa <= 180) kappa_.emplace(*kappa);
    for (std::size_t s = 0; s < in_.segments.size(); ++s) {
      const Segment& sg = in_.segments[s];
      imag_segs_.emplace_back(sg.a, sg.b);
      add_sub(sg.a, sg.b, static_cast<int>(s), input_point_coords(sg.a), input_point_coords(sg.b), true,
              static_cast<int>(s));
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
    // §6.1's imaginary input: is the subsegment one of its segments, and which one it lies on
    // (imag_segs_; for the midpoint engines the imaginary input is the input, or the augmented
    // input after Chapter IV's augmenting points).
    bool imaginary = true;
    int imag = -1;
  };
  Point2 input_point_coords(Index v) const { return v < in_.points.size() ? in_.points[v] : Point2{}; }
  // The map and the R-tree hold the same keys, always: a subsegment that is already current is
  // replaced in both (on a log that matches its input, input_section_mismatch, the ids of a
  // split are fresh and this never happens; an entry left in the tree without its map entry was
  // issue 26's unordered_map::at, exit 3, on another input's log).
  void add_sub(Index a, Index b, int segment, const Point2& pa, const Point2& pb, bool imaginary, int imag) {
    const std::uint64_t key = edge_key(a, b);
    if (subs_.count(key) > 0) remove_sub(key);
    const BBox box = disc_box(pa, pb);
    subs_[key] = Sub{a, b, segment, box, imaginary, imag};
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
  // when the corners are collinear. A box that surely holds the disc proposes the candidates,
  // exact incircle decides; the first candidate inside ends the query (the R-tree's query
  // iterator). The box: the circumcenter and radius in outward-rounded intervals (the corners
  // are doubles, so the intervals contain the exact center and bound the exact radius), or,
  // where those cannot bound it (a sliver whose orientation's interval reaches 0, overflow),
  // the exact rationals as before -- the rationals were a twelfth of the replay's time.
  std::optional<bool> circumcircle_empty(const Index (&tri)[3]) const {
    const Point2& a = r_.points[tri[0]];
    Point2 b = r_.points[tri[1]], c = r_.points[tri[2]];
    const int o = exact::orient(a, b, c);
    if (o == 0) return std::nullopt;
    if (o < 0) std::swap(b, c);
    const std::optional<BBox> box = disc_box_by_intervals(a, b, c);
    const BBox query = box ? *box : disc_box_by_rationals(a, b, c);
    for (auto it = point_tree_.qbegin(bgi::intersects(query)); it != point_tree_.qend(); ++it) {
      const Index id = it->second;
      if (id == tri[0] || id == tri[1] || id == tri[2]) continue;
      if (exact::incircle(a, b, c, r_.points[id]) > 0) return false;
    }
    return true;
  }
  // For a counter-clockwise a, b, c: u = the circumcenter - a = (c_y |b|^2 - b_y |c|^2,
  // b_x |c|^2 - c_x |b|^2) / D, D = 2 (b x c), with b, c taken relative to a; the disc lies in
  // a + u +- |u| for every u of the intervals.
  static std::optional<BBox> disc_box_by_intervals(const Point2& a, const Point2& b, const Point2& c) {
    using outward::Interval;
    const Interval ax = outward::point(a.x), ay = outward::point(a.y);
    const Interval bx = outward::point(b.x) - ax, by = outward::point(b.y) - ay;
    const Interval cx = outward::point(c.x) - ax, cy = outward::point(c.y) - ay;
    const Interval d = (bx * cy - by * cx) * outward::point(2);
    if (!(d.lo > 0) || !std::isfinite(d.hi)) return std::nullopt;
    const Interval b2 = outward::square(bx) + outward::square(by), c2 = outward::square(cx) + outward::square(cy);
    const Interval ux = outward::divide_by_positive(cy * b2 - by * c2, d);
    const Interval uy = outward::divide_by_positive(bx * c2 - cx * b2, d);
    const double r = outward::sqrt(outward::square(ux) + outward::square(uy)).hi;
    const double lo_x = outward::down(outward::down(a.x + ux.lo) - r), hi_x = outward::up(outward::up(a.x + ux.hi) + r);
    const double lo_y = outward::down(outward::down(a.y + uy.lo) - r), hi_y = outward::up(outward::up(a.y + uy.hi) + r);
    if (!std::isfinite(lo_x) || !std::isfinite(hi_x) || !std::isfinite(lo_y) || !std::isfinite(hi_y)) return std::nullopt;
    return BBox(BPoint(lo_x, lo_y), BPoint(hi_x, hi_y));
  }
  static BBox disc_box_by_rationals(const Point2& a, const Point2& b, const Point2& c) {
    Rational ox, oy;
    exact::circumcenter(a, b, c, ox, oy);
    const Rational ux = ox - Rational(a.x), uy = oy - Rational(a.y);
    const Rational r2 = ux * ux + uy * uy;
    const double r_hi = outward::up(std::sqrt(outward::rational_up(r2)));
    return BBox(BPoint(outward::down(outward::rational_down(ox) - r_hi), outward::down(outward::rational_down(oy) - r_hi)),
                BPoint(outward::up(outward::rational_up(ox) + r_hi), outward::up(outward::rational_up(oy) + r_hi)));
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
    // The filter compares |p - v|^2 scaled by 2^(2e), e chosen so the window's half-side
    // scales to about 1: exact scaling, so the order is the same, but at the precision floor
    // (distances of 1e-300, whose squares underflow to [0, 1e-323]) the scaled enclosures stay
    // 1e-16 wide and decide where the unscaled ones left every candidate to the rationals.
    // The enclosure returned is the unscaled one, as before.
    const int e = reach > 0 && std::isfinite(reach) ? -std::ilogb(reach) : 0;
    double best_hi = outward::kInf;
    std::vector<std::pair<Index, outward::Interval>> cand;
    std::vector<outward::Interval> scaled;
    for (const auto& [bp, id] : hits) {
      if (!accept(id)) continue;
      const Point2& v = r_.points[id];
      const outward::Interval d2 = outward::scaled_squared_distance(p.x, p.y, v.x, v.y, e);
      best_hi = std::min(best_hi, d2.hi);
      cand.emplace_back(id, outward::squared_distance(p.x, p.y, v.x, v.y));
      scaled.push_back(d2);
    }
    {
      std::size_t k = 0;
      for (std::size_t i = 0; i < cand.size(); ++i) {
        if (!(scaled[i].lo > best_hi)) cand[k++] = cand[i];
      }
      cand.resize(k);
    }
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
  // Does p see point v, the open segment pv meeting no input segment other than `segment`
  // (section 6.2's visibility, exact)?
  bool sees(const Point2& p, const Point2& v, int segment) const {
    std::vector<SubValue> hits;
    input_tree_.query(bgi::intersects(rtree::box_of(p, v)), std::back_inserter(hits));
    for (const SubValue& h : hits) {
      if (static_cast<int>(h.second) == segment) continue;
      const Segment& o = in_.segments[h.second];
      if (open_segment_meets(p, v, in_.points[o.a], in_.points[o.b])) return false;
    }
    return true;
  }
  // Section 6.2's (CONFORMALITY'): a committed point q that encroaches subsegment ab of input
  // segment `segment` makes it split only if q is visible to ab -- to every point of it ("two
  // simplices are visible to one another if every point in one is visible to every point in the
  // other"). True when q is on ab's input segment; otherwise exactly when no other input segment
  // meets the open sight lines qa, qb or the open triangle qab. With qa and qb clear, a segment
  // reaches the open triangle only through an endpoint inside it (a valid PSLG's segments do not
  // cross ab; one through a corner a or b into the triangle ends inside it or leaves through qa
  // or qb), and then it hides part of ab from q. Segments at q itself hide nothing: a sight line
  // leaves q along no other segment.
  // Returns -1 when visible, else the input segment that hides part of ab from q.
  int hidden_from_subsegment(Index q, const Point2& a, const Point2& b, int segment) const {
    const Segment& s = in_.segments[static_cast<std::size_t>(segment)];
    if (q == s.a || q == s.b || r_.segment[q] == segment) return -1;
    const Point2& v = r_.points[q];
    const int o = exact::orient(v, a, b);
    // q on ab's line: encroaching, it lies on closed ab, on ab's input segment (the first clause).
    if (o == 0) return -1;
    BBox box = rtree::box_of(v, a);
    bg::expand(box, rtree::box_of(a, b));
    std::vector<SubValue> hits;
    input_tree_.query(bgi::intersects(box), std::back_inserter(hits));
    for (const SubValue& h : hits) {
      const int t = static_cast<int>(h.second);
      if (t == segment || t == r_.segment[q]) continue;
      const Point2& c = in_.points[in_.segments[h.second].a];
      const Point2& d = in_.points[in_.segments[h.second].b];
      // A sight line along segment t between two of its points is the first clause's: both on it.
      const auto on = [&](const Point2& w) {
        return exact::orient(c, d, w) == 0 && exact::dot_sign(c, d, c, w) >= 0 && exact::dot_sign(d, c, d, w) >= 0;
      };
      const bool q_on = on(v);
      if ((open_segment_meets(v, a, c, d) && !(q_on && on(a))) || (open_segment_meets(v, b, c, d) && !(q_on && on(b)))) {
        return t;
      }
      for (const Point2* w : {&c, &d}) {
        if (exact::orient(v, a, *w) == o && exact::orient(a, b, *w) == o && exact::orient(b, v, *w) == o) return t;
      }
    }
    return -1;
  }
  // Miller (section 6.2): (CONFORMALITY') counts visible encroachers only, and the engine lists
  // the encroached subsegments its circumcenter's cavity reaches in the constrained Delaunay
  // triangulation. A subsegment the log leaves out is a false omission only when p certainly
  // sees it: both endpoints and the (rounded) midpoint visible (issue 22: the replay counted
  // subsegments hidden behind another of the same cluster).
  bool certainly_visible(const Point2& p, std::uint64_t key) const {
    const Sub& s = subs_.at(key);
    const Point2& a = r_.points[s.a];
    const Point2& b = r_.points[s.b];
    const Point2 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    return sees(p, a, s.segment) && sees(p, b, s.segment) && sees(p, m, s.segment);
  }
  // Every listed subsegment encroached, every unlisted encroached one not certainly visible.
  bool miller_listing_true(const Point2& p, const std::vector<std::uint64_t>& listed,
                           const std::vector<std::uint64_t>& actual) const {
    if (!std::includes(actual.begin(), actual.end(), listed.begin(), listed.end())) return false;
    for (std::uint64_t k : actual) {
      if (!std::binary_search(listed.begin(), listed.end(), k) && certainly_visible(p, k)) return false;
    }
    return true;
  }
  // ---- issue #22 req 1: a circumcenter's triangle and its quality test, re-derived ----------
  struct Tri {
    Index v[3];
    Point2 p[3];          // counter-clockwise
    Rational len2[3];     // squared length of the edge opposite corner k
    Rational ox, oy, r2;  // the exact circumcenter and squared circumradius (exact_circle())
    bool circle_ready = false;
    // Outward-rounded enclosures of the circumcenter's offset from corner 0 and of the squared
    // circumradius (the fast path; `enclosed` false when the orientation's enclosure touches 0).
    outward::Interval ux{0, 0}, uy{0, 0}, r2i{0, 0};
    bool enclosed = false;
  };
  // The exact circumcenter and circumradius, computed on first use (GMP rationals).
  static void exact_circle(Tri& t) {
    if (t.circle_ready) return;
    exact::circumcenter(t.p[0], t.p[1], t.p[2], t.ox, t.oy);
    const Rational ux = t.ox - Rational(t.p[0].x), uy = t.oy - Rational(t.p[0].y);
    t.r2 = ux * ux + uy * uy;
    t.circle_ready = true;
  }
  // Enclosures of the circumcenter's offset u from corner a (u = (c'y |b'|^2 - b'y |c'|^2,
  // b'x |c'|^2 - c'x |b'|^2) / (2 b' x c'), b' = b - a, c' = c - a), in outward-rounded doubles.
  static void enclose_circle(Tri& t) {
    using outward::Interval;
    const auto diff = [](double x, double y) { return Interval{outward::down(x - y), outward::up(x - y)}; };
    const Interval bx = diff(t.p[1].x, t.p[0].x), by = diff(t.p[1].y, t.p[0].y);
    const Interval cx = diff(t.p[2].x, t.p[0].x), cy = diff(t.p[2].y, t.p[0].y);
    const Interval b2 = outward::square(bx) + outward::square(by), c2 = outward::square(cx) + outward::square(cy);
    const Interval d = (bx * cy - by * cx) * outward::point(2);
    if (!(d.lo > 0)) return;
    t.ux = outward::divide_by_positive(cy * b2 - by * c2, d);
    t.uy = outward::divide_by_positive(bx * c2 - cx * b2, d);
    t.r2i = outward::square(t.ux) + outward::square(t.uy);
    t.enclosed = std::isfinite(t.r2i.hi);
  }
  // Is p the double that §2.3's circumcenter construction returns for t? The construction the
  // engines document (engine/kernel/constructions.h: Triangle's findcircumcenter, relative to a
  // corner a, differences scaled by 2^-e when they leave [2^-250, 2^250]), restated here:
  //   u = b - a, v = c - a (rounded), x = a.x + 2^e (v.y |u|^2 - u.y |v|^2) / (2 (u.x v.y - u.y v.x)).
  // Evaluated with outward rounding from the same rounded differences, each enclosure holds the
  // double the construction's own rounded operation gives (round-to-nearest is monotone and its
  // operands lie in the operands' enclosures), so the construction's result lies in the box.
  // Which corner the engine took as a is not logged: p must lie in one of the three boxes (the
  // order of the other two does not matter: swapping them negates numerator and denominator,
  // exactly). A correctly rounded circumcenter lies in each box too. No tolerance: Inside,
  // Outside every box, or Unknown where an enclosure left the normal doubles.
  enum class Built : std::uint8_t { Inside, Outside, Unknown };
  static Built construction_encloses(const Tri& t, const Point2& p) {
    using outward::Interval;
    bool unknown = false;
    for (int k = 0; k < 3; ++k) {
      const Point2& a = t.p[k];
      const Point2& b = t.p[(k + 1) % 3];
      const Point2& c = t.p[(k + 2) % 3];
      double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
      const double m = std::max({std::fabs(ux), std::fabs(uy), std::fabs(vx), std::fabs(vy)});
      int e = 0;
      if (m != 0 && std::isfinite(m) && (m < 0x1p-250 || m > 0x1p250)) {
        e = std::ilogb(m);
        ux = std::ldexp(ux, -e);
        uy = std::ldexp(uy, -e);
        vx = std::ldexp(vx, -e);
        vy = std::ldexp(vy, -e);
      }
      const Interval Ux = outward::point(ux), Uy = outward::point(uy), Vx = outward::point(vx), Vy = outward::point(vy);
      const Interval u2 = Ux * Ux + Uy * Uy, v2 = Vx * Vx + Vy * Vy;
      const Interval d = (Ux * Vy - Uy * Vx) * outward::point(2);
      if (!(d.lo > 0) || !std::isfinite(d.hi)) {
        unknown = true;
        continue;
      }
      const Interval qx = outward::divide_by_positive(Vy * u2 - Uy * v2, d);
      const Interval qy = outward::divide_by_positive(Ux * v2 - Vx * u2, d);
      // 2^e q, exact while it stays a normal double (or zero).
      const auto scaled = [e](double q, bool& ok) {
        const double r = std::ldexp(q, e);
        ok = ok && std::isfinite(r) && (r == 0 || std::fabs(r) >= std::numeric_limits<double>::min()) &&
             (q == 0 || std::fabs(q) >= std::numeric_limits<double>::min());
        return r;
      };
      bool ok = true;
      const Interval sx{scaled(qx.lo, ok), scaled(qx.hi, ok)}, sy{scaled(qy.lo, ok), scaled(qy.hi, ok)};
      if (!ok) {
        unknown = true;
        continue;
      }
      const Interval X = outward::point(a.x) + sx, Y = outward::point(a.y) + sy;
      if (X.lo <= p.x && p.x <= X.hi && Y.lo <= p.y && p.y <= Y.hi) return Built::Inside;
    }
    return unknown ? Built::Unknown : Built::Outside;
  }
  // False when the corners are collinear (no circumcircle). Corners must be committed.
  bool make_tri(const Index (&ids)[3], Tri& t) const {
    for (int k = 0; k < 3; ++k) {
      t.v[k] = ids[k];
      t.p[k] = r_.points[ids[k]];
    }
    const int o = exact::orient(t.p[0], t.p[1], t.p[2]);
    if (o == 0) return false;
    if (o < 0) {
      std::swap(t.v[1], t.v[2]);
      std::swap(t.p[1], t.p[2]);
    }
    for (int k = 0; k < 3; ++k) exact::squared_distance(t.p[(k + 1) % 3], t.p[(k + 2) % 3], t.len2[k]);
    enclose_circle(t);
    return true;
  }
  // The corner of t opposite edge {a, b}, or -1.
  static int corner_opposite(const Tri& t, Index a, Index b) {
    for (int k = 0; k < 3; ++k) {
      if (edge_key(t.v[(k + 1) % 3], t.v[(k + 2) % 3]) == edge_key(a, b)) return k;
    }
    return -1;
  }
  // The angle at corner k against a bound, certified (verify/mesh/angle_bound.h): the rigorous
  // cosine enclosure first, the exact cosine when it cannot tell.
  static AngleBound::Order angle_vs(const Tri& t, int k, const AngleBound& bound) {
    const Point2& r = t.p[k];
    const Point2& a = t.p[(k + 1) % 3];
    const Point2& c = t.p[(k + 2) % 3];
    double lo = 0, hi = 0;
    if (rounded::cosine_enclosure(r, a, c, lo, hi)) {
      if (const auto o = bound.compare_enclosure(lo, hi)) return *o;
    }
    Rational dot;
    exact::dot(r, a, c, dot);
    return bound.compare(dot, t.len2[(k + 1) % 3] * t.len2[(k + 2) % 3]);
  }
  // Is the angle at corner k within kAngleTolDeg of `deg`? nullopt: not decided.
  static std::optional<bool> angle_is(const Tri& t, int k, double deg) {
    if (!std::isfinite(deg)) return false;
    const double tol = angle_slack_deg(t);
    // Fast path: the rigorous cosine enclosure, through acos (glibc's is within 1 ulp) and the
    // conversion to degrees, widened by 1e-12 relative -- thousands of times those errors --
    // settles every angle not within 1e-12 of the tolerance's ends; those go to the certified
    // comparison.
    double clo = 0, chi = 0;
    if (rounded::cosine_enclosure(t.p[k], t.p[(k + 1) % 3], t.p[(k + 2) % 3], clo, chi)) {
      constexpr double kDeg = 57.295779513082320876798154814105;
      const double a_lo = std::acos(std::clamp(chi, -1.0, 1.0)) * kDeg, a_hi = std::acos(std::clamp(clo, -1.0, 1.0)) * kDeg;
      const double lo = a_lo - 1e-12 * std::abs(a_lo) - 1e-300, hi = a_hi + 1e-12 * std::abs(a_hi) + 1e-300;
      if (lo >= deg - tol && hi <= deg + tol) return true;
      if (hi < deg - tol || lo > deg + tol) return false;
    }
    const AngleBound lo(std::clamp(deg - tol, 0.0, 180.0)), hi(std::clamp(deg + tol, 0.0, 180.0));
    const AngleBound::Order a = angle_vs(t, k, lo), b = angle_vs(t, k, hi);
    if (a == AngleBound::Order::Undecided || b == AngleBound::Order::Undecided) return std::nullopt;
    return a != AngleBound::Order::Below && b != AngleBound::Order::Above;
  }
  // The engine measures a triangle in floating point from its corners' coordinates: a length
  // or a circumcenter is off by a few ulps of the coordinates, an angle by about those ulps over
  // the shortest edge (radians). These are the slacks the replay grants the log's measurements
  // (beyond kConstructionTol / kAngleTolDeg): 16 ulps of the largest coordinate.
  static double coordinate_slack(const Tri& t) {
    double m = 0;
    for (const Point2& p : t.p) m = std::max({m, std::abs(p.x), std::abs(p.y)});
    return 16 * ulp_of(m);
  }
  static double angle_slack_deg(const Tri& t) {
    const double shortest = std::sqrt(exact::approx(std::min({t.len2[0], t.len2[1], t.len2[2]})));
    return kAngleTolDeg + 57.295779513082320876798154814105 * coordinate_slack(t) / shortest;
  }
  // Are edges k and j of t exactly equally long (either may be named the shortest)?
  static bool lengths_tie(const Tri& t, int k, int j) { return t.len2[k] == t.len2[j]; }
  // (QUALITY') of §5.1 as §6.1 restates it on the imaginary input: the angle opposite edge ab
  // is skipped when a and b are midpoints (not off-center points) on distinct imaginary input
  // segments that share an imaginary input endpoint x with the angle between them at x at most
  // π/3 (cos >= 1/2, exactly: dot >= 0 and 4 dot^2 >= |u|^2 |v|^2).
  bool skipped(Index a, Index b) const {
    if (r_.kind[a] != LoggedKind::Midpoint || r_.kind[b] != LoggedKind::Midpoint) return false;
    const int ja = a < vertex_imag_.size() ? vertex_imag_[a] : -1, jb = b < vertex_imag_.size() ? vertex_imag_[b] : -1;
    if (ja < 0 || jb < 0 || ja == jb) return false;
    const auto [a1, a2] = imag_segs_[static_cast<std::size_t>(ja)];
    const auto [b1, b2] = imag_segs_[static_cast<std::size_t>(jb)];
    Index x = kNoIndex;
    if (a1 == b1 || a1 == b2) {
      x = a1;
    } else if (a2 == b1 || a2 == b2) {
      x = a2;
    }
    if (x == kNoIndex) return false;
    const Index ya = a1 == x ? a2 : a1, yb = b1 == x ? b2 : b1;
    if (x >= r_.points.size() || ya >= r_.points.size() || yb >= r_.points.size()) return false;
    Rational dot, u2, v2;
    exact::dot(r_.points[x], r_.points[ya], r_.points[yb], dot);
    if (dot < 0) return false;
    exact::squared_distance(r_.points[x], r_.points[ya], u2);
    exact::squared_distance(r_.points[x], r_.points[yb], v2);
    return 4 * dot * dot >= u2 * v2;
  }
  // The size bounds (--max-area, --max-edge): a triangle attacked for its size is bad without a
  // small angle. Exact.
  bool too_big(const Tri& t) const {
    if (opt_.max_area > 0) {
      Rational c;
      exact::cross(t.p[0], t.p[1], t.p[2], c);
      if (c > 2 * Rational(opt_.max_area)) return true;
    }
    if (opt_.max_edge > 0) {
      const Rational m2 = Rational(opt_.max_edge) * Rational(opt_.max_edge);
      for (const Rational& l : t.len2) {
        if (l > m2) return true;
      }
    }
    return false;
  }
  // The run's quality test on t: bad (nullopt: not decided, `why` says why), and the corner
  // whose angle made it bad (-1: its size, or Chew's circumradius; -2: bad, corner not decided).
  struct Quality {
    std::optional<bool> bad;
    int corner = -1;
    std::string why;
  };
  Quality assess(const Tri& t) const {
    Quality q;
    if (rule_ == Rule::Unknown) {
      q.why = opt_.engine.empty() ? "the engine is not known (no run.json, no --engine): its quality test is not"
                                  : "engine " + opt_.engine + " has no quality test the replay knows";
      return q;
    }
    if (rule_ == Rule::Chew) {
      // Chew (§1.2): bad when the circumradius exceeds h, exactly.
      if (!(opt_.chew_h > 0)) {
        q.why = "Chew's h is not known (run.json's engine_report.h)";
        return q;
      }
      Tri& u = const_cast<Tri&>(t);  // the exact circle is a cache of t's own values
      exact_circle(u);
      q.bad = t.r2 > Rational(opt_.chew_h) * Rational(opt_.chew_h) || too_big(t);
      return q;
    }
    if (!kappa_) {
      q.why = rule_ == Rule::Ruppert ? "kappa is not known (run.json, --kappa)" : "kappa-hat is not known (run.json, --kappa-hat)";
      return q;
    }
    if (too_big(t)) {
      q.bad = true;
      return q;
    }
    // Corners from the shortest opposite edge up (the smallest angle first), as (QUALITY)
    // attacks the smallest angle and (QUALITY') the smallest it does not skip.
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int x, int y) { return t.len2[x] < t.len2[y] || (t.len2[x] == t.len2[y] && x < y); });
    bool undecided = false;
    for (int c : order) {
      const AngleBound::Order o = angle_vs(t, c, *kappa_);
      if (o == AngleBound::Order::Undecided) {
        undecided = true;
        continue;
      }
      if (o != AngleBound::Order::Below) continue;
      if (rule_ == Rule::Adaptive && skipped(t.v[(c + 1) % 3], t.v[(c + 2) % 3])) continue;
      q.bad = true;
      q.corner = undecided ? -2 : c;
      return q;
    }
    if (undecided) {
      q.why = "an angle could not be compared with kappa (angle_bound.h's last precision)";
      return q;
    }
    q.bad = false;
    return q;
  }
  // Is some angle of t that (QUALITY') would not skip within the engine's measuring slack of
  // κ (angle_slack_deg)? The engine decides "below κ" on its floating-point angle
  // (engine-independent statement: a measurement, quality.h's), so a triangle within that slack
  // of κ may be judged either way by it: such claims are counted (`within_rounding`) and leave
  // the part undecided.
  bool near_kappa(const Tri& t) const {
    if (!kappa_) return false;
    const double s = angle_slack_deg(t);
    const AngleBound lo(std::clamp(kappa_->degrees() - s, 0.0, 180.0)), hi(std::clamp(kappa_->degrees() + s, 0.0, 180.0));
    for (int c = 0; c < 3; ++c) {
      if (rule_ == Rule::Adaptive && skipped(t.v[(c + 1) % 3], t.v[(c + 2) % 3])) continue;
      if (angle_vs(t, c, lo) != AngleBound::Order::Below && angle_vs(t, c, hi) != AngleBound::Order::Above) return true;
    }
    return false;
  }
  // Is every angle the run's rule does not skip either at least kappa or within the measuring
  // slack of it (none certainly below kappa - slack)? A bad triangle of which this holds may
  // have passed the engine's floating-point test.
  bool bad_only_within_slack(const Tri& t) const {
    if (!kappa_) return false;
    const AngleBound lo(std::clamp(kappa_->degrees() - angle_slack_deg(t), 0.0, 180.0));
    for (int c = 0; c < 3; ++c) {
      if (rule_ == Rule::Adaptive && skipped(t.v[(c + 1) % 3], t.v[(c + 2) % 3])) continue;
      if (angle_vs(t, c, lo) == AngleBound::Order::Below) return false;
    }
    return true;
  }
  void build_triangulation() {
    if (tri_built_) return;
    tri_built_ = true;
    std::vector<std::pair<Index, Index>> segs;
    segs.reserve(in_.segments.size());
    for (const Segment& sg : in_.segments) segs.emplace_back(sg.a, sg.b);
    tri_.build(r_.points, segs, in_.holes);
  }
  bool mesh_has(const Index (&v)[3]) {
    if (mesh_tris_.empty() && !mesh_.triangles.empty()) {
      for (const auto& t : mesh_.triangles) {
        std::array<Index, 3> k{t.v[0], t.v[1], t.v[2]};
        std::sort(k.begin(), k.end());
        mesh_tris_.insert(k);
      }
    }
    std::array<Index, 3> k{v[0], v[1], v[2]};
    std::sort(k.begin(), k.end());
    return mesh_tris_.count(k) > 0;
  }
  json tri_json(const Tri& t) const {
    json j = json::array();
    for (int k = 0; k < 3; ++k) j.push_back(json{{"id", t.v[k]}, {"x", t.p[k].x}, {"y", t.p[k].y}});
    return j;
  }

  // Counts an event whose claim of kind `part` could not be decided (the part is then undecided).
  static void undecided(Part& part, const std::string& why) {
    part.undecidable = true;
    part.extra["undecided_events"] = part.extra.value("undecided_events", 0) + 1;
    if (!part.extra.contains("not_decided")) part.extra["not_decided"] = why;
  }

  // Where a circumcenter lies, against what its event says (before it is inserted): a committed
  // one in the domain, on no committed point and no current subsegment, and for the engines that
  // yield encroaching nothing (§2.3: a point that encroaches is not committed); a rejected one's
  // reason true, in the order the refinement loop tests them (engine-independent statement:
  // encroachment first for the engines that yield, then the hull, a committed point, the domain,
  // a subsegment).
  void check_placement(const LoggedEvent& e, std::size_t actual) {
    using W = ReplayTriangulation::Where;
    if (!tri_.ok()) {
      undecided(place_, "the replay's triangulation failed: " + tri_.error());
      return;
    }
    const ReplayTriangulation::Location loc = tri_.locate(e.p, e.tri[0] < r_.points.size() ? e.tri[0] : kNoIndex);
    std::string problem;
    bool open = false;
    if (e.kind == LoggedKind::Circumcenter) {
      if (loc.where == W::OutsideHull) {
        problem = "committed outside the convex hull of the committed points";
      } else if (loc.where == W::Vertex) {
        problem = "committed on a committed point";
      } else if (loc.where == W::ConstrainedEdge) {
        problem = "committed on a current subsegment";
      } else if (loc.in_domain < 0) {
        open = true;
      } else if (loc.in_domain == 0) {
        problem = "committed outside the domain";
      } else if (yields_ && actual > 0) {
        problem = "committed although it encroaches a current subsegment";
      }
    } else if (e.reason != "encroaches") {  // `encroaches`: the rejected_encroaches part
      if (yields_ && actual > 0) {
        problem = "it encroaches a current subsegment, which the engines that yield test first: the reason is "
                  "`encroaches`";
      } else if (e.reason == "outside-hull") {
        if (loc.where != W::OutsideHull) problem = "it lies inside the convex hull of the committed points";
      } else if (e.reason == "precision") {
        if (loc.where != W::Vertex) problem = "it is no committed point";
      } else if (e.reason == "outside-domain") {
        if (loc.where == W::OutsideHull || loc.where == W::Vertex) {
          problem = loc.where == W::Vertex ? "it is a committed point" : "it lies outside the convex hull";
        } else if (loc.where == W::ConstrainedEdge) {
          if (loc.both_in < 0) {
            open = true;
          } else if (loc.both_in == 1) {
            problem = "it lies on a current subsegment inside the domain";
          }
        } else if (loc.in_domain < 0) {
          open = true;
        } else if (loc.in_domain == 1) {
          problem = "it lies inside the domain";
        }
      } else if (e.reason == "on-segment") {
        if (loc.where != W::ConstrainedEdge) problem = "it lies on no current subsegment";
      } else {
        problem = "unknown reason";
      }
    }
    if (open) undecided(place_, "the domain side of a face could not be learnt");
    if (!problem.empty()) {
      place_.add([&] {
        json w = event_json(e);
        if (e.kind == LoggedKind::Rejected) w["reason"] = e.reason;
        w["problem"] = problem;
        return w;
      });
    }
  }

  // Every claim of a circumcenter event about its triangle, re-derived (the corners are
  // committed). The checks see the triangulation just before the event.
  void rederive(const LoggedEvent& e, ReplayedEvent& out) {
    Tri t;
    if (!make_tri(e.tri, t)) {
      circ_.add([&] {
        json w = event_json(e);
        w["triangle"] = json::array({e.tri[0], e.tri[1], e.tri[2]});
        w["problem"] = "its corners are collinear: it has no circumcenter";
        return w;
      });
      return;
    }
    (void)out;
    // The point: the triangle's circumcenter, as constructed (rounded): inside the enclosure of
    // the construction's double (construction_encloses), or, where that enclosure left the
    // normal doubles, within the exact tolerance kConstructionTol -- accepted then only as
    // undecided, never as a pass.
    {
      const Built built = construction_encloses(t, e.p);
      Rational d2;
      bool off = built == Built::Outside;
      if (built == Built::Unknown) {
        exact_circle(t);
        const double u = coordinate_slack(t);
        const Rational dx = Rational(e.p.x) - t.ox, dy = Rational(e.p.y) - t.oy;
        d2 = dx * dx + dy * dy;
        off = d2 > Rational(kConstructionTol) * Rational(kConstructionTol) * t.r2 + Rational(u) * Rational(u);
        if (!off) undecided(circ_, "the construction's enclosure left the normal doubles; the point is within 1e-9 of the circumradius of the exact circumcenter");
      }
      if (off) {
        exact_circle(t);
        const Rational dx = Rational(e.p.x) - t.ox, dy = Rational(e.p.y) - t.oy;
        d2 = dx * dx + dy * dy;
        circ_.add([&] {
          json w = event_json(e);
          w["triangle"] = tri_json(t);
          w["problem"] = "not the double the circumcenter construction gives from any corner (outside its enclosure)";
          w["exact_circumcenter"] = {basic::rational_json(t.ox), basic::rational_json(t.oy)};
          w["squared_distance_to_it"] = basic::rational_json(d2);
          w["squared_circumradius"] = basic::rational_json(t.r2);
          return w;
        });
      }
    }
    // The measures the log states.
    {
      std::string problem;
      bool open = false;
      int shortest = 0;
      for (int k = 1; k < 3; ++k) {
        if (t.len2[k] < t.len2[shortest]) shortest = k;
      }
      const int ks = corner_opposite(t, e.short_a, e.short_b);
      // The circumradius, as the engines log it: |p - corner| for the logged point p and one
      // corner (engine/refine/observer.h: kernel::distance, a hypot; glibc documents hypot within
      // 1 ulp), so within kLengthUlps ulps of the exact distance to some corner, decided by
      // squares -- the outward enclosure first, exact rationals where it cannot tell. No relative
      // tolerance.
      bool radius_ok = false;
      const double l = e.circumradius;
      if (l >= 0 && std::isfinite(l)) {
        const double slack = kLengthUlps * ulp_of(l);
        const double lo = l > slack ? outward::down(l - slack) : 0, hi = outward::up(l + slack);
        for (int k = 0; k < 3 && !radius_ok; ++k) {
          const outward::Interval d2 = outward::squared_distance(e.p.x, e.p.y, t.p[k].x, t.p[k].y);
          const bool inside = outward::up(lo * lo) <= d2.lo && d2.hi <= outward::down(hi * hi);
          const bool outside = d2.hi < outward::down(lo * lo) || d2.lo > outward::up(hi * hi);
          if (inside) {
            radius_ok = true;
          } else if (!outside) {
            Rational exact2;
            exact::squared_distance(e.p, t.p[k], exact2);
            radius_ok = length_matches(l, exact2);
          }
        }
      }
      if (!radius_ok) {
        problem = "circumradius is not the triangle's";
      } else if (ks < 0) {
        problem = "short_edge is not an edge of the triangle";
      } else if (!lengths_tie(t, ks, shortest)) {
        problem = "short_edge is not its shortest edge";
      } else if (const auto a = angle_is(t, ks, e.min_angle_deg); !a) {
        open = true;
      } else if (!*a) {
        problem = "min_angle_deg is not its smallest angle";
      }
      if (problem.empty() && e.bad_a != kNoIndex) {
        const int kb = corner_opposite(t, e.bad_a, e.bad_b);
        if (kb < 0) {
          problem = "bad_edge is not an edge of the triangle";
        } else if (const auto a = angle_is(t, kb, e.bad_angle_deg); !a) {
          open = true;
        } else if (!*a) {
          problem = "bad_angle_deg is not the angle opposite bad_edge";
        }
      }
      if (open) undecided(meas_, "an angle could not be compared with the logged degrees");
      if (!problem.empty()) {
        meas_.add([&] {
          json w = event_json(e);
          w["triangle"] = tri_json(t);
          w["problem"] = problem;
          w["logged"] = json{{"circumradius", e.circumradius},
                             {"short_edge", {e.short_a, e.short_b}},
                             {"min_angle_deg", e.min_angle_deg}};
          if (e.bad_a != kNoIndex) w["logged"]["bad_edge"] = {e.bad_a, e.bad_b};
          exact_circle(t);
          w["squared_circumradius"] = basic::rational_json(t.r2);
          return w;
        });
      }
    }
    // In the mesh at this step: constrained Delaunay (Delaunay, for the engines that yield, as
    // conformality_first makes sure) and inside the domain.
    if (!tri_.ok()) {
      undecided(pres_, "the replay's triangulation failed: " + tri_.error());
    } else {
      const ReplayTriangulation::Present pr = tri_.present(e.tri[0], e.tri[1], e.tri[2]);
      using P = ReplayTriangulation::Presence;
      std::string problem;
      if (pr.presence == P::Undecided) {
        undecided(pres_, pr.why);
      } else if (pr.presence == P::Absent) {
        problem = "not a triangle of the mesh at this step: " + pr.why;
      } else if (pr.in_domain < 0) {
        undecided(pres_, "the domain side of a face could not be learnt");
      } else if (pr.in_domain == 0) {
        problem = "a triangle outside the domain, which is not refined";
      } else if (pr.presence == P::Tie) {
        pres_.extra["cocircular_ties"] = pres_.extra.value("cocircular_ties", 0) + 1;
      }
      if (!problem.empty()) {
        pres_.add([&] {
          json w = event_json(e);
          w["triangle"] = tri_json(t);
          w["problem"] = problem;
          return w;
        });
      }
    }
    // Its quality test fails, at the angle the log names.
    const Quality q = assess(t);
    if (!q.bad) {
      undecided(qual_, q.why);
    } else if (!*q.bad && rule_ != Rule::Chew && near_kappa(t)) {
      // Exactly the triangle passes, but within the engine's measuring slack of κ: the engine
      // may have judged it bad by its rounding. Neither a true claim nor one the replay can
      // call false of a floating-point test: undecided, counted (no slack is a pass).
      qual_.extra["within_rounding"] = qual_.extra.value("within_rounding", 0) + 1;
      undecided(qual_, "a triangle that passes the quality test exactly lies within the engine's measuring slack of "
                       "kappa (within_rounding): its floating-point test may have judged it bad");
    } else if (!*q.bad) {
      qual_.add([&] {
        json w = event_json(e);
        w["triangle"] = tri_json(t);
        w["problem"] = "the triangle passes the run's quality test";
        return w;
      });
    } else if (q.corner >= 0) {
      const Index ea = e.bad_a != kNoIndex ? e.bad_a : e.short_a, eb = e.bad_a != kNoIndex ? e.bad_b : e.short_b;
      const int k = corner_opposite(t, ea, eb);
      if (k < 0 || !lengths_tie(t, k, q.corner)) {
        qual_.add([&] {
          json w = event_json(e);
          w["triangle"] = tri_json(t);
          w["problem"] = rule_ == Rule::Adaptive ? "the log names another angle than the smallest one (QUALITY') does not skip"
                                                 : "the log names another angle than the smallest";
          w["attacked_edge"] = {t.v[(q.corner + 1) % 3], t.v[(q.corner + 2) % 3]};
          return w;
        });
      }
    }
  }

  // After the last event of a run that ended ok: nothing the log omits was required.
  void final_state() {
    Part& f = fstate_;
    std::string skip;
    if (!r_.complete) {
      skip = log_.truncated ? "the log was cut by its size budget" : "the replay stopped early";
    } else if (opt_.run_status.empty()) {
      skip = "the run's status is not known (no run.json beside the log)";
    } else if (opt_.run_status != "ok") {
      skip = "the run ended " + opt_.run_status + ", not ok: refinement was not finished";
    }
    if (!skip.empty()) {
      f.extra["not_checked"] = skip;
      return;
    }
    build_triangulation();
    if (!tri_.ok()) {
      undecided(f, "the replay's triangulation failed: " + tri_.error());
      return;
    }
    std::size_t faces = 0, open = 0, tied_bad = 0, left_after_rejection = 0;
    std::string why;
    const bool sizes = opt_.max_area > 0 || opt_.max_edge > 0;
    tri_.for_each_domain_face([&](const Index (&v)[3], bool tied) {
      ++faces;
      // Fast path (no exact construction): every angle certified at least κ by the rigorous
      // cosine enclosures, and no size bound: good under (QUALITY) and (QUALITY').
      if (kappa_ && !sizes && rule_ != Rule::Chew) {
        bool good = true;
        for (int k = 0; k < 3 && good; ++k) {
          double lo = 0, hi = 0;
          const Point2& r = r_.points[v[k]];
          const Point2& a = r_.points[v[(k + 1) % 3]];
          const Point2& c = r_.points[v[(k + 2) % 3]];
          const auto o = rounded::cosine_enclosure(r, a, c, lo, hi) ? kappa_->compare_enclosure(lo, hi) : std::nullopt;
          good = o && *o == AngleBound::Order::Above;
        }
        if (good) return;
      }
      Tri t;
      if (!make_tri(v, t)) return;
      const Quality q = assess(t);
      if (!q.bad) {
        ++open;
        if (why.empty()) why = q.why;
        return;
      }
      if (!*q.bad) return;
      // A triangle whose circumcenter was last rejected for another reason than encroachment
      // (outside the hull or the domain, on a segment), or committed without destroying it (Chew:
      // a circumcenter hidden behind a segment, committed in the domain), is not attempted again:
      // the refinement loop drops it (only a yield makes it reconsider the triangle, §2.3
      // Figure 4(l)), so it may stay bad; counted, not a defect. After a rejection for
      // encroachment it is attempted again while it exists: still present and bad, an event is
      // missing.
      {
        std::array<Index, 3> k{v[0], v[1], v[2]};
        std::sort(k.begin(), k.end());
        const auto it = last_attempt_.find(k);
        if (it != last_attempt_.end() && it->second != "encroaches") {
          ++left_after_rejection;
          return;
        }
      }
      // At a cocircular tie the run's triangulation may be another one: the mesh's triangles say.
      if (tied && !mesh_has(v)) {
        ++tied_bad;
        return;
      }
      if (q.corner >= 0 && bad_only_within_slack(t)) {
        // Bad exactly, but only by angles within the engine's measuring slack of kappa: its
        // floating-point test may have judged it good, so "nothing is left to refine" is neither
        // shown true nor false: undecided, as the quality part does for the converse (no slack
        // is a pass). A triangle with an angle below kappa beyond the slack is a defect.
        f.extra["within_rounding"] = f.extra.value("within_rounding", 0) + 1;
        ++open;
        if (why.empty()) {
          why = "a triangle bad exactly lies within the engine's measuring slack of kappa (within_rounding): its "
                "floating-point test may have judged it good";
        }
        return;
      }
      f.add([&] {
        json w{{"problem", "a triangle of the domain is bad after the last event"}, {"triangle", tri_json(t)}};
        return w;
      });
    });
    if (open > 0) undecided(f, why);
    f.extra["faces"] = faces;
    if (tied_bad > 0) f.extra["bad_tied_faces_not_in_the_mesh"] = tied_bad;
    f.extra["bad_faces_left_after_an_attempt"] = left_after_rejection;
    if (yields_) {
      for (std::uint64_t key : encroached_) {
        const Sub& s = subs_.at(key);
        f.add([&] {
          return json{{"problem", "a current subsegment is encroached after the last event"}, {"subsegment", {s.a, s.b}}};
        });
      }
    } else if (opt_.engine == "miller") {
      // (CONFORMALITY') splits for visible encroachers only: in the constrained Delaunay
      // triangulation those are the apices beside the subsegment (§6.2).
      tri_.for_each_constrained_edge([&](Index a, Index b, Index x, Index y) {
        for (Index v : {x, y}) {
          if (v == kNoIndex || !encroaches(r_.points[a], r_.points[b], r_.points[v])) continue;
          f.add([&] {
            return json{{"problem", "a current subsegment is encroached by a visible point after the last event"},
                        {"subsegment", {a, b}},
                        {"by", v}};
          });
        }
      });
    } else if (opt_.engine == "chew") {
      f.extra["encroachment"] = "not checked: chew has no encroachment rule";
    }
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
  Rule rule_;
  std::optional<AngleBound> kappa_;  // κ (Ruppert) or κ̂ (adaptive) of the run, when known
  EventReplay r_;
  // Issue #22 req 1: the replay's triangulation of the committed points with the current
  // subsegments as constraints (built when the input section ends).
  ReplayTriangulation tri_;
  bool tri_built_ = false;
  std::vector<std::pair<Index, Index>> imag_segs_;  // §6.1's imaginary input segments, by index
  std::vector<int> vertex_imag_;                    // per committed id: a split point's imaginary segment
  std::set<std::array<Index, 3>> mesh_tris_;        // the mesh's triangles, sorted corners (final state)
  // Per triangle attempted (sorted corners): the last attempt's outcome ("committed" or the
  // rejection's reason), for the final state.
  std::map<std::array<Index, 3>, std::string> last_attempt_;
  // The engines that yield (DelaunayEncroachment: ruppert*, adaptive, adaptive-shells): every
  // committed point encroaching a current subsegment makes (CONFORMALITY) run first.
  bool yields_ = false;
  Part circ_{"circumcenter", "each circumcenter (committed or rejected) is the double the circumcenter construction "
                             "gives for its triangle (inside the construction's outward-rounded enclosure from a "
                             "corner; undecided where that enclosure leaves the normal doubles)"};
  Part meas_{"measures", "each circumcenter's circumradius (|p - corner| within 4 ulps), short_edge (a shortest "
                         "edge), min_angle_deg (the angle opposite it) and bad_edge / bad_angle_deg (within the rounding "
                         "of their computation) are its triangle's"};
  Part pres_{"present", "each circumcenter's triangle is a triangle of the mesh at that step: constrained Delaunay "
                        "with respect to the committed points and the current subsegments (a face of the replay's "
                        "CGAL triangulation, or one of a cocircular tie), inside the domain"};
  Part qual_{"quality", "each circumcenter's triangle fails the run's quality test at that step (an angle below kappa; "
                        "(QUALITY') with its skip condition; a size bound; Chew's R > h), at the angle the log names"};
  Part first_{"conformality_first", "no circumcenter is attempted while a current subsegment is encroached by a "
                                    "committed point (the engines that yield: (CONFORMALITY) runs first, §2.3)"};
  Part place_{"placement", "each committed circumcenter lies in the domain, on no committed point or current "
                           "subsegment (for the engines that yield: encroaching nothing); each rejection's reason is "
                           "true at that moment"};
  Part fstate_{"final_state", "after the last event of a run that ended ok, no triangle of the domain is bad under the "
                              "run's rule and no current subsegment is encroached (miller: by a visible point)"};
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
  Part enc_by{"encroached_by", "each `encroached_by` point was committed and lies in the subsegment's diametral disc "
                              "(miller: and is visible to it, section 6.2's (CONFORMALITY'))"};
  Part yield{"yield", "each `yield_to_step` names an earlier circumcenter (rejected for yield, committed for "
                      "no-yield) that listed the split subsegment as encroached"};
  Part tri{"triangle", "each circumcenter's triangle has committed corners"};
  Part rej{"rejected_encroaches", "each circumcenter rejected as `encroaches` encroaches every subsegment it lists "
                                  "(at least one), each of them current"};
  Part com{"committed_encroaches", "each committed circumcenter encroaches exactly the current subsegments it lists "
                                   "(none, for the engines that yield; for miller every listed one, and every other it "
                                   "encroaches is hidden: not both endpoints and the midpoint visible)"};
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
      build_triangulation();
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
          const bool known = e.encroached_by < r_.points.size();
          const bool inside = known && encroaches(a, b, r_.points[e.encroached_by]);
          const int hider = inside && opt_.engine == "miller"
                                ? hidden_from_subsegment(e.encroached_by, a, b, out.input_segment)
                                : -1;
          if (!inside || hider >= 0) {
            enc_by.add([&] {
              json w = event_json(e);
              w["encroached_by"] = e.encroached_by;
              w["subsegment"] = json::array({e.sub_a, e.sub_b});
              w["problem"] = !known    ? "not committed"
                             : !inside ? "outside the diametral disc"
                                       : "not visible to the subsegment ((CONFORMALITY') of section 6.2)";
              if (hider >= 0) w["hidden_by_input_segment"] = hider + in_.first_index;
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
        // §6.1: an off-center split of an imaginary input segment splits it in the imaginary
        // input too (the log's `imaginary`), as a Chapter IV augmenting point splits the input
        // the loop refines; a midpoint split leaves its pieces on the segment, "finished".
        const Sub old = it->second;
        vertex_imag_.resize(std::max<std::size_t>(vertex_imag_.size(), static_cast<std::size_t>(e.id) + 1), -1);
        vertex_imag_[e.id] = old.imag;
        bool child_imaginary = false;
        int left_imag = old.imag, right_imag = old.imag;
        if ((e.imaginary && old.imaginary) || e.kind == LoggedKind::Augment) {
          child_imaginary = true;
          left_imag = static_cast<int>(imag_segs_.size());
          imag_segs_.emplace_back(e.sub_a, e.id);
          right_imag = static_cast<int>(imag_segs_.size());
          imag_segs_.emplace_back(e.id, e.sub_b);
        }
        encroached_.erase(it->first);
        remove_sub(it->first);
        add_sub(e.sub_a, e.id, e.input_segment, a, e.p, child_imaginary, left_imag);
        add_sub(e.id, e.sub_b, e.input_segment, e.p, b, child_imaginary, right_imag);
        split_of = std::make_pair(e.sub_a, e.sub_b);
        if (tri_built_) tri_.split(e.sub_a, e.sub_b, e.id, e.p);
      }
    }
    if (e.kind == LoggedKind::Circumcenter || e.kind == LoggedKind::Rejected) {
      if (std::any_of(std::begin(e.tri), std::end(e.tri), [&](Index v) { return v >= r_.points.size(); })) {
        tri.add([&] { return event_json(e); });
      } else {
        out.delaunay = circumcircle_empty(e.tri);
      }
      if (tracking_) out.some_encroached = !encroached_.empty();
      if (yields_ && tracking_ && !encroached_.empty()) {
        first_.add([&] {
          json w = event_json(e);
          const Sub& s = subs_.at(*encroached_.begin());
          w["encroached_subsegment"] = json::array({s.a, s.b});
          return w;
        });
      }
      const std::vector<std::uint64_t> actual = encroached_by(e.p);
      if (tri_built_) check_placement(e, actual.size());
      if (std::all_of(std::begin(e.tri), std::end(e.tri), [&](Index v) { return v < r_.points.size(); })) {
        rederive(e, out);
        std::array<Index, 3> k{e.tri[0], e.tri[1], e.tri[2]};
        std::sort(k.begin(), k.end());
        last_attempt_[k] = e.kind == LoggedKind::Circumcenter ? std::string("committed") : e.reason;
      }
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
      } else if (e.kind == LoggedKind::Circumcenter && listed != actual && !no_encroachment &&
                 !(opt_.engine == "miller" && miller_listing_true(e.p, listed, actual))) {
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
      vertex_imag_.resize(r_.points.size(), -1);
      if (e.kind == LoggedKind::Circumcenter && tri_built_) tri_.insert(e.id, e.p, e.tri[0] < e.id ? e.tri[0] : kNoIndex);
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
  final_state();

  std::vector<Part*> parts{&ids,  &near,   &near_d, &sub,   &rad,   &enc_by, &yield,  &tri,    &rej,
                           &com,  &fin,    &circ_,  &meas_, &pres_, &qual_,  &first_, &place_, &fstate_};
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
