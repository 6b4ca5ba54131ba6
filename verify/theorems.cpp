#include "verify/theorems.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace drlab::verify {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using PointEntry = std::pair<BPoint, Index>;

Json point_json(const std::vector<Point2>& pts, Index v, int first_index) {
  return Json{{"vertex", static_cast<long long>(v) + first_index}, {"at", {pts[v].x, pts[v].y}}};
}

// Lemma 2.5.6: in a PSLG (P', S') with P ⊆ P', every input segment a union of segments of S',
// and every segment of S' with an empty diametral circle, every p ∈ P' has some q ∈ P' with
// |p − q| ≤ √2 d1(p). For a mesh: P' its vertices, S' its subsegments; the hypotheses are
// what the basic checks decide in conforming mode (conformality: every input segment a chain
// of subsegments; delaunay: every subsegment's diametral disc empty of vertices).
CheckResult lemma_2_5_6(const TheoremInput& in) {
  CheckResult r;
  r.name = "lemma-2.5.6";
  r.what = "every output vertex p has another within sqrt(2) d1(p) (Lemma 2.5.6; d1 of Definition 2.5.5)";
  Json details{{"theorem", "Lemma 2.5.6"}, {"bound", "|p - q|^2 / (2 d1(p)^2) <= 1"}};
  std::string not_met;
  const CheckResult* conf = in.basic.find("conformality");
  const CheckResult* del = in.basic.find("delaunay");
  if (in.options.constrained) {
    not_met = "empty diametral circles of the subsegments: not decided in constrained mode";
  } else if (conf == nullptr || !conf->passed) {
    not_met = "every input segment is a union of output subsegments (the conformality check failed)";
  } else if (del == nullptr || !del->passed) {
    not_met = "every subsegment has an empty diametral circle (the delaunay check failed)";
  }
  details["applicable"] = not_met.empty();
  if (!not_met.empty()) details["hypothesis_not_met"] = not_met;
  const NearestNeighbourRatio m = lemma_2_5_6_ratios(in.mesh.points, in.lfs, in.on_segment);
  details["items"] = m.items;
  details["points_above_bound"] = m.above_bound;
  if (m.worst_point != kNoIndex) {
    r.worst = Json{{"ratio", exact::approx(m.worst)}, {"ratio_exact", exact::str(m.worst)},
                   {"distance_over_d1", std::sqrt(2 * exact::approx(m.worst))}};
    r.witness = Json{{"p", point_json(in.mesh.points, m.worst_point, in.mesh.first_index)},
                     {"nearest", point_json(in.mesh.points, m.worst_neighbour, in.mesh.first_index)}};
  }
  r.details = details;
  const bool holds = m.above_bound == 0;
  r.passed = !not_met.empty() || holds;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s; worst |p-q| / d1(p) = %.6g (bound sqrt 2 = 1.41421) over %zu vertices",
                not_met.empty() ? (holds ? "holds" : "FAILS") : "not applicable", 
                m.worst_point == kNoIndex ? 0.0 : std::sqrt(2 * exact::approx(m.worst)), m.items);
  r.summary = buf;
  return r;
}

}  // namespace

NearestNeighbourRatio lemma_2_5_6_ratios(const std::vector<Point2>& points, const LfsIndex& lfs,
                                         const std::vector<Index>& on_segment) {
  NearestNeighbourRatio out;
  std::vector<PointEntry> entries;
  entries.reserve(points.size());
  for (Index i = 0; i < points.size(); ++i) entries.emplace_back(BPoint(points[i].x, points[i].y), i);
  const bgi::rtree<PointEntry, bgi::rstar<16>> tree(entries.begin(), entries.end());
  std::vector<PointEntry> hits;
  Rational d2, best, ratio;
  for (Index p = 0; p < points.size(); ++p) {
    const Feature seg{true, p < on_segment.size() ? on_segment[p] : kNoIndex};
    const LfsValue v = lfs.query(points[p], seg.index == kNoIndex ? nullptr : &seg);
    if (!v.has_d1) continue;
    // The nearest other point, exactly: the second nearest in double gives a radius r just
    // above the true nearest distance; every point outside the window [p ± r] (rounded
    // outward) is farther, so the exact minimum over the window is the nearest.
    const BPoint at(points[p].x, points[p].y);
    hits.clear();
    tree.query(bgi::nearest(at, 2), std::back_inserter(hits));
    double r = 0;
    for (const auto& h : hits) r = std::max(r, std::sqrt(bg::comparable_distance(at, h.first)));
    if (hits.size() < 2) continue;  // a single point: no q
    r = r * (1 + 0x1p-30) + 1e-300;
    const BBox window(BPoint(std::nextafter(points[p].x - r, -HUGE_VAL), std::nextafter(points[p].y - r, -HUGE_VAL)),
                      BPoint(std::nextafter(points[p].x + r, HUGE_VAL), std::nextafter(points[p].y + r, HUGE_VAL)));
    hits.clear();
    tree.query(bgi::intersects(window), std::back_inserter(hits));
    Index q = kNoIndex;
    for (const auto& h : hits) {
      if (h.second == p) continue;
      exact::squared_distance(points[p], points[h.second], d2);
      if (q == kNoIndex || d2 < best || (d2 == best && h.second < q)) {
        best = d2;
        q = h.second;
      }
    }
    if (q == kNoIndex) continue;
    ++out.items;
    ratio = best / (2 * v.d1_2);
    if (ratio > 1) ++out.above_bound;
    if (ratio > out.worst) {
      out.worst = ratio;
      out.worst_point = p;
      out.worst_neighbour = q;
    }
  }
  return out;
}

const std::vector<TheoremCheck>& theorem_checks() {
  static const std::vector<TheoremCheck> table = {
      {"lemma-2.5.6", "Lemma 2.5.6", "every output vertex p has another within sqrt(2) d1(p)", &lemma_2_5_6},
  };
  return table;
}

std::vector<const TheoremCheck*> select_theorems(const std::vector<std::string>& names) {
  std::vector<const TheoremCheck*> out;
  const auto add = [&](const TheoremCheck* t) {
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  };
  for (const std::string& n : names) {
    if (n == "output") {
      for (const TheoremCheck& t : theorem_checks()) add(&t);
      continue;
    }
    const auto it = std::find_if(theorem_checks().begin(), theorem_checks().end(),
                                 [&](const TheoremCheck& t) { return t.name == n; });
    if (it == theorem_checks().end()) {
      std::string known = "output";
      for (const TheoremCheck& t : theorem_checks()) known += ", " + std::string(t.name);
      throw std::invalid_argument("unknown theorem check '" + n + "' (known: " + known + ")");
    }
    add(&*it);
  }
  return out;
}

}  // namespace drlab::verify
