#include "verify/theorems/output_checks.h"

#include "verify/theorems/theorems_counts.h"

#include "verify/mesh/angle_bound.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify {

// The output vertices in a Boost R-tree (verify/lfs/rtree.h), for the nearest other vertex.
namespace bgi = rtree::bgi;
using rtree::BPoint;
using PointEntry = std::pair<BPoint, Index>;

// Lemma 2.5.6: in a PSLG (P', S') with P ⊆ P', every input segment a union of segments of S',
// and every segment of S' with an empty diametral circle, every p ∈ P' has some q ∈ P' with
// |p − q| ≤ √2 d1(p). For a mesh: P' its vertices, S' its subsegments; the hypotheses are
// what the basic checks decide in conforming mode (conformality: every input segment a chain
// of subsegments; delaunay: every subsegment's diametral disc empty of vertices).
CheckResult lemma_2_5_6(const TheoremInput& in, Check& check) {
  CheckResult r = check.result();
  Json& details = check.details;
  details["bound"] = "|p - q|^2 / (2 d1(p)^2) <= 1";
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
  if (!not_met.empty()) {
    r.verdict = Verdict::NotApplicable;  // measured all the same (details): the lemma says nothing here
    r.unmet = unmet_requirement(not_met);
  } else {
    r.verdict = holds ? Verdict::Holds : Verdict::Fails;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s; worst |p-q| / d1(p) = %.6g (bound sqrt 2 = 1.41421) over %zu vertices",
                not_met.empty() ? (holds ? "holds" : "FAILS") : "not applicable", 
                m.worst_point == kNoIndex ? 0.0 : std::sqrt(2 * exact::approx(m.worst)), m.items);
  r.summary = buf;
  return r;
}


// Every decision and every reported value is exact; doubles only choose where exactness is
// needed. Per point p: an enclosure of d1(p)^2 (LfsIndex::enclose_d1_squared) and of the
// nearest distance^2 (the minimum of the candidates' outward-rounded squared distances, whose
// lower and upper ends bracket the exact minimum) bracket the ratio; the exact computation
// runs where the bracket does not decide ratio <= 1, and for the points whose bracket reaches
// the largest lower end seen (only they can hold the worst ratio, which is reported exactly,
// first point first on ties as before).
NearestNeighbourRatio lemma_2_5_6_ratios(const std::vector<Point2>& points, const LfsIndex& lfs,
                                         const std::vector<Index>& on_segment) {
  NearestNeighbourRatio out;
  std::vector<PointEntry> entries;
  entries.reserve(points.size());
  for (Index i = 0; i < points.size(); ++i) entries.emplace_back(BPoint(points[i].x, points[i].y), i);
  const bgi::rtree<PointEntry, bgi::rstar<16>> tree(entries.begin(), entries.end());
  std::vector<PointEntry> hits;
  Rational d2, best, ratio;
  // The nearest other point of p in a window that surely holds it: the second nearest in
  // double gives a radius r just above the true nearest distance; every point outside the
  // window [p ± r] (rounded outward) is farther. False when p is the only point.
  const auto window = [&](Index p) {
    const BPoint at(points[p].x, points[p].y);
    hits.clear();
    tree.query(bgi::nearest(at, 2), std::back_inserter(hits));
    double r = 0;
    for (const auto& h : hits) r = std::max(r, std::sqrt(rtree::bg::comparable_distance(at, h.first)));
    if (hits.size() < 2) return false;
    r = r * (1 + 0x1p-30) + 1e-300;
    hits.clear();
    tree.query(bgi::intersects(rtree::outward_window(points[p], r)), std::back_inserter(hits));
    return true;
  };
  const auto feature_on = [&](Index p) { return Feature{true, p < on_segment.size() ? on_segment[p] : kNoIndex}; };
  // The exact ratio of p (false: no d1 or no q).
  Index q = kNoIndex;
  Rational d1_2;
  const auto exact_ratio = [&](Index p) {
    const Feature seg = feature_on(p);
    // d1 alone (LfsIndex::exact_d1_squared: the value lfs.query gives, without lfs's window).
    if (!lfs.exact_d1_squared(points[p], seg.index == kNoIndex ? nullptr : &seg, d1_2) || !window(p)) return false;
    q = kNoIndex;
    for (const auto& h : hits) {
      if (h.second == p) continue;
      exact::squared_distance(points[p], points[h.second], d2);
      if (q == kNoIndex || d2 < best || (d2 == best && h.second < q)) {
        best = d2;
        q = h.second;
      }
    }
    if (q == kNoIndex) return false;
    ratio = best / (2 * d1_2);
    return true;
  };
  struct Bracket {
    Index p;
    double hi;
  };
  std::vector<Bracket> open;  // points decided by their bracket, with its upper end
  std::vector<Index> exact_points;
  double worst_lo = -1;
  for (Index p = 0; p < points.size(); ++p) {
    const Feature seg = feature_on(p);
    const D1Enclosure d1 = lfs.enclose_d1_squared(points[p], seg.index == kNoIndex ? nullptr : &seg);
    if (!d1.undecided && !d1.has_d1) continue;
    double nn_lo = outward::kInf, nn_hi = outward::kInf;
    if (!d1.undecided) {
      if (!window(p)) continue;
      bool other = false;
      for (const auto& h : hits) {
        if (h.second == p) continue;
        other = true;
        const outward::Interval d = outward::squared_distance(points[p].x, points[p].y, points[h.second].x, points[h.second].y);
        nn_lo = std::min(nn_lo, d.lo);
        nn_hi = std::min(nn_hi, d.hi);
      }
      if (!other) continue;
    }
    const double den_lo = outward::down(2 * d1.lo2), den_hi = outward::up(2 * d1.hi2);
    const double lo = d1.undecided ? 0 : outward::down(nn_lo / den_hi);
    const double hi = d1.undecided || !(den_lo > 0) ? outward::kInf : outward::up(nn_hi / den_lo);
    if (hi <= 1 || lo > 1) {
      ++out.items;
      if (lo > 1) ++out.above_bound;
      open.push_back({p, hi});
      worst_lo = std::max(worst_lo, lo);
    } else {
      exact_points.push_back(p);
    }
  }
  // The exact ratios: of the undecided points, and of the decided ones that may be the worst.
  for (const Bracket& b : open) {
    if (b.hi >= worst_lo) exact_points.push_back(b.p);
  }
  std::sort(exact_points.begin(), exact_points.end());
  std::vector<std::uint8_t> counted(points.size(), 0);
  for (const Bracket& b : open) counted[b.p] = 1;
  for (Index p : exact_points) {
    const bool decided = counted[p] != 0;
    if (!exact_ratio(p)) continue;
    if (!decided) {
      ++out.items;
      if (ratio > 1) ++out.above_bound;
    }
    if (ratio > out.worst) {
      out.worst = ratio;
      out.worst_point = p;
      out.worst_neighbour = q;
    }
  }
  return out;
}

}  // namespace drlab::verify
