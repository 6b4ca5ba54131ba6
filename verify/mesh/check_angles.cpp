#include "verify/mesh/verifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include <mpfr.h>

#include <limits>

#include "verify/mesh/angle_bound.h"

namespace drlab::verify::basic {

// Assumption 2.2.2 (d): the angle bounds, certified (exact cosines, MPFR brackets).

namespace {

// The angle in degrees from its exact cos = dot / sqrt(len2), for reading: atan2(|cross|,
// dot) with cross^2 = len2 - dot^2 computed exactly, so small angles keep their relative
// precision.
double degrees_of(const Integer& dot, const Integer& len2) {
  const Integer cross2 = len2 - dot * dot;  // >= 0 (Cauchy-Schwarz)
  // Mantissa and exponent separately: the integers may be far outside the double range.
  long ed = 0, ec = 0;
  const double d = mpz_get_d_2exp(&ed, dot.backend().data());     // dot = d 2^ed
  double c = mpz_get_d_2exp(&ec, cross2.backend().data());        // cross^2 = c 2^ec
  if (ec % 2 != 0) {
    c *= 2;
    --ec;
  }
  const double y = std::sqrt(c);  // |cross| = y 2^(ec / 2)
  const double x = std::ldexp(d, static_cast<int>(std::clamp(ed - ec / 2, -100000L, 100000L)));
  return std::atan2(y, x) * (180.0 / 3.14159265358979323846);
}

// A bracket lo <= cos(degrees) <= hi in doubles, with MPFR's directed rounding: cos is
// decreasing on [0, pi], so rounding the angle up (down) and its cosine down (up) bounds
// it. (At 180 degrees the angle rounded up passes pi by < 2^-120, where cos is off its
// monotone bound by < 2^-240: the caller's margins are 2^-42.)
std::pair<double, double> cos_bracket(double degrees) {
  free_mpfr_cache_at_thread_exit();
  mpfr_t pi, rad, c;
  mpfr_inits2(128, pi, rad, c, static_cast<mpfr_ptr>(nullptr));
  mpfr_const_pi(pi, MPFR_RNDU);
  mpfr_mul_d(rad, pi, degrees, MPFR_RNDU);
  mpfr_div_ui(rad, rad, 180, MPFR_RNDU);
  mpfr_cos(c, rad, MPFR_RNDD);
  const double lo = mpfr_get_d(c, MPFR_RNDD);
  mpfr_const_pi(pi, MPFR_RNDD);
  mpfr_mul_d(rad, pi, degrees, MPFR_RNDD);
  mpfr_div_ui(rad, rad, 180, MPFR_RNDD);
  mpfr_cos(c, rad, MPFR_RNDU);
  const double hi = mpfr_get_d(c, MPFR_RNDU);
  mpfr_clears(pi, rad, c, static_cast<mpfr_ptr>(nullptr));
  return {lo, hi};
}

}  // namespace

CheckResult Verifier::angles() {
  CheckResult r = named_result("angles",
                                "smallest and largest angle over the triangles; certified exact/MPFR comparison with "
                                "min_angle_deg / max_angle_deg when given (an angle equal to a bound passes)");
  std::optional<AngleBound> lo, hi;
  if (opt_.min_angle_deg) lo.emplace(*opt_.min_angle_deg);
  if (opt_.max_angle_deg) hi.emplace(*opt_.max_angle_deg);

  Part below{"below_min_angle", "triangles whose smallest angle is certainly below min_angle_deg"};
  Part above{"above_max_angle", "triangles whose largest angle is certainly above max_angle_deg"};
  Part undecided{"undecided", "comparisons the MPFR bracket could not settle at the highest precision"};
  std::size_t measured = 0, unmeasured = 0;

  exact::AngleFrame f;
  Integer dmin, dmax, lmin, lmax;
  Integer best_min_dot, best_min_len, best_max_dot, best_max_len;
  Index best_min_t = kNoIndex, best_max_t = kNoIndex, best_min_corner = 0, best_max_corner = 0;

  // Most triangles change nothing: their angles are neither a new extreme nor near a bound.
  // Those are recognised from double cosines (exact::cosines_filter, each within
  // e = kCosineError of the exact one) and skipped; every other triangle takes the exact
  // path below, so every decision and reported value is the exact one. A skip needs,
  // computed in doubles, max cos < (best min-angle cosine) - kMargin and
  // min cos > (best max-angle cosine) + kMargin, and the same against the bounds' cosines:
  // the exact cosines then differ by more than kMargin - 2 e - (the rounding of the
  // subtraction, <= 2^-52, the operands being <= 2 in magnitude) > 0, in the right
  // direction: the triangle is not strictly more extreme (angle_less false), and the bound
  // comparisons would come out Above (min bound) / Below (max bound) at the first MPFR
  // level (its bracket is far narrower than kMargin), so max_mpfr_bits_used is unchanged
  // too: every triangle that could need a finer level takes the exact path, and the first
  // measured triangle always does (no best yet: NaN compares false).
  constexpr double kMargin = 0x1p-42;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double best_min_cos = nan, best_max_cos = nan;  // the bests' double cosines, NaN unknown
  const double lo_cos = lo ? cos_bracket(lo->degrees()).first : nan;   // <= cos(min bound)
  const double hi_cos = hi ? cos_bracket(hi->degrees()).second : nan;  // >= cos(max bound)
  double cs[3];
  for (Index t = 0; t < mesh_.triangles.size(); ++t) {
    if (!topo_.triangle_valid(t)) {
      ++unmeasured;
      continue;
    }
    const auto& v = mesh_.triangles[t].v;
    const bool approx = exact::cosines_filter(P_[v[0]], P_[v[1]], P_[v[2]], cs);
    if (approx) {
      const double cmax = std::max({cs[0], cs[1], cs[2]}), cmin = std::min({cs[0], cs[1], cs[2]});
      if (cmax < best_min_cos - kMargin && cmin > best_max_cos + kMargin && (!lo || cmax < lo_cos - kMargin) &&
          (!hi || cmin > hi_cos + kMargin)) {
        ++measured;  // no coincident corners: cosines_filter checked
        continue;
      }
    }
    f.load(P_[v[0]], P_[v[1]], P_[v[2]]);
    if (f.len2[0].sign() == 0 || f.len2[1].sign() == 0 || f.len2[2].sign() == 0) {
      ++unmeasured;  // coincident corners: no angle
      continue;
    }
    ++measured;
    // The smallest angle is opposite the shortest edge, the largest opposite the longest
    // (law of sines; all lengths share the triangle's scale, so integers compare).
    int ks = 0, kl = 0;
    for (int k = 1; k < 3; ++k) {
      if (f.len2[k] < f.len2[ks]) ks = k;
      if (f.len2[k] > f.len2[kl]) kl = k;
    }
    f.dot(ks, dmin);
    f.len2_product(ks, lmin);
    f.dot(kl, dmax);
    f.len2_product(kl, lmax);

    if (best_min_t == kNoIndex || exact::angle_less(dmin, lmin, best_min_dot, best_min_len)) {
      best_min_dot = dmin;
      best_min_len = lmin;
      best_min_t = t;
      best_min_corner = static_cast<Index>(ks);
      best_min_cos = approx ? cs[ks] : nan;
    }
    if (best_max_t == kNoIndex || exact::angle_less(best_max_dot, best_max_len, dmax, lmax)) {
      best_max_dot = dmax;
      best_max_len = lmax;
      best_max_t = t;
      best_max_corner = static_cast<Index>(kl);
      best_max_cos = approx ? cs[kl] : nan;
    }
    const auto witness = [&](int corner, const Integer& d, const Integer& len) {
      return [&, corner] {
        json w = triangle_json(t);
        w["corner"] = vertex_json(v[corner]);
        w["angle_deg"] = degrees_of(d, len);
        return w;
      };
    };
    if (lo) {
      const auto o = lo->compare(dmin, lmin);
      if (o == AngleBound::Order::Below) below.add(witness(ks, dmin, lmin));
      if (o == AngleBound::Order::Undecided) undecided.add(witness(ks, dmin, lmin));
    }
    if (hi) {
      const auto o = hi->compare(dmax, lmax);
      if (o == AngleBound::Order::Above) above.add(witness(kl, dmax, lmax));
      if (o == AngleBound::Order::Undecided) undecided.add(witness(kl, dmax, lmax));
    }
  }

  const bool bounded = lo.has_value() || hi.has_value();
  r.passed = below.passed() && above.passed() && undecided.passed() && !(bounded && unmeasured > 0);
  r.verdict = !(below.passed() && above.passed() && !(bounded && unmeasured > 0)) ? Verdict::Fails
              : !undecided.passed()                                               ? Verdict::Undecided
                                                                                  : Verdict::Holds;
  json worst = json::object();
  json witness = json::object();
  if (best_min_t != kNoIndex) {
    const double mn = degrees_of(best_min_dot, best_min_len), mx = degrees_of(best_max_dot, best_max_len);
    worst["min_angle_deg"] = mn;
    worst["max_angle_deg"] = mx;
    witness["min"] = triangle_json(best_min_t);
    witness["min"]["corner"] = vertex_json(mesh_.triangles[best_min_t].v[best_min_corner]);
    witness["max"] = triangle_json(best_max_t);
    witness["max"]["corner"] = vertex_json(mesh_.triangles[best_max_t].v[best_max_corner]);
    char buf[128];
    std::snprintf(buf, sizeof buf, "min angle %.10g deg (triangle %lld), max angle %.10g deg (triangle %lld)", mn,
                  static_cast<long long>(best_min_t) + mesh_.first_index, mx,
                  static_cast<long long>(best_max_t) + mesh_.first_index);
    r.summary = buf;
  } else {
    worst["min_angle_deg"] = nullptr;
    worst["max_angle_deg"] = nullptr;
    r.summary = "no triangle to measure";
  }
  if (lo) r.summary += "; " + std::to_string(below.count) + " below " + json(lo->degrees()).dump();
  if (hi) r.summary += "; " + std::to_string(above.count) + " above " + json(hi->degrees()).dump();
  if (undecided.count) r.summary += "; " + std::to_string(undecided.count) + " undecided";
  r.worst = worst;
  r.witness = witness;
  json bounds = json::object();
  if (lo) bounds["min_angle_deg"] = json{{"value", lo->degrees()}, {"certification", lo->certification()},
                                         {"max_mpfr_bits_used", lo->max_precision_used()}};
  if (hi) bounds["max_angle_deg"] = json{{"value", hi->degrees()}, {"certification", hi->certification()},
                                         {"max_mpfr_bits_used", hi->max_precision_used()}};
  r.details = json{{"triangles_measured", measured},
                   {"triangles_unmeasured", unmeasured},
                   {"angles_note", "reported degrees are rounded for reading; decisions are exact"},
                   {"bounds", bounds},
                   {"parts", json::array({below.to_json(), above.to_json(), undecided.to_json()})}};
  return r;
}

}  // namespace drlab::verify::basic
