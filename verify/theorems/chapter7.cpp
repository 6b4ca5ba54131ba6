#include "verify/theorems/ch7_support.h"

#include <mpfr.h>

#include "verify/mesh/angle_bound.h"
#include "verify/theorems/exact_alpha.h"
#include "verify/theorems/corner_filter.h"

namespace drlab::verify {

using namespace chapter7;  // verify/theorems/ch7_support.h

double minimum_angle(const TriMesh& mesh) {
  double lo = kInf;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Point2 &r = mesh.points[t.v[k]], &p = mesh.points[t.v[(k + 1) % 3]], &q = mesh.points[t.v[(k + 2) % 3]];
      // Surely above the minimum so far (verify/theorems/corner_filter.h): cannot change it.
      double angle = 0, cosine = 0;
      if (corner_filter::approx_corner(r, p, q, angle, cosine) && angle - corner_filter::kAngleMargin > lo) continue;
      lo = std::min(lo, corner_angle(r, p, q));
    }
  }
  return lo;
}

// ---- Lemma 7.0.5 ---------------------------------------------------------------------------

// Mitchell's proof walks from e to f through the triangles at the common endpoint: across a
// triangle with angle beta at the vertex the edge length changes by at most
// sin(beta + alpha)/sin(alpha) <= (2 cos alpha)^(beta/alpha), and the betas add up to the
// angle swept. So angle ef is the angle swept through the fan (for a closed fan the shorter
// way round: the geometric angle; for a boundary vertex of a maximal T, also the geometric
// angle). In logs: |ln(|e|/|f|)| <= h_alpha angle ef, h_alpha = ln(2 cos alpha)/alpha.
//
// Geometry, as before the exact decision: an open fan's angle ef is the sum of the corner
// angles between e and f (it may exceed pi at a vertex whose fan sweeps more than pi); a
// closed fan's is the geometric angle in [0, pi].
//
// The decision of margin = h_alpha angle - |ln(|e|/|f|)| >= 0, pair by pair, in three stages;
// the first that decides is counted (MitchellMeasure):
//
//  1. Double filter. margin is evaluated in double: corner angles atan2 of the correctly rounded
//     cross and dot (rounded.h), summed; lengths 0.5 log of the correctly rounded squared
//     length; h_alpha the midpoint h_d of a 128-bit MPFR enclosure [h_lo, h_hi] (no libm), w_h
//     = its half-width rounded up. It decides only when |margin_d| > E, the bound:
//       * libm's atan2 and log are assumed within M = 2^10 ulps (glibc documents at most 1-2
//         ulps for both on x86_64 and aarch64); u = 2^-53.
//       * A corner angle beta: the inputs' relative rounding (<= u each) moves atan2 by at most
//         2u |sin beta cos beta| <= 2u beta, and atan2's own error is <= M ulp(beta) <= 2Mu beta:
//         <= (2M + 2.01) u pi = 7.2e-13 per corner. The swept angle A_d = sweep[j] - sweep[i]
//         holds the corners i+1..j each with one rounded addition (<= u 2 pi 1.01 = 7.1e-16,
//         partial sums <= 2 pi + tiny) plus the subtraction (<= u A): with n_c = j - i corners
//         (1 for a closed fan's geometric angle), |A_d - A| <= E_A = (n_c + 1) 2^-39 (2^-39 =
//         1.8e-12, more than twice the per-corner 7.3e-13).
//       * |ln d| for a squared length d (normal, so its rounding is relative <= u): the rounding
//         changes ln by <= 1.01u, log's error is <= 2Mu |ln d_d|: the log of the ratio is within
//         E_L = 2^-42 (1 + |ln d_i| + |ln d_j|) + 2^-52 L (2^-42 = 2.3e-13 >= 2 (M u), the
//         fabs'ed difference's rounding <= u L).
//       * |h A - h_d A_d| <= w_h (A_d + E_A) + |h_d| E_A; the product's and the difference's
//         roundings <= 2u (|h_d| A_d + L_d + |margin_d|).
//     E = 2 (w_h (A_d + E_A) + |h_d| E_A + E_L + 2^-51 (|h_d| A_d + L_d + |margin_d|)): the
//     factor 2 covers the rounding of E's own evaluation and the first-order terms above. Taken
//     only for squared lengths in the normal range and fans of fewer than 2^20 spokes.
//  2. Exact equality (alpha = T's minimum angle, c = cos^2 alpha rational). Where A_d is within
//     1e-9 of k alpha_d (k >= 1 integer), test whether angle ef = k alpha exactly: with theta the
//     counter-clockwise angle from e to f (a closed fan: the geometric angle, sin >= 0), cos theta
//     = dot / sqrt(|e|^2 |f|^2) and sign(sin theta) = sign(cross); cos k alpha = T_k(sqrt c), a
//     rational (k even) or sqrt c times one (k odd), and sin k alpha = sin alpha U_{k-1}(sqrt c),
//     sign that of U_{k-1}'s rational factor. Equal cosines (signs and squares, in rationals)
//     and sine signs mean theta = k alpha mod 2 pi; an open fan's sweep is theta mod 2 pi (its
//     corners turn counter-clockwise from e to f), and |A - k alpha| <= 1e-9 + E_A + k (alpha_d
//     - alpha) < 1 < 2 pi, so A = k alpha. Then h_alpha A = k ln(2 cos alpha) and the claim is
//     max(|e|^2, |f|^2) <= (4c)^k min(|e|^2, |f|^2), in rationals. (A pair ON the bound -- the
//     grid's legs and diagonals at 45 degrees -- has margin exactly 0: no enclosure decides it.)
//  3. MPFR interval evaluation at 128, 256, 512, 1024 bits, every quantity as [lo, hi] with
//     directed rounding: corner angles arccos of [s_lo, s_hi] around dot / sqrt(len2) (exact
//     rationals; arccos decreasing), summed; L = 0.5 ln(R), R = the exact ratio of the squared
//     lengths (>= 1); h_alpha: T's alpha: h = N / alpha with N = 0.5 ln(4c) enclosed from the
//     exact rational 4c and 1/alpha from alpha's enclosure (verify/theorems/exact_alpha.h), a
//     product of intervals; a given double alpha: ln(2 [cos alpha]) / alpha, the point alpha
//     exact. (h is strictly decreasing on (0, pi/2): h' = -(alpha tan alpha + ln(2 cos alpha)) /
//     alpha^2, and g = alpha tan alpha + ln(2 cos alpha) has g(0) = ln 2 > 0, g' = alpha sec^2 alpha
//     > 0; so [h(alpha_hi), h(alpha_lo)] would enclose it too -- the N/alpha form is tighter.)
//     margin_lo >= 0 holds, margin_hi < 0 fails; otherwise the next precision.
//  Anything left is undecided.

