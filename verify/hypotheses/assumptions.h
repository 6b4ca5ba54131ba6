// The thesis's input assumptions, classified on a PSLG with witnesses (issue #11,
// requirement 3): Assumption 2.2.1 (a)-(d), Assumption 3.2.1 (a)-(c), Assumption 3.3.3
// (pairwise acceptable lengths, Definitions 3.3.1-3.3.2) and Assumption 5.4.1 (a), plus
// theta*, the largest degree d, and which theorems' INPUT hypotheses therefore hold.
// `drlab info` prints the result as its "assumptions" block.
//
// This is the verifier's own computation (it uses only engine/core types and verify/exact.h,
// never engine/kernel or engine/inspect), and every decision is exact: each condition of the
// thesis is rewritten as a sign test on rationals built from the exact dot and cross products
// and squared lengths of the input's (dyadic) coordinates:
//   * angle >= pi/4  <=>  dot <= 0  or  2 dot^2 <= |u|^2 |v|^2     (pi/3: 4 dot^2 <= ...)
//   * 3.2.1 (c), prod_i 2 cos(theta_i) <= 2 with every theta_i acute (so every dot_i > 0):
//     squaring both sides is monotone, and each |u_j|^2 occurs twice in the denominators of
//     a closed cycle of angles, so the condition is 4^k prod_i dot_i^2 <= 4 (prod_j |u_j|^2)^2.
//   * the essential ratio xi of Definition 3.3.1 is kept squared: xi^2 = (|S1|^2/|S2|^2) / 4^j,
//     the unique rational in [1, 4); ess = 1 (Assumption 5.4.1's power of two) <=> xi^2 = 1, and
//     Definition 3.3.2 (b)'s 2 cos t <= xi <= 1/cos t <=> 4 cos^2 t <= xi^2 and xi^2 cos^2 t <= 1.
// The reported numbers (degrees, products, ratios, deviations) are long double readings of
// those exact quantities; no decision is taken on them. One place uses a reading: the bound
// min{7, floor(2 pi / theta*)} of 3.2.1 (b) is reported from long double, but the decision is
// exact because the floor part holds automatically (k segments at a vertex make k consecutive
// angles summing to 2 pi, each at least theta*, so k <= 2 pi / theta*): only k <= 7 is tested.
//
// The JSON, one object per assumption:
//   {"name": "Assumption 3.2.1", "line": thesis line, "holds": bool, "exact": true,
//    "parts": [{"condition": "...", "holds": bool, "witness": {...} or null, ...}]}
// Every vertex and segment id is numbered as the file numbers them (Pslg::first_index).
// Items an invalid PSLG cannot give a meaning to (segments with an endpoint out of range,
// non-finite points, zero-length segments) are skipped by the angle and length parts; 2.2.1
// names them.
#pragma once

#include <mutex>

#include <nlohmann/json.hpp>

#include "engine/core/pslg.h"

namespace drlab::verify {

// {"theta_star_deg", "theta_star", "max_degree", "assumptions": [...], "theorems": [...]}.
nlohmann::json classify_assumptions(const Pslg& g);

// The input's assumptions (verify/hypotheses/assumptions.h), classified once, on first use, by whichever
// check asks first (thread-safe: the checks run on two threads), and read by all.
class InputAssumptions {
 public:
  explicit InputAssumptions(const Pslg& input) : input_(input) {}
  [[nodiscard]] const nlohmann::json& get() const {
    std::call_once(once_, [this] { value_ = classify_assumptions(input_); });
    return value_;
  }

 private:
  const Pslg& input_;
  mutable std::once_flag once_;
  mutable nlohmann::json value_;
};


}  // namespace drlab::verify
