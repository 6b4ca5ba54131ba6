#include "verify/theorems.h"

#include "verify/event_checks.h"
#include "verify/theorems_counts.h"

#include "verify/angle_bound.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

#include "verify/outward.h"
#include "verify/rtree.h"
#include "verify/theorem_support.h"
#include "verify/theorems_ch7.h"
#include "verify/theorems_augment.h"

namespace drlab::verify {

namespace {

namespace bg = rtree::bg;
namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;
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


// Lemma 5.5.3: in the output of the Adaptive Delaunay Refinement Algorithm (terminated), for
// every triangle pqr either (a) ∠prq > κ̂, or (b) p and q are midpoints on adjoining input
// segments meeting at θ < π/3 and ∠prq ≥ arctan(sin θ / (2 − cos θ)). The verifier cannot
// know which engine made a mesh: the caller says so by giving κ̂ (--kappa-hat); the basic
// checks must also have passed (a conforming Delaunay triangulation of the domain). Here a
// "midpoint" is a vertex inside an input segment's chain (for the shell variants an
// off-center split point too: the check then tests §6.1's analogue of the same claim).
// Every decision is exact: ∠prq ≤ κ̂ by verify/angle_bound.h's certified comparison, θ < π/3
// by cos θ > 1/2 on the exact dot product, and tan ∠prq ≥ sin θ / (2 − cos θ) as
// C (2 L − d) ≥ c D with C, D the cross and dot at r, c, d at x and L = |x−p||x−q|, squared
// where both sides are positive.
constexpr double kRoundingSlackDeg = 1e-9;

CheckResult lemma_5_5_3(const TheoremInput& in) {
  CheckResult r;
  r.name = "lemma-5.5.3";
  r.what = "every angle at most kappa-hat lies opposite two midpoints on adjoining segments meeting at theta < 60 "
           "degrees and is at least arctan(sin theta / (2 - cos theta)) (Lemma 5.5.3)";
  Json details{{"theorem", "Lemma 5.5.3"}};
  const std::string not_met =
      !in.options.kappa_hat_deg ? "the mesh is the output of an adaptive run with a known kappa-hat (give --kappa-hat)"
                                : basic_not_met(in, {"complex", "delaunay", "conformality"});
  if (!not_met.empty()) {
    set_not_applicable(r, details, not_met);
    return r;
  }
  details["applicable"] = true;
  const AngleBound kappa(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  // Input segments by endpoint, to find the common endpoint of two segments.
  const auto& segs = in.input.segments;
  std::size_t small = 0, case_b = 0, failures = 0, undecided = 0, within_rounding = 0;
  double worst_deficit_deg = 0;
  Json failed_witnesses = Json::array();
  Rational dot, len2a, len2b, cross, d_x, c_x, l2_x, lhs, rhs;
  double closest_ratio = -1;  // smallest tan(angle) / tan(bound) among case (b) angles
  Json closest_witness;
  const auto& P = in.mesh.points;
  for (std::size_t t = 0; t < in.mesh.triangles.size(); ++t) {
    const auto& tri = in.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Index rv = tri.v[k], pv = tri.v[(k + 1) % 3], qv = tri.v[(k + 2) % 3];
      exact::dot(P[rv], P[pv], P[qv], dot);
      exact::squared_distance(P[rv], P[pv], len2a);
      exact::squared_distance(P[rv], P[qv], len2b);
      const AngleBound::Order o = kappa.compare(dot, len2a * len2b);
      if (o == AngleBound::Order::Above) continue;  // case (a)
      ++small;
      const auto fail = [&](const std::string& why) {
        ++failures;
        if (o == AngleBound::Order::Undecided) ++undecided;
        if (failed_witnesses.size() < 10) {
          failed_witnesses.push_back(Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                                          {"corner", point_json(P, rv, in.mesh.first_index)},
                                          {"problem", why}});
        }
      };
      const Index sp = pv < in.on_segment.size() ? in.on_segment[pv] : kNoIndex;
      const Index sq = qv < in.on_segment.size() ? in.on_segment[qv] : kNoIndex;
      if (sp == kNoIndex || sq == kNoIndex || sp == sq) {
        fail("an angle at most kappa-hat not opposite two midpoints on two input segments");
        continue;
      }
      const Segment& a = segs[sp];
      const Segment& b = segs[sq];
      Index x = kNoIndex;
      if (a.a == b.a || a.a == b.b) x = a.a;
      if (a.b == b.a || a.b == b.b) x = a.b;
      if (x == kNoIndex) {
        fail("opposite midpoints of two input segments that do not adjoin");
        continue;
      }
      const Point2& X = in.input.points[x];
      const Point2& u_end = in.input.points[a.a == x ? a.b : a.a];
      const Point2& v_end = in.input.points[b.a == x ? b.b : b.a];
      // θ at x between the two segments, exactly: cos θ > 1/2  <=>  d > 0 and 4 d^2 > |u|^2 |v|^2.
      exact::dot(X, u_end, v_end, d_x);
      exact::cross(X, u_end, v_end, c_x);
      if (c_x.sign() < 0) c_x = -c_x;
      Rational lu, lv;
      exact::squared_distance(X, u_end, lu);
      exact::squared_distance(X, v_end, lv);
      l2_x = lu * lv;
      if (!(d_x.sign() > 0 && 4 * d_x * d_x > l2_x)) {
        fail("opposite midpoints on adjoining segments meeting at an angle of 60 degrees or more");
        continue;
      }
      // tan ∠prq = C / D >= c / (2L - d), L = sqrt(l2_x); D > 0 since the angle is < 60°.
      exact::cross(P[rv], P[pv], P[qv], cross);
      if (cross.sign() < 0) cross = -cross;
      rhs = c_x * dot + cross * d_x;  // need 2 C L >= rhs
      bool holds = rhs.sign() <= 0;
      if (!holds) {
        lhs = 4 * cross * cross * l2_x;
        holds = lhs >= rhs * rhs;
      }
      const double theta = std::atan2(exact::approx(c_x), exact::approx(d_x));
      const double bound = std::atan(std::sin(theta) / (2 - std::cos(theta)));
      const double angle = std::atan2(exact::approx(cross), exact::approx(dot));
      if (!holds) {
        // The bound is tight (Lemma 5.5.1's configuration, |p - s| = |p - x|): an engine's
        // split points, each rounded once to doubles, can leave the angle a few 1e-12 degrees
        // below it. Such a deficit (at most kRoundingSlackDeg, the slack the main job gives
        // every certified angle bound) is counted apart and reported with its size, not
        // hidden and not a failure; a larger one fails.
        const double deficit_deg = (bound - angle) * 180 / M_PI;
        if (deficit_deg <= kRoundingSlackDeg) {
          ++within_rounding;
          worst_deficit_deg = std::max(worst_deficit_deg, deficit_deg);
        } else {
          fail("smaller than arctan(sin theta / (2 - cos theta)) for the angle theta of its segments, by " +
               std::to_string(deficit_deg) + " degrees");
          continue;
        }
      }
      ++case_b;
      const double ratio = angle / bound;
      if (closest_ratio < 0 || ratio < closest_ratio) {
        closest_ratio = ratio;
        closest_witness = Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                               {"corner", point_json(P, rv, in.mesh.first_index)},
                               {"angle_deg", angle * 180 / M_PI},
                               {"theta_deg", theta * 180 / M_PI},
                               {"bound_deg", bound * 180 / M_PI}};
      }
    }
  }
  details["items"] = in.mesh.triangles.size() * 3;
  details["angles_at_most_kappa_hat"] = small;
  details["case_b"] = case_b;
  details["failures"] = failures;
  details["undecided"] = undecided;
  details["below_bound_within_rounding"] = within_rounding;
  details["rounding_slack_deg"] = kRoundingSlackDeg;
  details["worst_deficit_within_rounding_deg"] = worst_deficit_deg;
  if (!failed_witnesses.empty()) details["failed"] = failed_witnesses;
  r.details = details;
  if (closest_ratio >= 0) r.worst = Json{{"smallest_angle_over_bound", closest_ratio}};
  r.witness = failures > 0 ? failed_witnesses[0] : closest_witness;
  r.passed = failures == 0;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s; %zu angles <= kappa-hat, %zu of them case (b) (%zu within %.0e deg of the bound "
                "by rounding)%s", failures == 0 ? "holds" : "FAILS", small, case_b, within_rounding, kRoundingSlackDeg,
                failures > 0 ? (", " + std::to_string(failures) + " not").c_str() : "");
  r.summary = buf;
  return r;
}

