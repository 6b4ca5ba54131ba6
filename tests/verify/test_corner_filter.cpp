// verify/theorems/corner_filter.h: the plain-double corner angle and cosine stay within the
// proven bound of the correctly rounded / exact values on near-degenerate corners (where the
// plain double value is visibly NOT the correctly rounded one, so a filter that trusted it
// without the margin would pick a wrong corner), and the scans that skip corners by it --
// minimum_angle (Lemma 7.0.5's reading) and exact_minimum_angle (the exact α) -- give the same
// value and the same first witness as the scan over every corner.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "verify/exact.h"
#include "verify/lfs/rounded.h"
#include "verify/theorems/corner_filter.h"
#include "verify/theorems/exact_alpha.h"
#include "verify/theorems/theorems_ch7.h"

namespace {

using drlab::Point2;
using drlab::TriMesh;
using drlab::verify::Rational;
namespace cf = drlab::verify::corner_filter;
namespace rounded = drlab::verify::rounded;
namespace exact = drlab::verify::exact;

// Thin triangles far from the origin (large offsets, short edges, ulp-level perturbations):
// the regime where the plain double cross and dot are furthest from the exact ones.
std::vector<std::array<Point2, 3>> adversarial_corners() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<std::array<Point2, 3>> out;
  for (const double offset : {0.0, 1.0, 3.0e3, 1.7e7, 6.1e12}) {
    for (const double size : {1.0, 1e-3, 1e-6}) {
      for (int i = 0; i < 400; ++i) {
        const Point2 r{offset + size * unit(rng), offset / 3 + size * unit(rng)};
        const double thin = std::ldexp(1.0, -static_cast<int>(rng() % 40));
        const Point2 p{r.x + size * (1 + unit(rng)), r.y + size * thin * unit(rng)};
        const Point2 q{r.x + size * (1 + unit(rng)), r.y + size * thin * unit(rng)};
        if (p == r || q == r || p == q) continue;
        out.push_back({r, p, q});
      }
    }
  }
  return out;
}

TEST(CornerFilter, WithinItsBoundOfTheRoundedAngleAndTheExactCosine) {
  std::size_t differs = 0;
  for (const auto& [r, p, q] : adversarial_corners()) {
    double angle = 0, cosine = 0;
    ASSERT_TRUE(cf::approx_corner(r, p, q, angle, cosine));
    const double reference = rounded::corner_angle(r, p, q);
    EXPECT_LE(std::fabs(angle - reference), cf::kAngleMargin / 10) << r.x << " " << r.y;
    if (angle != reference) ++differs;
    // The exact cosine's square, against [cosine -+ margin / 10]^2 with the right signs.
    Rational dot, la, lb;
    exact::dot(r, p, q, dot);
    exact::squared_distance(r, p, la);
    exact::squared_distance(r, q, lb);
    const double lo = cosine - cf::kCosineMargin / 10, hi = cosine + cf::kCosineMargin / 10;
    // lo <= dot / sqrt(la lb) <= hi, decided exactly by signs and squares.
    const auto compare = [&](double c) {  // sign(dot / sqrt(la lb) - c)
      const int sd = dot.sign(), sc = c > 0 ? 1 : (c < 0 ? -1 : 0);
      if (sd != sc) return sd > sc ? 1 : -1;
      if (sd == 0) return 0;
      const Rational C(c);
      const Rational lhs = dot * dot, rhs = C * C * la * lb;
      const int m = lhs > rhs ? 1 : (lhs < rhs ? -1 : 0);
      return sd > 0 ? m : -m;
    };
    EXPECT_GE(compare(lo), 0) << r.x << " " << r.y;
    EXPECT_LE(compare(hi), 0) << r.x << " " << r.y;
  }
  // The plain double angle is not the correctly rounded one on this set: a filter without the
  // margin (skip when angle > minimum) would be comparing the wrong numbers.
  EXPECT_GT(differs, 100u);
}

// Many translated copies of one thin triangle: equal angles in exact arithmetic whose rounded
// and plain double readings differ in the last bits, so the minimum and its first witness
// depend on every corner's exact reading, not on the plain double order.
TriMesh translated_copies() {
  TriMesh m;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 3000; ++i) {
    const double ox = 1e5 * unit(rng), oy = 1e5 * unit(rng);
    const double eps = i % 7 == 0 ? 1e-9 * unit(rng) : 0;
    const auto base = static_cast<drlab::Index>(m.points.size());
    m.points.push_back({ox, oy});
    m.points.push_back({ox + 1.0, oy + 0.013 + eps});
    m.points.push_back({ox + 0.37, oy + 0.9});
    m.triangles.push_back({{base, base + 1, base + 2}});
  }
  return m;
}

TEST(CornerFilter, MinimumAngleScansEqualTheFullScans) {
  const TriMesh m = translated_copies();
  double full = HUGE_VAL;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      full = std::min(full, rounded::corner_angle(m.points[t.v[k]], m.points[t.v[(k + 1) % 3]], m.points[t.v[(k + 2) % 3]]));
    }
  }
  EXPECT_EQ(drlab::verify::minimum_angle(m), full);
  // The exact minimum corner: the first corner of largest exact cosine, found by comparing
  // every corner exactly.
  const drlab::verify::ExactMinAngle a = drlab::verify::exact_minimum_angle(m);
  ASSERT_TRUE(a.found);
  std::size_t best_t = 0;
  int best_k = -1;
  Rational best_dot, best_len2;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto& tri = m.triangles[t];
      const Point2 &r = m.points[tri.v[k]], &p = m.points[tri.v[(k + 1) % 3]], &q = m.points[tri.v[(k + 2) % 3]];
      Rational dot, la, lb;
      exact::dot(r, p, q, dot);
      exact::squared_distance(r, p, la);
      exact::squared_distance(r, q, lb);
      const Rational len2 = la * lb;
      bool better = best_k < 0;
      if (!better && dot.sign() > 0) {
        // dot / sqrt(len2) > best_dot / sqrt(best_len2), all dots positive here.
        better = best_dot.sign() <= 0 || dot * dot * best_len2 > best_dot * best_dot * len2;
      }
      if (better) {
        best_t = t;
        best_k = k;
        best_dot = dot;
        best_len2 = len2;
      }
    }
  }
  EXPECT_EQ(a.triangle, best_t);
  EXPECT_EQ(a.corner, best_k);
  EXPECT_EQ(a.cos2, best_dot * best_dot / best_len2);
}

}  // namespace
