// Every constant S. Pav's thesis (Delaunay Refinement Algorithms) derives, as a function of
// the input's angle bound θ*, the angle parameter κ (κ̂ for the adaptive algorithm), the
// largest input degree d (§3.2) and the augmenter's γ (Chapter IV) — `drlab constants`.
//
// Plain double arithmetic with <cmath>: the values `drlab constants` prints and the reports
// read. A check that decides against a constant takes its enclosure instead
// (verify/hypotheses/constants_enclosed.h: the per-event grading checks), so that no verdict
// rests on libm's rounding (docs/exactness.md says which constants are enclosed so far). Where the thesis defines a number by an equation
// or an extremum rather than a closed form (the 36.53° threshold of §5.2, the 21.47° crossover
// of Corollary 5.5.4, the 37.59° trade-off of Theorem 7.2.2, Figure 33's minimum, the
// maxima of §7.1) it is solved here by bisection or golden-section search (kSolveTol below)
// and the method is reported with the value, so that the closed forms the thesis gives can be
// checked against an independent solution.
//
// This is part of verify/ (the second opinion): it includes no engine header, in particular not
// engine/core/guarantees.h, whose output-angle bounds tests/verify/test_constants.cpp compares
// with the ones computed here.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace drlab::verify::constants {

inline constexpr double kPi = 3.14159265358979323846;
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg) { return deg * kPi / 180.0; }

// Bisection and golden-section search stop when the bracket is narrower than this (radians,
// or the variable's own unit), or after 200 halvings / 300 golden steps.
inline constexpr double kSolveTol = 1e-13;

// The root of f in [lo, hi], f(lo) and f(hi) of opposite signs (or one of them zero);
// nullopt when they are not. Bisection: deterministic, never leaves the bracket.
std::optional<double> bisect(const std::function<double(double)>& f, double lo, double hi, double tol = kSolveTol);
// The minimiser of a unimodal f on [lo, hi] by golden-section search (tol on the abscissa).
double golden_min(const std::function<double(double)>& f, double lo, double hi, double tol = 1e-10);