// Theorems 4.1.2 and 4.2.2 (verify/theorems_augment.h): about the augmented PSLG the mesh was
// made from (Options::augmented), not about the mesh.
CheckResult theorem_4_1_2(const TheoremInput& in) {
  return augment_theorem_check(AugmentTheorem::BoundedReduction, in.input, in.options.augmented, in.lfs, in.options);
}
CheckResult theorem_4_2_2(const TheoremInput& in) {
  return augment_theorem_check(AugmentTheorem::FeatureSize, in.input, in.options.augmented, in.lfs, in.options);
}

}  // namespace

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
    for (const auto& h : hits) r = std::max(r, std::sqrt(bg::comparable_distance(at, h.first)));
    if (hits.size() < 2) return false;
    r = r * (1 + 0x1p-30) + 1e-300;
    hits.clear();
    tree.query(bgi::intersects(rtree::outward_window(points[p], r)), std::back_inserter(hits));
    return true;
  };
  const auto feature_on = [&](Index p) { return Feature{true, p < on_segment.size() ? on_segment[p] : kNoIndex}; };
  // The exact ratio of p (false: no d1 or no q).
  Index q = kNoIndex;
  const auto exact_ratio = [&](Index p) {
    const Feature seg = feature_on(p);
    const LfsValue v = lfs.query(points[p], seg.index == kNoIndex ? nullptr : &seg);
    if (!v.has_d1 || !window(p)) return false;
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
    ratio = best / (2 * v.d1_2);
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

const std::vector<TheoremCheck>& theorem_checks() {
  static const std::vector<TheoremCheck> table = {
      {"lemma-2.5.6", "Lemma 2.5.6", "every output vertex p has another within sqrt(2) d1(p)", &lemma_2_5_6},
      {"lemma-5.5.3", "Lemma 5.5.3",
       "every angle <= kappa-hat is opposite two midpoints on adjoining segments at theta < 60 degrees, and at least "
       "arctan(sin theta / (2 - cos theta))",
       &lemma_5_5_3},
      {"corollary-5.5.4", "Corollary 5.5.4", "no angle above max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)}",
       &corollary_5_5_4},
      {"corollary-5.6.1-angles", "Corollary 5.6.1", "every angle in [alpha, the maximum of Corollary 5.5.4]",
       &corollary_5_6_1_angles},
      {"corollary-2.5.7", "Corollary 2.5.7 (1)", "|P' \\ P| <= 2(2(beta + C1) + 3)^2/pi * integral of lfs^-2",
       &corollary_2_5_7, true},
      {"corollary-5.6.1-counts", "Corollary 5.6.1 (7), (8)",
       "|P_m| <= 1.02(mu + 1) * integral of 1/lfs along S; |P_t| <= (2 mu + 3)^2/pi * integral of lfs^-2",
       &corollary_5_6_1_counts, true},
      {"mitchell-11", "Mitchell's Theorem 11", "|P'| (21.5/alpha + 11.9) >= integral of lfs^-2", &mitchell_11, true},
      {"corollary-5.7.3-optimality", "Corollary 5.7.3 (section 5.8)",
       "|P'| <= zeta(theta*) |P''| for every conforming mesh with angles >= alpha, certified", &corollary_5_7_3_optimality,
       true},
      {"section-7.4-optimality", "Section 7.4", "|P'| <= zeta(alpha) |P''| for Ruppert's algorithm, certified",
       &section_7_4_optimality, true},
      {"lemma-7.0.5", "Lemma 7.0.5", "edges e, f at a vertex have |e|/|f| <= (2 cos alpha)^(angle ef / alpha)", &lemma_7_0_5},
      {"theorem-7.2.2", "Theorem 7.2.2", "every half-edge has int_p^m 1/lfs_T <= min{(18), (19)}", &theorem_7_2_2},
      {"theorem-7.3.2", "Theorem 7.3.2", "spiral mesh: int_p^q_i 1/lfs_T >= (1 - eps) ln 2 (1/alpha) ln(1/alpha)", &theorem_7_3_2},
      {"theorem-4.1.2", "Theorem 4.1.2", "lfs' >= sin(theta*)/(2 gamma - 1) lfs for a gamma-bounded reduction augmenter", &theorem_4_1_2},
      {"theorem-4.2.2", "Theorem 4.2.2", "lfs' >= sin(theta*)/(2 gamma + 3) lfs for a gamma-feature size augmenter", &theorem_4_2_2},
  };
  return table;
}

std::vector<std::pair<CheckResult, double>> run_theorem_checks(const std::vector<const TheoremCheck*>& checks,
                                                               const TheoremInput& in, unsigned threads) {
  std::vector<std::pair<CheckResult, double>> out(checks.size());
  const auto run = [&](bool integrals) {
    for (std::size_t i = 0; i < checks.size(); ++i) {
      if (checks[i]->reads_integrals != integrals) continue;
      const auto t0 = std::chrono::steady_clock::now();
      out[i].first = checks[i]->run(in);
      out[i].second = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (threads < 2) {
    // One thread: in the given order (the integral checks' relative order is the same).
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      out[i].first = checks[i]->run(in);
      out[i].second = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
  }
  // A check that throws (std::bad_alloc) rethrows here, after both threads are joined.
  std::exception_ptr failure;
  std::thread integral_thread([&] {
    try {
      run(true);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  std::exception_ptr own;
  try {
    run(false);
  } catch (...) {
    own = std::current_exception();
  }
  integral_thread.join();
  if (own) std::rethrow_exception(own);
  if (failure) std::rethrow_exception(failure);
  return out;
}

std::vector<const TheoremCheck*> select_theorems(const std::vector<std::string>& names) {
  std::vector<const TheoremCheck*> out;
  const auto add = [&](const TheoremCheck* t) {
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  };
  for (const std::string& n : names) {
    if (n == "output" || n == "all") {
      for (const TheoremCheck& t : theorem_checks()) add(&t);
      continue;
    }
    if (is_event_check_name(n)) continue;  // verify/event_checks.h's
    const auto it = std::find_if(theorem_checks().begin(), theorem_checks().end(),
                                 [&](const TheoremCheck& t) { return t.name == n; });
    if (it == theorem_checks().end()) {
      std::string known = "output, events, all";
      for (const TheoremCheck& t : theorem_checks()) known += ", " + std::string(t.name);
      for (const EventCheck& t : event_checks()) known += ", " + std::string(t.name);
      throw std::invalid_argument("unknown theorem check '" + n + "' (known: " + known + ")");
    }
    add(&*it);
  }
  return out;
}

}  // namespace drlab::verify