namespace {

constexpr mpfr_prec_t kMitchellPrecisions[] = {128, 256, 512, 1024};

// A fixed number of MPFR values of one precision.
class MpfrArray {
 public:
  MpfrArray(std::size_t n, mpfr_prec_t prec) : v_(n) {
    for (auto& x : v_) mpfr_init2(&x, prec);
  }
  ~MpfrArray() {
    for (auto& x : v_) mpfr_clear(&x);
  }
  MpfrArray(const MpfrArray&) = delete;
  MpfrArray& operator=(const MpfrArray&) = delete;
  mpfr_ptr operator[](std::size_t i) { return &v_[i]; }
  [[nodiscard]] std::size_t size() const { return v_.size(); }

 private:
  std::vector<__mpfr_struct> v_;
};

// [lo, hi] around the angle in [0, pi] with cos = dot / sqrt(len2), len2 > 0; t1, t2 scratch.
void enclose_angle(const Rational& dot, const Rational& len2, mpfr_ptr lo, mpfr_ptr hi, mpfr_ptr t1, mpfr_ptr t2) {
  const Rational q = dot * dot / len2;  // cos^2 in [0, 1]
  mpfr_set_rational(t1, q, MPFR_RNDD);
  mpfr_sqrt(t1, t1, MPFR_RNDD);  // s_lo <= |cos|
  mpfr_set_rational(t2, q, MPFR_RNDU);
  mpfr_sqrt(t2, t2, MPFR_RNDU);  // s_hi >= |cos|
  if (mpfr_cmp_ui(t2, 1) > 0) mpfr_set_ui(t2, 1, MPFR_RNDN);
  if (dot.sign() >= 0) {
    mpfr_acos(lo, t2, MPFR_RNDD);
    mpfr_acos(hi, t1, MPFR_RNDU);
  } else {  // cos in [-s_hi, -s_lo]
    mpfr_neg(t1, t1, MPFR_RNDN);
    mpfr_neg(t2, t2, MPFR_RNDN);
    mpfr_acos(lo, t1, MPFR_RNDD);
    mpfr_acos(hi, t2, MPFR_RNDU);
  }
}

// [a_lo, a_hi] * [b_lo, b_hi] for b_lo >= 0, directed rounding.
void mul_by_nonnegative(mpfr_ptr lo, mpfr_ptr hi, mpfr_srcptr a_lo, mpfr_srcptr a_hi, mpfr_srcptr b_lo,
                        mpfr_srcptr b_hi) {
  mpfr_mul(lo, a_lo, mpfr_sgn(a_lo) >= 0 ? b_lo : b_hi, MPFR_RNDD);
  mpfr_mul(hi, a_hi, mpfr_sgn(a_hi) >= 0 ? b_hi : b_lo, MPFR_RNDU);
}

// h_alpha enclosed at each precision level, and the exact data of the equality test.
class MitchellAlpha {
 public:
  MitchellAlpha(const ExactMinAngle* exact, double value) : exact_(exact), value_(value) {
    free_mpfr_cache_at_thread_exit();
    for (std::size_t l = 0; l < std::size(kMitchellPrecisions); ++l) {
      levels_.push_back(std::make_unique<MpfrArray>(4, kMitchellPrecisions[l]));
      ok_.push_back(enclose_h(*levels_.back()));
    }
    MpfrArray& z = *levels_[0];
    alpha_lo = mpfr_get_d(z[2], MPFR_RNDD);
    alpha_hi = mpfr_get_d(z[3], MPFR_RNDU);
    alpha_d = 0.5 * (alpha_lo + alpha_hi);
    if (ok_[0]) {
      const double lo = mpfr_get_d(z[0], MPFR_RNDD), hi = mpfr_get_d(z[1], MPFR_RNDU);
      h_d = 0.5 * (lo + hi);
      w_h = std::max(up(hi - h_d), up(h_d - lo));
      if (!std::isfinite(h_d) || !std::isfinite(w_h)) ok_[0] = false;
    }
    if (exact_ != nullptr) {
      four_c = 4 * exact_->cos2;
      T_ = {Rational(1), Rational(1)};  // T_0 = 1, T_1 = sqrt c
      U_ = {Rational(1), Rational(2)};  // U_0 = 1, U_1 = 2 sqrt c
      pow_ = {Rational(1)};
    }
  }
  [[nodiscard]] bool ok(std::size_t level) const { return ok_[level]; }
  mpfr_ptr h_lo(std::size_t level) { return (*levels_[level])[0]; }
  mpfr_ptr h_hi(std::size_t level) { return (*levels_[level])[1]; }
  [[nodiscard]] bool exact() const { return exact_ != nullptr; }
  [[nodiscard]] const Rational& cos2() const { return exact_->cos2; }