// ---- The formulas, radians in, each naming its place in the thesis. ---------------------------
// Lemma 2.5.4: C₂ = (1 + 2(β+ρ) sin κ)/(1 − 2ρ√2 sin κ), C₁ = ρ(1 + √2 C₂), for
// κ < arcsin(1/(2ρ√2)) (nullopt otherwise: the denominator is not positive).
double kappa_max_generic(double rho);
std::optional<double> c2_generic(double beta, double rho, double kappa);
std::optional<double> c1_generic(double beta, double rho, double kappa);
// Corollary 2.5.7 (1): |P' \ P| ≤ 2(2(β + C₁) + 3)²/π ∫ 1/lfs².
std::optional<double> cardinality_2_5_7(double beta, double rho, double kappa);
// Theorem 3.2.7 (Corollary 3.2.6): ρ = (2 cos θ*)^(d−1), β = 3 + 2ρ; both ρ's read θ* ∧ π/3
// (Definition 2.5.3's 1 <= ρ; constants.cpp says why).
double rho_cosines(double theta_star, int degree);
// Theorem 3.3.8 (Lemma 3.3.7): ρ = 1/(2 sin(θ*/2)), β = 1 + ρ(1 + 4/sin θ*).
double rho_lengths(double theta_star);
double beta_lengths(double theta_star);
// Algorithms 3 and 4 (§4.2, FEATURESIZEAUGMENT and FEATURESIZEAUGMENT'): each augmenting point
// p on a segment (x, y) at |x - p| = t l, t = 2/(1 + √13), l the shortest segment of x's
// collection (Algorithm 4: of every segment at x). Claim 4.2.3 says they are (3 + √13)/2-Feature
// Size Augmenters; that is false, they are (5 + √13)/2-FSAs and no better. Rederived from the
// claim's proof, with S = (a, b), L = |a - b|, l_a, l_b <= L the shortest lengths at a and b
// (S is in both collections) and lfs(x) <= |x - a| v |x - b| on S (a and b are disjoint
// features):
//   S' = S:            lfs(x) <= L = |S'|, γ >= 1;
//   S' = (a, p), p near a: |a - p| = t l_a and lfs(x) <= |x - c| <= |x - a| + l_a, (a, c) of
//                      length l_a, so lfs(x)/|a - p| <= 1 + 1/t = (3 + √13)/2;
//   S' = (a, p), p near b: |a - p| = L - t l_b >= (1 - t)L and lfs(x) <= L: 1/(1 - t) ≈ 1.87;
//   S' = (p, q), |a - p| = t l_a, |q - b| = t l_b: |p - q| = L - t(l_a + l_b). The proof bounds
//                      lfs(x) by |x - a| v |x - b| <= 2/(1 + √13)|a - b| = tL, which no x of
//                      (a, b) meets (|x - a| v |x - b| >= L/2 > tL: its wrong step). On [p, q]
//                      |x - a| v |x - b| <= max{|q - a|, |p - b|} = L - t min{l_a, l_b}, so with
//                      m = min, M = max: lfs(x)/|p - q| <= (L - tm)/(L - t(m + M)), increasing in
//                      M <= L and then in m (d/du (1 - tu)/(1 - t - tu) = t²/(1 - t - tu)² > 0),
//                      largest at m = M = L: (1 - t)/(1 - 2t) = (√13 - 1)/(√13 - 3) = (5 + √13)/2.
// The bound is attained: on examples/l-shape.poly after fsa-all, the piece (1.434, 1)-(1.566, 1)
// of the unit segment (1, 1)-(2, 1), both of whose ends have shortest length 1, has
// lfs(p) = |p - b| = 1 - t at its end p (tests/verify/test_theorems_augment.cpp, Claim423).
// With it Theorem 4.2.2 gives σ = sin θ*/(2γ + 3) = sin θ*/(8 + √13) (the thesis: sin θ*/(6 + √13)),
// Lemma 5.7.2's hypothesis γ >= 3 holds, and §5.8's μ = (2γ + 1)(η + 3η/sin θ*) has
// 2γ + 1 = 6 + √13 (the thesis: 4 + √13).
double gamma_claim_4_2_3();      // (3 + √13)/2 ≈ 3.3028: Claim 4.2.3 as stated (false)
double gamma_algorithms_3_4();   // (5 + √13)/2 ≈ 4.3028: Algorithms 3 and 4, corrected
// Theorem 4.1.2: σ = sin θ*/(2γ − 1); Theorem 4.2.2: σ = sin θ*/(2γ + 3).
double sigma_bounded_reduction(double theta_star, double gamma);
double sigma_feature_size(double theta_star, double gamma);
// Corollary 5.3.4 / Lemma 5.4.2: η = 1 + √2/(1 − 2 sin κ̂), finite for κ̂ < π/6.
std::optional<double> eta(double kappa_hat);
// Lemma 5.4.3: μ = 4η(1 + 1/sin θ*).
std::optional<double> mu_5_4_3(double theta_star, double kappa_hat);
// Lemmas 5.7.1, 5.7.2, 6.1.4: μ = (2γ + 1)(η + 3η/sin θ*).
std::optional<double> mu_augmented(double theta_star, double kappa_hat, double gamma);
// Theorem 5.4.4: C = max{1/(1 − 2 sin κ̂), 1 + 2 sin κ̂ (1 + μ)} (the proof's form; the theorem
// states the second term, which the proof shows is the larger).
double c_5_4_4(double kappa_hat, double mu);
// Lemma 5.5.3: arctan(sin θ/(2 − cos θ)).
double lemma_553(double theta);
// Corollary 5.6.1's α = min{κ̂, arctan(sin θ*/(2 − cos θ*))}.
double min_output_angle(double theta_star, double kappa_hat);
// Corollary 5.5.4: max{π − 2κ̂, π − 2 arcsin((√3 − 1)/2)}.
double max_output_angle(double kappa_hat);
// Corollary 5.6.1 (7): the packing's exact factor 1/(2 ln(1 + 1/(2(μ+1)))) and the stated
// bound 1.02(μ + 1); (8): (2μ + 3)²/π.
double midpoint_packing_exact(double mu);
double midpoint_packing_5_6_1(double mu);
double circumcenter_packing_5_6_1(double mu);
// §7.1: h_α = ln(2 cos α)/α, g_α(θ) = e^(−h_α θ), j_α(ψ) = h_α g_α(ψ)/(sin ψ + h_α cos ψ).
double h_alpha(double alpha);
double j_alpha(double alpha, double psi);
// Theorem 7.2.2 (18), (19): bounds on ∫_p^m 1/lfs_T along half an edge.
double whirl_bound_18(double alpha);
double whirl_bound_19(double alpha);
// Figure 33 (Lemma 7.2.1): √(h_α² + 1) (tan α)/2 g_α(−arctan(1/h_α)).
double figure33(double alpha);
// §5.8: ζ_m, ζ_t, ζ = 1 + ζ_m + ζ_t and the naïve ζ′, for μ and α as given.
double zeta_m_5_8(double mu, double alpha);
double zeta_t_5_8(double mu, double alpha);
double zeta_prime_5_8(double mu, double theta_star, double alpha);
// §7.4 (Ruppert's algorithm, non-acute input, α < arcsin(1/(2√2))):
// C_T = (1 + 2 sin α)/(1 − 2√2 sin α), C_S = (1 + √2)/(1 − 2√2 sin α),
// ζ′ = (2/π)(2C_S + 3)²(21.5/α + 11.9), ζ_m = 6/(2 ln(1 + 1/(2(C_S+1)))) × bound (18),
// ζ_t = (1/π)(2C_T + 3)²(21.5/α + 11.9), ζ = 1 + ζ_m + ζ_t.
std::optional<double> ruppert_ct(double alpha);
std::optional<double> ruppert_cs(double alpha);
std::optional<double> zeta_prime_ruppert(double alpha);
std::optional<double> zeta_m_ruppert(double alpha);
std::optional<double> zeta_t_ruppert(double alpha);
std::optional<double> zeta_ruppert(double alpha);

