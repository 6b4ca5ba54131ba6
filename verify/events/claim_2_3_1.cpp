#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "verify/events/support.h"
#include "verify/lfs/rtree.h"

namespace drlab::verify::per_event {

namespace {

namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;

// (b - a) x (p - a) for a rational p: its sign.
int orient_rational(const Point2& a, const Point2& b, const Rational& px, const Rational& py) {
  const Rational c = (Rational(b.x) - Rational(a.x)) * (py - Rational(a.y)) -
                     (Rational(b.y) - Rational(a.y)) * (px - Rational(a.x));
  return c.sign();
}

// The closed domain, as the mesh covers it (the row's hypothesis: complex and holes passed, so
// the closed triangles' union is exactly the closed domain): a point is in it when it lies in a
// closed mesh triangle, decided by exact orientations; an R-tree of the triangles' boxes
// proposes the candidates.
class ClosedDomain {
 public:
  explicit ClosedDomain(const TriMesh& m) : m_(m) {
    std::vector<std::pair<BBox, std::size_t>> boxes;
    boxes.reserve(m.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& v = m.triangles[t].v;
      BBox b = rtree::box_of(m.points[v[0]], m.points[v[1]]);
      rtree::bg::expand(b, BPoint(m.points[v[2]].x, m.points[v[2]].y));
      boxes.emplace_back(b, t);
    }
    tree_ = Tree(boxes.begin(), boxes.end());
  }
  [[nodiscard]] bool contains(const Rational& x, const Rational& y) const {
    const double lx = outward::rational_down(x), hx = outward::rational_up(x);
    const double ly = outward::rational_down(y), hy = outward::rational_up(y);
    std::vector<std::pair<BBox, std::size_t>> hits;
    tree_.query(bgi::intersects(BBox(BPoint(lx, ly), BPoint(hx, hy))), std::back_inserter(hits));
    for (const auto& [box, t] : hits) {
      const auto& v = m_.triangles[t].v;
      const Point2 &a = m_.points[v[0]], &b = m_.points[v[1]], &c = m_.points[v[2]];
      const int s = exact::orient(a, b, c);
      if (s == 0) continue;
      if (orient_rational(a, b, x, y) * s >= 0 && orient_rational(b, c, x, y) * s >= 0 &&
          orient_rational(c, a, x, y) * s >= 0) {
        return true;
      }
    }
    return false;
  }
  // A double point, the attempts' case: the same closed-triangle test by the verifier's own
  // filtered exact orientation (exact::orient: the double evaluation where its error bound
  // certifies the sign, integers otherwise), without a rational per coordinate and per
  // orientation, and stopping at the first triangle that holds it (the R-tree's query
  // iterator, no vector of hits). The rational overload above stays for the centroid and the
  // exact circumcenter, which are not doubles. 0.24 s of the 50k coastline's 47,000 attempts
  // went to the rationals.
  [[nodiscard]] bool contains(const Point2& p) const {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    for (auto it = tree_.qbegin(bgi::intersects(BPoint(p.x, p.y))); it != tree_.qend(); ++it) {
      const auto& v = m_.triangles[it->second].v;
      const Point2 &a = m_.points[v[0]], &b = m_.points[v[1]], &c = m_.points[v[2]];
      const int s = exact::orient(a, b, c);
      if (s == 0) continue;
      if (exact::orient(a, b, p) * s >= 0 && exact::orient(b, c, p) * s >= 0 && exact::orient(c, a, p) * s >= 0) {
        return true;
      }
    }
    return false;
  }

