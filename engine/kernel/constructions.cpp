#include "engine/kernel/constructions.h"

#include <mpfr.h>

namespace drlab::kernel {

namespace {

// a + t (b - a), exactly, then rounded once to the nearest double.
double coordinate(double a, double b, const SegmentParam& t) {
  if (a == b) return a;
  const CGAL::Gmpq exact = CGAL::Gmpq(a) + t * (CGAL::Gmpq(b) - CGAL::Gmpq(a));
  mpfr_t r;
  mpfr_init2(r, 53);
  mpfr_set_q(r, exact.mpq(), MPFR_RNDN);
  const double out = mpfr_get_d(r, MPFR_RNDN);  // r already has 53 bits: exact
  mpfr_clear(r);
  return out;
}

}  // namespace

Point2 point_on_segment(const Point2& a, const Point2& b, const SegmentParam& t) {
  return {coordinate(a.x, b.x, t), coordinate(a.y, b.y, t)};
}

Point2 point_on_segment(const Point2& a, const Point2& b, std::int64_t t_num, int t_den_pow2) {
  SegmentParam t(static_cast<long>(t_num));
  t /= SegmentParam(CGAL::Gmpz(1) << t_den_pow2);
  return point_on_segment(a, b, t);
}

}  // namespace drlab::kernel