  // T_k(sqrt c) = T(k) sqrt(c)^(k mod 2); U_k(sqrt c) = U(k) sqrt(c)^(k mod 2); (4c)^k.
  const Rational& T(std::size_t k) { return chebyshev(T_, k); }
  const Rational& U(std::size_t k) { return chebyshev(U_, k); }
  const Rational& four_c_pow(std::size_t k) {
    while (pow_.size() <= k) pow_.push_back(pow_.back() * four_c);
    return pow_[k];
  }

  double alpha_lo = 0, alpha_hi = 0, alpha_d = 0, h_d = 0, w_h = 0;
  Rational four_c;

 private:
  // X_{k+1} = 2 sqrt(c) X_k - X_{k-1} on the rational factors: 2 sqrt(c) sqrt(c)^(k mod 2) is
  // 2 c when k is odd (then X_{k+1} even) and 2 sqrt(c) when k is even.
  const Rational& chebyshev(std::vector<Rational>& x, std::size_t k) {
    while (x.size() <= k) {
      const std::size_t n = x.size() - 1;  // next is X_{n+1}
      Rational next = n % 2 == 1 ? Rational(2 * exact_->cos2 * x[n]) : Rational(2 * x[n]);
      next -= x[n - 1];
      x.push_back(std::move(next));
    }
    return x[k];
  }
  // z[0], z[1]: h_lo, h_hi; z[2], z[3]: alpha_lo, alpha_hi. False when h cannot be enclosed.
  bool enclose_h(MpfrArray& z) {
    const mpfr_prec_t prec = mpfr_get_prec(z[0]);
    MpfrArray t(4, prec);
    if (exact_ != nullptr) {
      enclose_alpha(*exact_, z[2], z[3]);
      if (mpfr_sgn(z[2]) <= 0 || mpfr_cmp_d(z[3], 1.57) >= 0) return false;
      // N = 0.5 ln(4c) in [t0, t1]; 1/alpha in [t2, t3].
      const Rational fc = 4 * exact_->cos2;
      mpfr_set_rational(t[0], fc, MPFR_RNDD);
      mpfr_log(t[0], t[0], MPFR_RNDD);
      mpfr_set_rational(t[1], fc, MPFR_RNDU);
      mpfr_log(t[1], t[1], MPFR_RNDU);
      mpfr_div_2ui(t[0], t[0], 1, MPFR_RNDD);
      mpfr_div_2ui(t[1], t[1], 1, MPFR_RNDU);
      mpfr_ui_div(t[2], 1, z[3], MPFR_RNDD);
      mpfr_ui_div(t[3], 1, z[2], MPFR_RNDU);
      mul_by_nonnegative(z[0], z[1], t[0], t[1], t[2], t[3]);
    } else {
      mpfr_set_d(z[2], value_, MPFR_RNDN);  // exact: prec >= 53
      mpfr_set_d(z[3], value_, MPFR_RNDN);
      if (!(value_ > 0) || !(value_ < 1.57)) return false;
      // cos decreasing on (0, pi/2): [cos]_lo, [cos]_hi of the exact point alpha.
      mpfr_cos(t[0], z[2], MPFR_RNDD);
      mpfr_cos(t[1], z[2], MPFR_RNDU);
      if (mpfr_sgn(t[0]) <= 0) return false;
      mpfr_mul_2ui(t[0], t[0], 1, MPFR_RNDD);
      mpfr_mul_2ui(t[1], t[1], 1, MPFR_RNDU);
      mpfr_log(t[0], t[0], MPFR_RNDD);
      mpfr_log(t[1], t[1], MPFR_RNDU);
      mpfr_div(z[0], t[0], z[2], MPFR_RNDD);
      mpfr_div(z[1], t[1], z[2], MPFR_RNDU);
    }
    return true;
  }

