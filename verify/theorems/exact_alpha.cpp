#include "verify/theorems/exact_alpha.h"

#include <algorithm>
#include <vector>

#include "verify/lfs/rounded.h"
#include "verify/mesh/angle_bound.h"
#include "verify/theorems/corner_filter.h"

namespace drlab::verify {

namespace {

// sign(d1 / sqrt(l1) - d2 / sqrt(l2)), exactly (l1, l2 > 0).
int compare_cosines(const Rational& d1, const Rational& l1, const Rational& d2, const Rational& l2) {
  const int s1 = d1.sign(), s2 = d2.sign();
  if (s1 != s2) return s1 > s2 ? 1 : -1;
  if (s1 == 0) return 0;
  // Same strict sign: |d1| / sqrt(l1) vs |d2| / sqrt(l2) by squares, reversed for negatives.
  const Rational a = d1 * d1 * l2, b = d2 * d2 * l1;
  const int c = a > b ? 1 : (a < b ? -1 : 0);
  return s1 > 0 ? c : -c;
}

}  // namespace

void mpfr_set_rational(mpfr_ptr x, const Rational& r, mpfr_rnd_t rnd) {
  mpfr_set_q(x, r.backend().data(), rnd);
}

ExactMinAngle exact_minimum_angle(const TriMesh& mesh) {
  ExactMinAngle best;
  const auto& P = mesh.points;
  // Pass 1: the largest lower bound of a cosine. Pass 2: every corner whose cosine may reach it.
  double max_lo = -2;
  struct Corner {
    Index t;
    int k;
    double hi;
  };
  std::vector<Corner> corners;
  corners.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      double lo = -2, hi = 2;  // no enclosure: always a candidate
      const Point2 &r = P[tri.v[k]], &p = P[tri.v[(k + 1) % 3]], &q = P[tri.v[(k + 2) % 3]];
      double angle = 0, cosine = 0;
      if (corner_filter::approx_corner(r, p, q, angle, cosine)) {
        // Plain doubles within kCosineMargin / 10 of the exact cosine (corner_filter.h): a
        // wider enclosure than rounded::cosine_enclosure's, so at most more candidates, and
        // the exact comparison below picks the same corner.
        lo = cosine - corner_filter::kCosineMargin;
        hi = cosine + corner_filter::kCosineMargin;
        if (lo > max_lo) max_lo = lo;
      } else if (rounded::cosine_enclosure(r, p, q, lo, hi)) {
        if (lo > max_lo) max_lo = lo;
      } else {
        lo = -2;
        hi = 2;
      }
      corners.push_back({static_cast<Index>(t), k, hi});
    }
  }
  Rational dot, la, lb, len2;
  for (const Corner& c : corners) {
    if (c.hi < max_lo) continue;  // its cosine is below another's: not the smallest angle
    const auto& tri = mesh.triangles[c.t];
    const Point2 &r = P[tri.v[c.k]], &p = P[tri.v[(c.k + 1) % 3]], &q = P[tri.v[(c.k + 2) % 3]];
    exact::squared_distance(r, p, la);
    exact::squared_distance(r, q, lb);
    len2 = la * lb;
    if (len2.sign() == 0) {
      // A zero edge: a degenerate corner, angle 0, cos = 1 = 1 / sqrt(1): nothing is smaller.
      dot = 1;
      len2 = 1;
    } else {
      exact::dot(r, p, q, dot);
    }
    if (best.found && compare_cosines(dot, len2, best.dot, best.len2) <= 0) continue;
    best.found = true;
    best.triangle = c.t;
    best.corner = c.k;
    best.dot = dot;
    best.len2 = len2;
    best.cos2 = dot * dot / len2;
  }
  return best;
}

void enclose_alpha(const ExactMinAngle& a, mpfr_ptr lo, mpfr_ptr hi) {
  free_mpfr_cache_at_thread_exit();
  const mpfr_prec_t prec = std::max(mpfr_get_prec(lo), mpfr_get_prec(hi));
  mpfr_t s_lo, s_hi;
  mpfr_inits2(prec, s_lo, s_hi, static_cast<mpfr_ptr>(nullptr));
  // dot >= 0 at a minimum angle (<= 60 degrees), so cos alpha = +sqrt(c).
  mpfr_set_rational(s_lo, a.cos2, MPFR_RNDD);
  mpfr_sqrt(s_lo, s_lo, MPFR_RNDD);
  mpfr_set_rational(s_hi, a.cos2, MPFR_RNDU);
  mpfr_sqrt(s_hi, s_hi, MPFR_RNDU);
  if (mpfr_cmp_ui(s_hi, 1) > 0) mpfr_set_ui(s_hi, 1, MPFR_RNDN);
  if (a.dot.sign() < 0) {
    // Not a minimum angle of a triangle (only for completeness): cos alpha = -sqrt(c).
    mpfr_neg(s_lo, s_lo, MPFR_RNDN);
    mpfr_neg(s_hi, s_hi, MPFR_RNDN);
    mpfr_swap(s_lo, s_hi);
  }
  mpfr_acos(lo, s_hi, MPFR_RNDD);
  mpfr_acos(hi, s_lo, MPFR_RNDU);
  mpfr_clears(s_lo, s_hi, static_cast<mpfr_ptr>(nullptr));
}

void enclose_alpha(const ExactMinAngle& a, double& lo, double& hi) {
  mpfr_t l, h;
  mpfr_inits2(128, l, h, static_cast<mpfr_ptr>(nullptr));
  enclose_alpha(a, l, h);
  lo = mpfr_get_d(l, MPFR_RNDD);
  hi = mpfr_get_d(h, MPFR_RNDU);
  mpfr_clears(l, h, static_cast<mpfr_ptr>(nullptr));
}

}  // namespace drlab::verify
