#include "engine/kernel/constructions.h"

#include <mpfr.h>

namespace drlab::kernel {

namespace {

// The rationals of coordinate(), kept per thread: each Gmpq expression allocated its
// temporaries afresh (five rationals and their handles a coordinate, 2.4 million allocations
// in a fan's run to the precision floor, and the sanitizers' allocator is slow); GMP reuses
// these limbs, growing them only when a number needs more.
struct CoordinateScratch {
  mpq_t a, b, e;
  mpfr_t r;
  CoordinateScratch() {
    mpq_init(a);
    mpq_init(b);
    mpq_init(e);
    mpfr_init2(r, 53);
  }
  ~CoordinateScratch() {
    mpq_clear(a);
    mpq_clear(b);
    mpq_clear(e);
    mpfr_clear(r);
  }
  CoordinateScratch(const CoordinateScratch&) = delete;
  CoordinateScratch& operator=(const CoordinateScratch&) = delete;
};

// a + t (b - a), exactly, then rounded once to the nearest double.
double coordinate(double a, double b, const SegmentParam& t) {
  if (a == b) return a;
  thread_local CoordinateScratch s;
  mpq_set_d(s.a, a);  // doubles convert exactly
  mpq_set_d(s.b, b);
  mpq_sub(s.e, s.b, s.a);
  mpq_mul(s.e, s.e, t.mpq());
  mpq_add(s.e, s.e, s.a);
  mpfr_set_q(s.r, s.e, MPFR_RNDN);
  return mpfr_get_d(s.r, MPFR_RNDN);  // r already has 53 bits: exact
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