 private:
  using Tree = bgi::rtree<std::pair<BBox, std::size_t>, bgi::quadratic<16>>;
  const TriMesh& m_;
  Tree tree_;
};

}  // namespace

// ---- Claim 2.3.1 ---------------------------------------------------------------------------
//
// "Suppose that no current segment is encroached by a committed point. Let abc be a triangle
// with committed corners and with the Delaunay Property with respect to committed points. Then
// the circumcenter of the triangle is inside Omega." Every circumcenter attempt of the log is
// about such a triangle -- committed, or rejected for any reason (a rejection `outside-domain`
// or `outside-hull` is exactly what the claim forbids) -- and its hypotheses are decided per
// attempt from the replay's own state just before it (ReplayedEvent::some_encroached,
// ::delaunay), never from the log's word: an attempt made while a current subsegment was
// encroached, or of a triangle whose circumcircle holds a committed point, is outside the claim;
// one the replay cannot decide is undecided, not a pass. For the others the attempted point is
// located exactly in the closed domain (a closed mesh triangle). When it lies outside, the
// check also decides whether the triangle itself lies in the domain (the thesis's Omega is the
// convex hull, which holds every triangle; with holes or a non-convex domain a triangle outside
// it is not the claim's: no subsegment is encroached, so no triangle crosses one, and its exact
// centroid decides) and reports where the triangle's exact circumcenter lies (outside too: the
// claim itself fails there; inside: the attempted point is not the exact circumcenter, by
// rounding or a false log).
CheckResult claim_2_3_1(const EventCheckInput& in, Check& check) {
  const ClosedDomain omega(in.mesh);
  const EventReplay& r = in.replay;
  Part part{"in_domain",
            "each circumcenter attempt (committed or rejected) made while no current subsegment is encroached by a "
            "committed point, of a triangle of the domain with the Delaunay property, lies in the closed domain"};
  Part decided{"hypotheses_decided", "before each circumcenter attempt the replay decided whether a current "
                                     "subsegment was encroached and whether the triangle's circumcircle was empty"};
  std::size_t attempts = 0, rejected = 0, encroached = 0, not_delaunay = 0, triangle_outside = 0, undecided = 0,
              in_hypothesis = 0, rejected_in_hypothesis = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (e.kind != LoggedKind::Circumcenter && e.kind != LoggedKind::Rejected) continue;
    ++attempts;
    const bool rej = e.kind == LoggedKind::Rejected;
    rejected += rej ? 1 : 0;
    const ReplayedEvent& x = r.events[i];
    if (!x.some_encroached || !x.delaunay) {
      ++undecided;
      if (decided.witnesses.size() < basic::kMaxListed) {
        decided.witnesses.push_back(Json{{"step", e.step}, {"line", e.line}, {"kind", to_string(e.kind)},
                                         {"encroachment_decided", x.some_encroached.has_value()},
                                         {"delaunay_decided", x.delaunay.has_value()}});
      }
      continue;
    }
    if (*x.some_encroached) {
      ++encroached;
      continue;
    }
    if (!*x.delaunay) {
      ++not_delaunay;
      continue;
    }
    if (omega.contains(e.p)) {
      ++in_hypothesis;
      rejected_in_hypothesis += rej ? 1 : 0;
      continue;
    }
    const Point2 &a = r.points[e.tri[0]], &b = r.points[e.tri[1]], &c = r.points[e.tri[2]];
    const Rational three = 3;
    if (!omega.contains((Rational(a.x) + Rational(b.x) + Rational(c.x)) / three,
                        (Rational(a.y) + Rational(b.y) + Rational(c.y)) / three)) {
      ++triangle_outside;
      continue;
    }
    ++in_hypothesis;
    rejected_in_hypothesis += rej ? 1 : 0;
    Rational ox, oy;
    exact::circumcenter(a, b, c, ox, oy);  // delaunay decided: not collinear
    const bool center_inside = omega.contains(ox, oy);
    part.add([&] {
      Json w{{"step", e.step}, {"line", e.line}, {"kind", to_string(e.kind)}, {"x", e.p.x}, {"y", e.p.y},
             {"triangle", Json::array({e.tri[0], e.tri[1], e.tri[2]})},
             {"exact_circumcenter", {exact::approx(ox), exact::approx(oy)}},
             {"exact_circumcenter_in_domain", center_inside}};
      if (rej) w["reason"] = e.reason;
      if (e.id != kNoIndex) w["id"] = e.id;
      return w;
    });
  }
  decided.undecidable = undecided > 0;
  decided.extra["undecided"] = undecided;
  CheckResult res = check.result();
  set_decided(res, part.count, undecided);
  check.details["applicable"] = true;
  check.details["events_checked"] = in_hypothesis;
  check.details["attempts"] = Json{{"circumcenter_attempts", attempts},
                                   {"rejected", rejected},
                                   {"while_a_subsegment_was_encroached", encroached},
                                   {"circumcircle_not_empty", not_delaunay},
                                   {"triangle_outside_the_domain", triangle_outside},
                                   {"undecided", undecided},
                                   {"in_the_claims_hypothesis", in_hypothesis},
                                   {"rejected_in_the_claims_hypothesis", rejected_in_hypothesis}};
  check.details["parts"] = Json::array({part.to_json(), decided.to_json()});
  res.details = std::move(check.details);
  res.worst = Json{{"outside", part.count}};
  if (!part.witnesses.empty()) res.witness = part.witnesses[0];
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: %zu of %zu circumcenter attempts (%zu rejected) made while no subsegment was encroached lie "
                "outside the domain; %zu made while one was, %zu of a non-Delaunay triangle, %zu undecided",
                to_string(*res.verdict), part.count, in_hypothesis, rejected_in_hypothesis, encroached, not_delaunay,
                undecided);
  res.summary = buf;
  return res;
}

}  // namespace drlab::verify::per_event
