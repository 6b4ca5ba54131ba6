// Ruppert's splitting on concentric circular shells, exactly as §4.1 describes it:
// "When an input segment is first to be split, it is split at its midpoint, leaving two
// subsegments which have one input endpoint each; when either of these two subsegments is
// split, they are split at the point closest to their midpoint which is at a distance 2^k
// from their input endpoint, for integer k; after this, all subsegments are split at their
// midpoints [39]." Powers of two are in absolute units (Triangle's splitencsegs uses the
// same shells).
//
// Every split point is computed from the input segment's endpoints at an exact parameter
// (state::Subsegment::t0, t1; kernel::point_on_segment): a midpoint at the mean of the ends'
// parameters; a shell point at distance d = 2^k from the input endpoint at the parameter
// u = d / |input segment| rounded to a double (so 0 + u or 1 - u, exactly), which puts the
// exact point on the segment at distance d (1 + δ), |δ| <= 2^-52, from its input endpoint.
//
// The shell unit (EngineOptions::shell_unit, drlab mesh --shell-unit U; default 1): the shells
// are at distances U 2^k, the power of two chosen for half / U. U = 1 is the section's absolute
// powers of two. The option exists for exactness, not as a variant of the algorithm: the
// thesis's analysis is invariant under scaling (the run with unit U on input P is, in exact
// arithmetic, the run with unit 1 on P / U scaled by U; lfs, radii and distances all scale by
// U, so every bound lfs(p) <= c r or c |p - q| keeps its constant c). The constants the proofs
// use are therefore unchanged: d / half lies in [2/3, 4/3] whatever U (the closest power of two
// to half / U is within a factor 4/3 of it), so the shorter piece min(d, length - d) is at
// least length / 3, and the imaginary input's gamma is measured from the run by the verifier
// (Lemma 6.1.4) rather than assumed. What U changes is the rounding: on an input whose segments
// all have lengths U 2^j with exact endpoints (generators' pythagorean-fans, U = its
// shell_unit), d / |input segment| is a power of two, the parameter u and the shell point are
// exact, and the imaginary input's adjoining segments have lengths U 2^i: Assumption 6.1.1
// holds as the verifier decides it (by Assumption 5.4.1 of the final imaginary input). With
// U = 1 on the same input u = 2^k / (M 2^j) is rounded and that assumption fails.
//
// §6.1 (adaptive-shells): those first two splits are the "off-center" splits of the
// imaginary input; off-center points are flagged so that the adaptive quality test does not
// treat them as midpoints, "even if it happens to be the midpoint of a segment":
// OffCenterShellSplit. ConcentricShellSplit (ruppert-shells) makes the first split an
// ordinary midpoint, as §4.1 does.
#pragma once

#include <cmath>

#include "engine/policies/quality.h"
#include "engine/policies/split_midpoint.h"

namespace drlab::policies {

template <bool kFirstSplitIsOffCenter>
struct ShellSplit {
  static constexpr const char* kName = kFirstSplitIsOffCenter ? "offcenter-shells" : "concentric-shells";
  static constexpr bool first_split_is_offcenter = kFirstSplitIsOffCenter;

  double unit = 1;  // U: shells at distances U 2^k (see above)
  static ShellSplit from(const PolicyParams& p) {
    ShellSplit s;
    s.unit = p.shell_unit;
    return s;
  }

  // The power of two closest to `half` (ties go to the smaller shell).
  static double closest_power_of_two(double half) {
    int e = 0;
    std::frexp(half, &e);                    // half = m * 2^e, m in [0.5, 1)
    const double lo = std::ldexp(1.0, e - 1);  // lo <= half < 2 lo
    const double hi = 2 * lo;
    return (half - lo) <= (hi - half) ? lo : hi;
  }

  [[nodiscard]] SplitChoice choose(const state::RefineState& st, const state::Subsegment& s, const Point2& a,
                                   const Point2& b) const {
    using state::VertexKind;
    const double length = kernel::distance(a, b);
    if (s.stage == 0) {
      kernel::SegmentParam t = (st.param(s.t0) + st.param(s.t1)) / 2;
      const Point2 p = st.point_on_input(s.input_segment, t);
      return {p, first_split_is_offcenter ? VertexKind::SegmentOffCenter : VertexKind::Midpoint, 0.5 * length, 1,
              first_split_is_offcenter && s.imaginary, std::move(t)};
    }
    const bool a_input = st.is_input_vertex(s.a), b_input = st.is_input_vertex(s.b);
    if (s.stage == 1 && a_input != b_input) {
      // unit == 1: exactly section 4.1's d (half / 1 and 2^k * 1 are exact).
      const double d = unit * closest_power_of_two(0.5 * length / unit);
      const kernel::SegmentParam u(d / st.input_length(s.input_segment));
      kernel::SegmentParam t = a_input ? st.param(s.t0) + u : st.param(s.t1) - u;
      const Point2 p = st.point_on_input(s.input_segment, t);
      return {p, VertexKind::SegmentOffCenter, std::fmin(d, length - d), 2, s.imaginary, std::move(t)};
    }
    kernel::SegmentParam t = (st.param(s.t0) + st.param(s.t1)) / 2;
    const Point2 p = st.point_on_input(s.input_segment, t);
    return {p, VertexKind::Midpoint, 0.5 * length, 2, false, std::move(t)};
  }
};

using ConcentricShellSplit = ShellSplit<false>;  // §4.1
using OffCenterShellSplit = ShellSplit<true>;    // §6.1

}  // namespace drlab::policies