// ---- Constants the thesis defines by an equation or an extremum, solved numerically. -------
// Corollary 5.5.4: the κ where π − 2κ = (2/3)(π + arcsin(2 sin κ) − κ) (bisection on [1°, 30°]).
double solve_max_angle_crossover();
// Lemma 5.3.2's remark: the κ̂ with (2 sin κ̂)³ = 1/√2 (bisection on [0, 30°]).
double solve_kappa_hat_max();
// §5.2 (and §1.3): the θ* at which arctan(sin θ*/(2 − cos θ*)) = κ̂, above which the adaptive
// variant is unnecessary (bisection on [0, π/3]); nullopt when κ̂ > π/6 (no such θ*).
std::optional<double> solve_adaptive_threshold(double kappa_hat);
// Theorem 7.2.2: the α at which bounds (18) and (19) are equal (bisection on [30°, 45°]).
double solve_whirl_tradeoff();
// Figure 33: the minimiser on (0, π/3] (a 600-point scan, then golden section about the best).
std::pair<double, double> solve_figure33_min();  // {argmin α, value}
// §7.1: max over h ≥ 0 of h e^(−πh/2) (= j_α(π/2) maximised over α), by golden section on [0, 10].
std::pair<double, double> solve_j_pi2_max();  // {argmax h, value}

// ---- `drlab constants` --------------------------------------------------------------------------
struct Params {
  double theta_star_deg = 60;
  double kappa_deg = 0;              // κ for §§2–3 and §7.4, κ̂ for Chapters V–VI
  std::optional<int> degree;         // §3.2's d; default min{7, ⌊2π/θ*⌋}
  std::optional<double> gamma;       // Chapter IV's γ; default per augmenter (5, (5+√13)/2)
  std::optional<double> alpha_deg;   // Chapter VII's α (the whirl's); default α = min_output_angle
};

struct Constant {
  std::string name, symbol;
  std::optional<double> value;  // nullopt: undefined or infinite here (why_not says why)
  std::string unit;             // "deg", or "" for a pure number
  std::string section, formula;
  bool applies = true;          // the theorem's hypotheses hold for these parameters
  std::string why_not;          // which hypothesis fails (when !applies or !value)
  std::string method;           // for solved constants: how
  std::vector<std::pair<std::string, double>> parameters;  // the γ, d, α, ... it was evaluated at
};

// Every constant, in the thesis's order. Never a non-finite value: such a value is nullopt
// with why_not set.
std::vector<Constant> all_constants(const Params& p);
// One constant by name (tests); throws std::out_of_range when there is none.
const Constant& find(const std::vector<Constant>& cs, const std::string& name);
// The "constants" array of drlab.constants/1 (docs/constants.md).
nlohmann::ordered_json to_json(const std::vector<Constant>& cs);

}  // namespace drlab::verify::constants