  const ExactMinAngle* exact_;
  double value_;
  std::vector<std::unique_ptr<MpfrArray>> levels_;
  std::vector<bool> ok_;
  std::vector<Rational> T_, U_, pow_;
};

// One fan's exact data and MPFR prefix sums, filled when a pair first needs them.
struct FanExact {
  std::vector<Rational> len2;  // |v s_i|^2
  std::vector<std::unique_ptr<MpfrArray>> sweep;  // per level: [2i] lo, [2i + 1] hi of sweep to spoke i
};

enum class Decision { Holds, Fails, Undecided };

MitchellMeasure measure(const TriMesh& mesh, MitchellAlpha& A) {
  MitchellMeasure m;
  m.alpha_lo = A.alpha_lo;
  m.alpha_hi = A.alpha_hi;
  m.alpha_enclosed = A.ok(0);
  const MeshTopology topo(mesh);
  const double h_read = A.ok(0) ? A.h_d : constants::h_alpha(A.alpha_d);  // reading: worst ratio
  Rational dot, cross;
  for (Index v = 0; v < mesh.points.size(); ++v) {
    if (!topo.vertex_used(v)) continue;
    const Point2& V = mesh.points[v];
    for (const Fan& fan : fans_of(topo, v)) {
      const std::size_t k = fan.spokes.size();
      std::vector<double> log_len(k), sweep(k, 0.0), len2_d(k);
      for (std::size_t i = 0; i < k; ++i) {
        len2_d[i] = rounded::squared_distance(V, mesh.points[fan.spokes[i]]);
        log_len[i] = 0.5 * std::log(len2_d[i]);
        if (i > 0) sweep[i] = sweep[i - 1] + corner_angle(V, mesh.points[fan.spokes[i - 1]], mesh.points[fan.spokes[i]]);
      }
      FanExact fx;
      const auto exact_lengths = [&]() {
        if (!fx.len2.empty()) return;
        fx.len2.resize(k);
        for (std::size_t i = 0; i < k; ++i) exact::squared_distance(V, mesh.points[fan.spokes[i]], fx.len2[i]);
      };
      const auto fan_sweep = [&](std::size_t level) -> MpfrArray& {
        if (fx.sweep.size() <= level) fx.sweep.resize(level + 1);
        if (!fx.sweep[level]) {
          fx.sweep[level] = std::make_unique<MpfrArray>(2 * k, kMitchellPrecisions[level]);
          MpfrArray& s = *fx.sweep[level];
          MpfrArray t(4, kMitchellPrecisions[level]);
          mpfr_set_ui(s[0], 0, MPFR_RNDN);
          mpfr_set_ui(s[1], 0, MPFR_RNDN);
          Rational d;
          for (std::size_t i = 1; i < k; ++i) {
            exact::dot(V, mesh.points[fan.spokes[i - 1]], mesh.points[fan.spokes[i]], d);
            enclose_angle(d, fx.len2[i - 1] * fx.len2[i], t[0], t[1], t[2], t[3]);
            mpfr_add(s[2 * i], s[2 * i - 2], t[0], MPFR_RNDD);
            mpfr_add(s[2 * i + 1], s[2 * i - 1], t[1], MPFR_RNDU);
          }
        }
        return *fx.sweep[level];
      };
      for (std::size_t i = 0; i < k; ++i) {
        for (std::size_t j = i + 1; j < k; ++j) {
          ++m.pairs;
          double angle = sweep[j] - sweep[i];
          std::size_t n_c = j - i;
          if (fan.closed) {
            angle = corner_angle(V, mesh.points[fan.spokes[i]], mesh.points[fan.spokes[j]]);
            n_c = 1;
          }
          const double lr = std::fabs(log_len[i] - log_len[j]);
          Decision d = Decision::Undecided;
          // 1. The double filter.
          const bool normal = len2_d[i] >= std::numeric_limits<double>::min() &&
                              len2_d[j] >= std::numeric_limits<double>::min() && std::isfinite(len2_d[i]) &&
                              std::isfinite(len2_d[j]);
          if (A.ok(0) && normal && k < (1u << 20)) {
            const double margin = A.h_d * angle - lr;
            const double EA = static_cast<double>(n_c + 1) * 0x1p-39;
            const double EL = 0x1p-42 * (1 + 2 * std::fabs(log_len[i]) + 2 * std::fabs(log_len[j])) + 0x1p-52 * lr;
            const double E = 2 * (A.w_h * (angle + EA) + std::fabs(A.h_d) * EA + EL +
                                  0x1p-51 * (std::fabs(A.h_d) * angle + lr + std::fabs(margin)));
            if (std::fabs(margin) > E) {
              d = margin > 0 ? Decision::Holds : Decision::Fails;
              ++m.decided_by_double;
            }
          }
          // 2. The equality test: angle ef = k alpha exactly.
          if (d == Decision::Undecided && A.exact()) {
            const double kd = std::nearbyint(angle / A.alpha_d);
            if (kd >= 1 && kd < 1e6 && std::fabs(angle - kd * A.alpha_d) <= 1e-9) {
              const auto kk = static_cast<std::size_t>(kd);
              exact_lengths();
              const Point2 &E0 = mesh.points[fan.spokes[i]], &F0 = mesh.points[fan.spokes[j]];
              exact::dot(V, E0, F0, dot);
              exact::cross(V, E0, F0, cross);
              const int sin_sign = fan.closed ? (cross.sign() != 0 ? 1 : 0) : cross.sign();
              const Rational& t = A.T(kk);
              const Rational& u = A.U(kk - 1);
              bool equal = dot.sign() == t.sign() && sin_sign == u.sign();
              if (equal && dot.sign() != 0) {
                const Rational L2 = fx.len2[i] * fx.len2[j];
                const Rational rhs = kk % 2 == 0 ? Rational(t * t * L2) : Rational(t * t * A.cos2() * L2);
                equal = dot * dot == rhs;
              }
              if (equal) {
                const Rational& big = fx.len2[i] >= fx.len2[j] ? fx.len2[i] : fx.len2[j];
                const Rational& small = fx.len2[i] >= fx.len2[j] ? fx.len2[j] : fx.len2[i];
                d = big <= A.four_c_pow(kk) * small ? Decision::Holds : Decision::Fails;
                ++m.decided_equal_exactly;
              }
            }
          }
          // 3. MPFR intervals.
          if (d == Decision::Undecided) {
            exact_lengths();
            const Rational& big = fx.len2[i] >= fx.len2[j] ? fx.len2[i] : fx.len2[j];
            const Rational& small = fx.len2[i] >= fx.len2[j] ? fx.len2[j] : fx.len2[i];
            const Rational R = big / small;
            if (fan.closed) exact::dot(V, mesh.points[fan.spokes[i]], mesh.points[fan.spokes[j]], dot);
            for (std::size_t level = 0; level < std::size(kMitchellPrecisions) && d == Decision::Undecided; ++level) {
              if (!A.ok(level)) break;
              const mpfr_prec_t prec = kMitchellPrecisions[level];
              MpfrArray t(8, prec);  // 0,1: angle; 2,3: L; 4,5: h angle; 6,7 scratch / margin
              if (fan.closed) {
                enclose_angle(dot, fx.len2[i] * fx.len2[j], t[0], t[1], t[6], t[7]);
              } else {
                MpfrArray& s = fan_sweep(level);
                mpfr_sub(t[0], s[2 * j], s[2 * i + 1], MPFR_RNDD);
                mpfr_sub(t[1], s[2 * j + 1], s[2 * i], MPFR_RNDU);
                if (mpfr_sgn(t[0]) < 0) mpfr_set_ui(t[0], 0, MPFR_RNDN);  // an angle is >= 0
              }
              mpfr_set_rational(t[2], R, MPFR_RNDD);
              mpfr_log(t[2], t[2], MPFR_RNDD);
              mpfr_div_2ui(t[2], t[2], 1, MPFR_RNDD);
              mpfr_set_rational(t[3], R, MPFR_RNDU);
              mpfr_log(t[3], t[3], MPFR_RNDU);
              mpfr_div_2ui(t[3], t[3], 1, MPFR_RNDU);
              mul_by_nonnegative(t[4], t[5], A.h_lo(level), A.h_hi(level), t[0], t[1]);
              mpfr_sub(t[6], t[4], t[3], MPFR_RNDD);  // margin_lo
              mpfr_sub(t[7], t[5], t[2], MPFR_RNDU);  // margin_hi
              if (m.max_precision < prec) m.max_precision = static_cast<int>(prec);
              if (mpfr_sgn(t[6]) >= 0) d = Decision::Holds;
              else if (mpfr_sgn(t[7]) < 0) d = Decision::Fails;
            }
            if (d != Decision::Undecided) ++m.decided_by_mpfr;
          }
          if (d == Decision::Fails && m.fails++ == 0) {
            m.fail_vertex = v;
            m.fail_e = fan.spokes[i];
            m.fail_f = fan.spokes[j];
          }
          if (d == Decision::Undecided && m.undecided++ == 0) {
            m.undecided_vertex = v;
            m.undecided_e = fan.spokes[i];
            m.undecided_f = fan.spokes[j];
          }
          // The reading: the worst ratio, in double.
          const double bound = h_read * angle;
          const double ratio = bound > 0 ? lr / bound : (lr > 0 ? kInf : 0);
          if (ratio > m.worst_ratio) {
            m.worst_ratio = ratio;
            m.vertex = v;
            const bool i_longer = log_len[i] >= log_len[j];
            m.e_end = i_longer ? fan.spokes[i] : fan.spokes[j];
            m.f_end = i_longer ? fan.spokes[j] : fan.spokes[i];
            m.angle = angle;
            m.length_ratio = std::exp(lr);
          }
        }
      }
    }
  }
  return m;
}

}  // namespace

MitchellMeasure lemma_7_0_5_measure(const TriMesh& mesh) {
  const ExactMinAngle a = exact_minimum_angle(mesh);
  if (!a.found) return MitchellMeasure{};
  MitchellAlpha alpha(&a, 0);
  return measure(mesh, alpha);
}

MitchellMeasure lemma_7_0_5_measure(const TriMesh& mesh, double alpha) {
  MitchellAlpha A(nullptr, alpha);
  return measure(mesh, A);
}


SpiralBounds spiral_lower_bounds(std::size_t n_int) {
  SpiralBounds b{};
  const double n = static_cast<double>(n_int);
  b.alpha = constants::kPi / n;  // Definition 7.3.1's alpha
  b.h_alpha = constants::h_alpha(b.alpha);
  b.eps_n = std::max(10 * constants::kPi / (n * std::log(2.0)), -2 * std::log2(std::cos(b.alpha)));
  b.scale = std::log(2.0) / b.alpha * std::log(1 / b.alpha);
  b.theorem = (1 - b.eps_n) * b.scale;
  b.proof_23 = (b.h_alpha - 5) * std::log(1 / b.alpha);
  return b;
}

}  // namespace drlab::verify
