// The thesis's constants (verify/hypotheses/constants.h). Each formula cites where the thesis states it.
#include "verify/hypotheses/constants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drlab::verify::constants {

namespace {
const double kSqrt2 = std::sqrt(2.0);
const double kSqrt3 = std::sqrt(3.0);
// The whirl bracket of Theorem 7.2.2 (18) uses ln(2 sin(ln 3 / 8)); (19) uses 2 sin(ln 3 / 4).
const double kLn3 = std::log(3.0);

bool finite(double x) { return std::isfinite(x); }
}  // namespace

std::optional<double> bisect(const std::function<double(double)>& f, double lo, double hi, double tol) {
  double flo = f(lo), fhi = f(hi);
  if (!finite(flo) || !finite(fhi)) return std::nullopt;
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if ((flo < 0) == (fhi < 0)) return std::nullopt;
  for (int i = 0; i < 200 && hi - lo > tol; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm == 0) return mid;
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double golden_min(const std::function<double(double)>& f, double lo, double hi, double tol) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 300 && b - a > tol; ++i) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// ---- Lemma 2.5.4, Corollary 2.5.7, Theorems 3.2.7 and 3.3.8 ----------------------------------
double kappa_max_generic(double rho) { return std::asin(1.0 / (2.0 * rho * kSqrt2)); }

std::optional<double> c2_generic(double beta, double rho, double kappa) {
  const double den = 1.0 - 2.0 * rho * kSqrt2 * std::sin(kappa);
  if (!(den > 0)) return std::nullopt;
  return (1.0 + 2.0 * (beta + rho) * std::sin(kappa)) / den;
}

std::optional<double> c1_generic(double beta, double rho, double kappa) {
  auto c2 = c2_generic(beta, rho, kappa);
  if (!c2) return std::nullopt;
  return rho * (1.0 + kSqrt2 * *c2);
}

std::optional<double> cardinality_2_5_7(double beta, double rho, double kappa) {
  auto c1 = c1_generic(beta, rho, kappa);
  if (!c1) return std::nullopt;
  const double k = 2.0 * (beta + *c1) + 3.0;
  return 2.0 * k * k / kPi;
}

// Definition 2.5.3 asks for 1 <= rho: both formulas are read with theta* at most pi/3, the
// largest lower bound the thesis asserts (Assumption 3.2.1 (a), "theta* <= pi/3": an input
// with larger angles also has them all >= pi/3, and a larger bound "does not give any better
// results"), where each is exactly 1. Read at an obtuse theta* the cosine formula would give
// a negative or meaningless rho and the lengths formula one below 1, and Lemma 2.5.4's C1, C2
// with them would be no bound at all (a corpus polygon with theta* = 140.5 degrees gave
// C2 = -0.06; test_verify.Constants.RhoIsReadAtThetaStarAtMostPiOver3).
double rho_cosines(double theta_star, int degree) {
  return std::pow(2.0 * std::cos(std::min(theta_star, kPi / 3.0)), degree - 1);
}
double rho_lengths(double theta_star) { return 1.0 / (2.0 * std::sin(std::min(theta_star, kPi / 3.0) / 2.0)); }
double beta_lengths(double theta_star) {
  return 1.0 + rho_lengths(theta_star) * (1.0 + 4.0 / std::sin(std::min(theta_star, kPi / 3.0)));  // θ* ∧ π/3, as ρ
}

// ---- Chapter IV ---------------------------------------------------------------------------------
double sigma_bounded_reduction(double theta_star, double gamma) { return std::sin(theta_star) / (2.0 * gamma - 1.0); }
double sigma_feature_size(double theta_star, double gamma) { return std::sin(theta_star) / (2.0 * gamma + 3.0); }

// ---- Chapter V ----------------------------------------------------------------------------------
std::optional<double> eta(double kappa_hat) {
  const double den = 1.0 - 2.0 * std::sin(kappa_hat);
  if (!(den > 0)) return std::nullopt;
  return 1.0 + kSqrt2 / den;
}

std::optional<double> mu_5_4_3(double theta_star, double kappa_hat) {
  auto e = eta(kappa_hat);
  if (!e || !(std::sin(theta_star) > 0)) return std::nullopt;
  return 4.0 * *e * (1.0 + 1.0 / std::sin(theta_star));
}

double gamma_claim_4_2_3() { return (3.0 + std::sqrt(13.0)) / 2; }
double gamma_algorithms_3_4() { return (5.0 + std::sqrt(13.0)) / 2; }

std::optional<double> mu_augmented(double theta_star, double kappa_hat, double gamma) {
  auto e = eta(kappa_hat);
  if (!e || !(std::sin(theta_star) > 0)) return std::nullopt;
  return (2.0 * gamma + 1.0) * (*e + 3.0 * *e / std::sin(theta_star));
}

double c_5_4_4(double kappa_hat, double mu) {
  const double s = std::sin(kappa_hat);
  return std::max(1.0 / (1.0 - 2.0 * s), 1.0 + 2.0 * s * (1.0 + mu));
}

double lemma_553(double theta) { return std::atan(std::sin(theta) / (2.0 - std::cos(theta))); }

double min_output_angle(double theta_star, double kappa_hat) { return std::min(kappa_hat, lemma_553(theta_star)); }

double max_output_angle(double kappa_hat) {
  return std::max(kPi - 2.0 * kappa_hat, kPi - 2.0 * std::asin((kSqrt3 - 1.0) / 2.0));
}

double midpoint_packing_exact(double mu) { return 1.0 / (2.0 * std::log(1.0 + 1.0 / (2.0 * (mu + 1.0)))); }
double midpoint_packing_5_6_1(double mu) { return 1.02 * (mu + 1.0); }
double circumcenter_packing_5_6_1(double mu) { return (2.0 * mu + 3.0) * (2.0 * mu + 3.0) / kPi; }

// ---- Chapter VII ----------------------------------------------------------------------------------
double h_alpha(double alpha) { return std::log(2.0 * std::cos(alpha)) / alpha; }

double j_alpha(double alpha, double psi) {
  const double h = h_alpha(alpha);
  return h * std::exp(-h * psi) / (std::sin(psi) + h * std::cos(psi));
}

double whirl_bound_18(double alpha) {
  const double h = h_alpha(alpha);
  return std::log(1.5) + h * kPi +
         std::sqrt(h * h + 1.0) * (std::log(h + 1.0 / h) - std::log(2.0 * std::sin(kLn3 / 8.0)));
}

double whirl_bound_19(double alpha) {
  const double h = h_alpha(alpha);
  return std::log(1.5) + h * kPi + std::sqrt(h * h + 1.0) * ((h * h + 1.0) / (2.0 * std::sin(kLn3 / 4.0)) - h);
}

double figure33(double alpha) {
  const double h = h_alpha(alpha);
  // g_α(−arctan(1/h)) = e^(h arctan(1/h)); at α = π/3, h = 0 and h arctan(1/h) → 0.
  const double expo = h > 0 ? h * std::atan(1.0 / h) : 0.0;
  return std::sqrt(h * h + 1.0) * std::tan(alpha) / 2.0 * std::exp(expo);
}

namespace {
double mitchell(double alpha) { return 21.5 / alpha + 11.9; }  // Mitchell's Theorem 11, α in radians
}

double zeta_m_5_8(double mu, double alpha) { return 1.02 * (mu + 1.0) * 6.0 * whirl_bound_18(alpha); }
double zeta_t_5_8(double mu, double alpha) { return (2.0 * mu + 3.0) * (2.0 * mu + 3.0) / kPi * mitchell(alpha); }
double zeta_prime_5_8(double mu, double theta_star, double alpha) {
  const double k = mu / std::sin(theta_star / 2.0) + 5.0;
  return 1.0 + 2.0 / kPi * k * k * mitchell(alpha);
}

std::optional<double> ruppert_ct(double alpha) {
  const double den = 1.0 - 2.0 * kSqrt2 * std::sin(alpha);
  if (!(den > 0)) return std::nullopt;
  return (1.0 + 2.0 * std::sin(alpha)) / den;
}
std::optional<double> ruppert_cs(double alpha) {
  const double den = 1.0 - 2.0 * kSqrt2 * std::sin(alpha);
  if (!(den > 0)) return std::nullopt;
  return (1.0 + kSqrt2) / den;
}
std::optional<double> zeta_prime_ruppert(double alpha) {
  auto cs = ruppert_cs(alpha);
  if (!cs || !(alpha > 0)) return std::nullopt;
  return 2.0 / kPi * (2.0 * *cs + 3.0) * (2.0 * *cs + 3.0) * mitchell(alpha);
}
std::optional<double> zeta_m_ruppert(double alpha) {
  auto cs = ruppert_cs(alpha);
  if (!cs || !(alpha > 0)) return std::nullopt;
  return 6.0 / (2.0 * std::log(1.0 + 1.0 / (2.0 * (*cs + 1.0)))) * whirl_bound_18(alpha);
}
std::optional<double> zeta_t_ruppert(double alpha) {
  auto ct = ruppert_ct(alpha);
  if (!ct || !(alpha > 0)) return std::nullopt;
  return (2.0 * *ct + 3.0) * (2.0 * *ct + 3.0) / kPi * mitchell(alpha);
}
std::optional<double> zeta_ruppert(double alpha) {
  auto m = zeta_m_ruppert(alpha);
  auto t = zeta_t_ruppert(alpha);
  if (!m || !t) return std::nullopt;
  return 1.0 + *m + *t;
}

// ---- Solved constants -------------------------------------------------------------------------
double solve_max_angle_crossover() {
  // π − 2κ decreases, (2/3)(π + arcsin(2 sin κ) − κ) increases on [1°, 30°] (Corollary 5.5.4).
  auto f = [](double k) {
    return (kPi - 2.0 * k) - 2.0 / 3.0 * (kPi + std::asin(std::min(1.0, 2.0 * std::sin(k))) - k);
  };
  return bisect(f, rad(1), rad(30)).value();
}

double solve_kappa_hat_max() {
  auto f = [](double k) { return std::pow(2.0 * std::sin(k), 3) - 1.0 / kSqrt2; };
  return bisect(f, 0.0, rad(30)).value();
}

std::optional<double> solve_adaptive_threshold(double kappa_hat) {
  // lemma_553 increases on [0, π/3] from 0 to π/6.
  return bisect([kappa_hat](double t) { return lemma_553(t) - kappa_hat; }, 0.0, kPi / 3.0);
}

double solve_whirl_tradeoff() {
  return bisect([](double a) { return whirl_bound_18(a) - whirl_bound_19(a); }, rad(30), rad(45)).value();
}

std::pair<double, double> solve_figure33_min() {
  // Scan (0, π/3] on 600 points, then golden section on the neighbouring cells of the best
  // (clipped to the domain, so a minimum at π/3 is found at π/3 within the tolerance).
  const double lo = rad(0.1), hi = kPi / 3.0;
  const int n = 600;
  int best = 0;
  double best_v = figure33(lo);
  for (int i = 1; i <= n; ++i) {
    const double a = lo + (hi - lo) * i / n;
    const double v = figure33(a);
    if (v < best_v) {
      best_v = v;
      best = i;
    }
  }
  const double step = (hi - lo) / n;
  const double a0 = std::max(lo, lo + step * (best - 1)), a1 = std::min(hi, lo + step * (best + 1));
  const double a = golden_min(figure33, a0, a1);
  // The endpoint itself may be lower than the interior point golden section returns.
  if (figure33(hi) <= figure33(a)) return {hi, figure33(hi)};
  return {a, figure33(a)};
}

std::pair<double, double> solve_j_pi2_max() {
  auto negf = [](double h) { return -h * std::exp(-kPi / 2.0 * h); };
  const double h = golden_min(negf, 0.0, 10.0);
  return {h, -negf(h)};
}

// ---- all_constants ----------------------------------------------------------------------------
namespace {

struct Builder {
  Builder() { out.reserve(256); }  // references returned by add() stay valid
  std::vector<Constant> out;
  Constant& add(std::string name, std::string symbol, std::optional<double> value, std::string unit,
                std::string section, std::string formula) {
    Constant c;
    c.name = std::move(name);
    c.symbol = std::move(symbol);
    if (value && !finite(*value)) value.reset();
    c.value = value;
    c.unit = std::move(unit);
    c.section = std::move(section);
    c.formula = std::move(formula);
    out.push_back(std::move(c));
    return out.back();
  }
  // An angle, given in radians, reported in degrees.
  Constant& angle(std::string name, std::string symbol, std::optional<double> value_rad, std::string section,
                  std::string formula) {
    std::optional<double> d;
    if (value_rad) d = deg(*value_rad);
    return add(std::move(name), std::move(symbol), d, "deg", std::move(section), std::move(formula));
  }
};

// Adds `why` to c's reasons (each once, "; "-separated) and marks it as not applying.
void add_reason(Constant& c, const std::string& why) {
  c.applies = false;
  if (c.why_not.find(why) != std::string::npos) return;
  c.why_not = c.why_not.empty() ? why : c.why_not + "; " + why;
}
// Marks c as not applying, for reason `why`, unless the hypothesis `ok` holds.
void require(Constant& c, bool ok, const std::string& why) {
  if (!ok) add_reason(c, why);
}
// A null value must say why: `why`, unless an earlier reason was already given.
void null_reason(Constant& c, const std::string& why) {
  if (!c.value && c.why_not.empty()) add_reason(c, why);
}

}  // namespace

std::vector<Constant> all_constants(const Params& p) {
  Builder b;
  // Assumption 2.2.1's reading (and engine/core/guarantees.h's): 0 < θ* ≤ π/3, a larger
  // smallest angle being read as π/3 ("asserting a larger lower bound does not give any
  // better results"). §7.4's non-acute condition uses the given θ*.
  const double theta_given = rad(p.theta_star_deg);
  const double t = std::min(theta_given, kPi / 3.0);
  const double k = rad(p.kappa_deg);
  const bool theta_positive = t > 0;
  const std::string theta_zero = "theta* = 0: sin theta* = 0 makes the constant infinite";

  // ----- §1.1, §2.4, Lemma 2.5.4 with ρ = 1 -----
  b.angle("kappa_max_ruppert", "arcsin(1/(2*sqrt 2))", kappa_max_generic(1.0), "Lemma 2.5.4 (rho = 1), section 1.1",
          "arcsin(1/(2 sqrt 2)): Ruppert's bound on kappa for theta* >= pi/3");
  b.angle("kappa_figure7", "arcsin(1/sqrt 73)", std::asin(1.0 / std::sqrt(73.0)), "Section 2.4 (Figure 7)",
          "arcsin(1/sqrt 73): the Delaunay Refinement Algorithm does not terminate on Figure 7's input for larger kappa");

  // ----- Theorem 3.2.7 (restricted cosines) with Lemma 2.5.4 and Corollary 2.5.7 -----
  {
    const int dmax = theta_positive ? std::min(7, static_cast<int>(std::floor(2.0 * kPi / t))) : 7;
    const int d = p.degree.value_or(dmax);
    const bool d_ok = d >= 1 && d <= dmax;
    const bool t_ok = t >= kPi / 4.0 - 1e-12 && t <= kPi / 3.0 + 1e-12;
    const std::string why_t = "Assumption 3.2.1(a) needs pi/4 <= theta* <= pi/3";
    const std::string why_d = "Assumption 3.2.1(b) needs 1 <= d <= min{7, floor(2 pi/theta*)} = " + std::to_string(dmax);
    std::optional<double> rho;
    if (d >= 1) rho = rho_cosines(t, d);
    const auto params = std::vector<std::pair<std::string, double>>{{"d", static_cast<double>(d)}};
    auto hyp = [&](Constant& c) {
      c.parameters = params;
      require(c, t_ok, why_t);
      require(c, d_ok, why_d);
      null_reason(c, "d < 1: rho = (2 cos theta*)^(d-1) is not defined by Assumption 3.2.1");
    };
    hyp(b.add("rho_cosines", "rho", rho, "", "Theorem 3.2.7 (Corollary 3.2.6)", "(2 cos theta*)^(d-1)"));
    std::optional<double> beta;
    if (rho) beta = 3.0 + 2.0 * *rho;
    hyp(b.add("beta_cosines", "beta", beta, "", "Theorem 3.2.7 (Corollary 3.2.6)", "3 + 2 rho"));
    std::optional<double> kmax;
    if (rho && *rho >= 1.0 / (2.0 * kSqrt2)) kmax = kappa_max_generic(*rho);
    hyp(b.angle("kappa_max_cosines", "arcsin(1/(2 rho sqrt 2))", kmax, "Theorem 3.2.7, Lemma 2.5.4",
                "arcsin(1/(2 rho sqrt 2))"));
    const std::string why_k = "kappa >= arcsin(1/(2 rho sqrt 2)): 1 - 2 rho sqrt 2 sin kappa <= 0 (Lemma 2.5.4)";
    std::optional<double> c2, c1, card, opt;
    if (rho) {
      c2 = c2_generic(*beta, *rho, k);
      c1 = c1_generic(*beta, *rho, k);
      card = cardinality_2_5_7(*beta, *rho, k);
      if (card && k > 0) opt = 1.0 + *card * (21.5 / k + 11.9);
    }
    auto hypk = [&](Constant& c) {
      if (rho) null_reason(c, why_k);
      hyp(c);
    };
    hypk(b.add("C2_cosines", "C_2", c2, "", "Lemma 2.5.4 with Theorem 3.2.7",
               "(1 + 2(beta + rho) sin kappa)/(1 - 2 rho sqrt 2 sin kappa)"));
    hypk(b.add("C1_cosines", "C_1", c1, "", "Lemma 2.5.4 with Theorem 3.2.7", "rho (1 + sqrt 2 C_2)"));
    hypk(b.add("cardinality_cosines", "2(2(beta+C_1)+3)^2/pi", card, "",
               "Corollary 2.5.7 (1) with Theorem 3.2.7", "|P' \\ P| <= 2(2(beta + C_1) + 3)^2/pi * integral of 1/lfs^2"));
    auto& o = b.add("optimality_cosines", "1 + 2(2(beta+C_1)+3)^2/pi (21.5/kappa + 11.9)", opt, "",
                    "Corollary 2.5.7 (2) with Theorem 3.2.7 (its proof, Mitchell's Theorem 11)",
                    "|P'| <= [1 + 2(2(beta + C_1) + 3)^2/pi (21.5/kappa + 11.9)] |P''|, kappa in radians");
    if (rho && card && !(k > 0)) add_reason(o, "kappa = 0: Mitchell's 21.5/kappa is infinite");
    hypk(o);
  }
  b.add("rho_cosines_max", "(2 cos(pi/4))^6", rho_cosines(kPi / 4.0, 7), "", "Theorem 3.2.7 (remark)",
        "largest rho under Assumption 3.2.1 (theta* = pi/4, d = 7)");
  b.angle("kappa_max_cosines_worst", "arcsin(1/(16 sqrt 2))", kappa_max_generic(8.0), "Theorem 3.2.7 (remark)",
          "arcsin(1/(2 rho sqrt 2)) at rho = 8");

  // ----- Theorem 3.3.8 (restricted lengths) -----
  {
    std::optional<double> rho, beta, kmax, c2, c1, card, opt;
    if (theta_positive) {
      rho = rho_lengths(t);
      beta = beta_lengths(t);
      kmax = kappa_max_generic(*rho);
      c2 = c2_generic(*beta, *rho, k);
      c1 = c1_generic(*beta, *rho, k);
      card = cardinality_2_5_7(*beta, *rho, k);
      if (card && k > 0) opt = 1.0 + *card * (21.5 / k + 11.9);
    }
    const std::string why_k = "kappa >= arcsin(sin(theta*/2)/sqrt 2): 1 - 2 rho sqrt 2 sin kappa <= 0 (Lemma 2.5.4)";
    auto hyp = [&](Constant& c) { null_reason(c, theta_positive ? why_k : theta_zero); };
    hyp(b.add("rho_lengths", "rho", rho, "", "Theorem 3.3.8 (Lemma 3.3.7)", "1/(2 sin(theta*/2))"));
    hyp(b.add("beta_lengths", "beta", beta, "", "Theorem 3.3.8 (Lemma 3.3.7)", "1 + rho (1 + 4/sin theta*)"));
    hyp(b.angle("kappa_max_lengths", "arcsin(1/(2 rho sqrt 2))", kmax, "Theorem 3.3.8, Lemma 2.5.4",
                "arcsin(1/(2 rho sqrt 2)) = arcsin(sin(theta*/2)/sqrt 2)"));
    hyp(b.add("C2_lengths", "C_2", c2, "", "Lemma 2.5.4 with Theorem 3.3.8",
              "(1 + 2(beta + rho) sin kappa)/(1 - 2 rho sqrt 2 sin kappa)"));
    hyp(b.add("C1_lengths", "C_1", c1, "", "Lemma 2.5.4 with Theorem 3.3.8", "rho (1 + sqrt 2 C_2)"));
    hyp(b.add("cardinality_lengths", "2(2(beta+C_1)+3)^2/pi", card, "", "Corollary 2.5.7 (1) with Theorem 3.3.8",
              "|P' \\ P| <= 2(2(beta + C_1) + 3)^2/pi * integral of 1/lfs^2"));
    auto& o = b.add("optimality_lengths", "1 + 2(2(beta+C_1)+3)^2/pi (21.5/kappa + 11.9)", opt, "",
                    "Corollary 2.5.7 (2) with Theorem 3.3.8 (its proof, Mitchell's Theorem 11)",
                    "|P'| <= [1 + 2(2(beta + C_1) + 3)^2/pi (21.5/kappa + 11.9)] |P''|, kappa in radians");
    if (card && !(k > 0)) add_reason(o, "kappa = 0: Mitchell's 21.5/kappa is infinite");
    hyp(o);
  }

  // ----- Chapter IV -----
  const double gamma_bra = p.gamma.value_or(5.0);                        // Algorithms 1, 2
  // Algorithms 3, 4: Claim 4.2.3's (3 + √13)/2 is false; (5 + √13)/2 corrected (constants.h).
  const double gamma_fsa = p.gamma.value_or(gamma_algorithms_3_4());
  b.add("gamma_bounded_reduction_algorithm", "gamma", 5.0, "", "Section 4.1 (Algorithms 1 and 2)",
        "Algorithms 1 and 2 are 5-Bounded Reduction Augmenters");
  b.add("gamma_feature_size_algorithm", "gamma", gamma_algorithms_3_4(), "",
        "Claim 4.2.3 corrected (Algorithms 3 and 4)",
        "(5 + sqrt 13)/2: the claim's third case, with its bound |x - a| v |x - b| <= 2|a - b|/(1 + sqrt 13) "
        "replaced by the true L - t min{l_a, l_b} (verify/hypotheses/constants.h)");
  {
    auto& c = b.add("gamma_claim_4_2_3", "gamma", gamma_claim_4_2_3(), "", "Claim 4.2.3 (as stated)",
                    "(3 + sqrt 13)/2: the gamma the thesis claims for Algorithms 3 and 4");
    require(c, false, "Claim 4.2.3 is false: Algorithm 4 reaches (5 + sqrt 13)/2 on the L-shape (its third case "
                      "bounds |x - a| v |x - b| by 2|a - b|/(1 + sqrt 13), which no point of (a, b) meets)");
  }
  {
    auto& c = b.add("sigma_bounded_reduction", "sigma", sigma_bounded_reduction(t, gamma_bra), "", "Theorem 4.1.2",
                    "sin theta*/(2 gamma - 1): lfs' >= sigma lfs");
    c.parameters = {{"gamma", gamma_bra}};
    require(c, gamma_bra >= 2, "Theorem 4.1.2 needs gamma >= 2");
    require(c, theta_positive, theta_zero);
    auto& f = b.add("sigma_feature_size", "sigma", sigma_feature_size(t, gamma_fsa), "", "Theorem 4.2.2",
                    "sin theta*/(2 gamma + 3): lfs' >= sigma lfs");
    f.parameters = {{"gamma", gamma_fsa}};
    require(f, gamma_fsa > 0, "Theorem 4.2.2 needs gamma > 0");
    require(f, theta_positive, theta_zero);
  }

  // ----- Chapter V -----
  const double khat_max = std::asin(std::pow(2.0, -7.0 / 6.0));
  const bool khat_ok = k <= khat_max + 1e-12;
  const std::string why_khat = "kappa-hat above arcsin 2^(-7/6) = 26.45 deg (Lemma 5.4.2, Theorem 5.4.4)";
  const std::string why_eta = "kappa-hat >= 30 deg: 1 - 2 sin kappa-hat <= 0, eta is infinite (Corollary 5.3.4)";
  auto adaptive = [&](Constant& c, bool needs_theta) {
    if (!c.value) {
      if (!eta(k)) null_reason(c, why_eta);
      if (needs_theta && !theta_positive) null_reason(c, theta_zero);
      null_reason(c, "undefined");
    }
    require(c, khat_ok, why_khat);
  };
  b.angle("kappa_hat_max", "arcsin 2^(-7/6)", khat_max, "Lemma 5.4.2, Theorem 5.4.4, section 1.3",
          "arcsin 2^(-7/6): the adaptive algorithm's bound on kappa-hat");
  b.angle("kappa_hat_max_solved", "(2 sin k)^3 = 1/sqrt 2", solve_kappa_hat_max(), "Lemma 5.3.2 (remark)",
          "the kappa-hat with (2 sin kappa-hat)^3 = 1/sqrt 2")
      .method = "bisection on [0, 30 deg], tolerance 1e-13 rad";
  b.add("eta_at_kappa_hat_max", "eta", eta(khat_max), "", "Section 5.4 (remark after Theorem 5.4.4)",
        "1 + sqrt 2/(1 - 2 sin arcsin 2^(-7/6)); the thesis: eta < 14");
  const auto eta_k = eta(k);
  adaptive(b.add("eta", "eta", eta_k, "", "Corollary 5.3.4, Lemma 5.4.2", "1 + sqrt 2/(1 - 2 sin kappa-hat)"), false);
  std::optional<double> mu;
  if (theta_positive) mu = mu_5_4_3(t, k);
  adaptive(b.add("mu", "mu", mu, "", "Lemma 5.4.3", "4 eta (1 + 1/sin theta*)"), true);
  {
    std::optional<double> enc, c;
    if (mu) {
      enc = 1.0 + *mu / (2.0 * std::sin(t / 2.0));
      c = c_5_4_4(k, *mu);
    }
    adaptive(b.add("midpoint_grading_encroached", "1 + mu/(2 sin(theta*/2))", enc, "", "Theorem 5.4.4",
                   "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q| for a midpoint encroached from an adjoining segment"),
             true);
    adaptive(b.add("C", "C", c, "", "Theorem 5.4.4 (also Theorems 6.1.5, 6.2.3)",
                   "max{1/(1 - 2 sin kappa-hat), 1 + 2 sin kappa-hat (1 + mu)} = 1 + 2 sin kappa-hat (1 + mu)"),
             true);
  }
  b.add("mu_lower_bound", "4(1 + sqrt 2)(1 + 2/sqrt 3)", 4.0 * (1.0 + kSqrt2) * (1.0 + 2.0 / kSqrt3), "",
        "Corollary 5.6.1 (proof)", "mu >= 4(1 + sqrt 2)(1 + 2/sqrt 3) > 20 for every admissible theta*, kappa-hat");
  // Lemma 5.5.3 and Corollary 5.5.4, Corollary 5.6.1's alpha.
  {
    auto& l = b.angle("lemma_553_angle", "arctan(sin theta*/(2 - cos theta*))", lemma_553(t), "Lemma 5.5.3",
                      "arctan(sin theta*/(2 - cos theta*)): angles at or opposite an input angle theta*");
    (void)l;
    auto& mn = b.angle("min_output_angle", "alpha", min_output_angle(t, k), "Lemma 5.5.3, Corollary 5.6.1",
                       "min{kappa-hat, arctan(sin theta*/(2 - cos theta*))}");
    require(mn, khat_ok, why_khat);
    auto& mx = b.angle("max_output_angle", "pi - 2 omega", max_output_angle(k), "Corollary 5.5.4",
                       "max{pi - 2 kappa-hat, pi - 2 arcsin((sqrt 3 - 1)/2)}");
    require(mx, khat_ok, why_khat);
    b.angle("max_angle_crossover", "arcsin((sqrt 3 - 1)/2)", std::asin((kSqrt3 - 1.0) / 2.0), "Corollary 5.5.4",
            "arcsin((sqrt 3 - 1)/2): where pi - 2 kappa and 2/3 (pi + arcsin(2 sin kappa) - kappa) cross");
    b.angle("max_angle_crossover_solved", "pi - 2k = 2/3 (pi + arcsin(2 sin k) - k)", solve_max_angle_crossover(),
            "Corollary 5.5.4 (proof)", "the kappa solving pi - 2 kappa = 2/3 (pi + arcsin(2 sin kappa) - kappa)")
        .method = "bisection on [1, 30] deg, tolerance 1e-13 rad";
    b.angle("max_output_angle_bound", "pi - 2 arcsin((sqrt 3 - 1)/2)", kPi - 2.0 * std::asin((kSqrt3 - 1.0) / 2.0),
            "Corollary 5.5.4, section 1.3", "no output angle above this for any kappa-hat <= arcsin 2^(-7/6)");
    auto& th = b.angle("theta_star_adaptive_unnecessary", "theta* : arctan(sin theta*/(2 - cos theta*)) = kappa-hat",
                       solve_adaptive_threshold(k), "Section 5.2, section 1.3",
                       "the theta* above which Lemma 5.5.3's bound is at least kappa-hat (the adaptive variant is "
                       "unnecessary)");
    th.method = "bisection on [0, 60] deg, tolerance 1e-13 rad";
    null_reason(th, "kappa-hat > 30 deg: arctan(sin theta/(2 - cos theta)) <= 30 deg for every theta <= pi/3");
    require(th, khat_ok, why_khat);
  }
  // Corollary 5.6.1 (7), (8).
  {
    std::optional<double> e7, e7x, e8;
    if (mu) {
      e7 = midpoint_packing_5_6_1(*mu);
      e7x = midpoint_packing_exact(*mu);
      e8 = circumcenter_packing_5_6_1(*mu);
    }
    adaptive(b.add("midpoint_cardinality", "1.02(mu + 1)", e7, "", "Corollary 5.6.1 (7)",
                   "|P_m| <= 1.02 (mu + 1) * integral over S of 1/lfs"),
             true);
    adaptive(b.add("midpoint_cardinality_exact", "1/(2 ln(1 + 1/(2(mu+1))))", e7x, "", "Corollary 5.6.1 (7), proof",
                   "the packing's factor, which the thesis bounds by 1.02 (mu + 1) using mu > 20"),
             true);
    adaptive(b.add("circumcenter_cardinality", "(2 mu + 3)^2/pi", e8, "", "Corollary 5.6.1 (8)",
                   "|P_t| <= (2 mu + 3)^2/pi * integral over Omega of 1/lfs^2"),
             true);
  }
  // Lemmas 5.7.1, 5.7.2, 6.1.4 and Claim 6.1.2.
  {
    std::optional<double> m571, m572;
    if (theta_positive) {
      m571 = mu_augmented(t, k, gamma_bra);
      m572 = mu_augmented(t, k, gamma_fsa);
    }
    auto& a = b.add("mu_bounded_reduction", "mu", m571, "", "Lemma 5.7.1", "(2 gamma + 1)(eta + 3 eta/sin theta*)");
    a.parameters = {{"gamma", gamma_bra}};
    adaptive(a, true);
    require(a, gamma_bra >= 2, "Lemma 5.7.1 needs a gamma-Bounded Reduction Augmenter, gamma >= 2");
    auto& f = b.add("mu_feature_size", "mu", m572, "", "Lemma 5.7.2", "(2 gamma + 1)(eta + 3 eta/sin theta*)");
    f.parameters = {{"gamma", gamma_fsa}};
    adaptive(f, true);
    require(f, gamma_fsa >= 3, "Lemma 5.7.2 needs gamma >= 3");
    auto& s = b.add("mu_adaptive_augmenter", "mu", m572, "", "Lemma 6.1.4", "(2 gamma + 1)(eta + 3 eta/sin theta*)");
    s.parameters = {{"gamma", gamma_fsa}};
    adaptive(s, true);
    require(s, gamma_fsa >= 3, "Lemma 6.1.4's proof (via Lemma 6.1.3) needs gamma >= 3");
    auto& o = b.add("offcenter_grading", "gamma", gamma_fsa, "", "Claim 6.1.2", "lfs(p) <= gamma r for an off-center point");
    o.parameters = {{"gamma", gamma_fsa}};
    require(o, gamma_fsa > 0, "Claim 6.1.2 needs a gamma-Feature Size Augmenter, gamma > 0");
    auto& fm = b.add("first_midpoint_grading", "2 gamma", 2.0 * gamma_fsa, "", "Claim 6.1.2",
                     "lfs(p) <= 2 gamma r for the midpoint that finishes an imaginary input segment");
    fm.parameters = {{"gamma", gamma_fsa}};
    require(fm, gamma_fsa > 0, "Claim 6.1.2 needs a gamma-Feature Size Augmenter, gamma > 0");
  }

  // ----- §5.8 (with Chapter VII) -----
  const double alpha = min_output_angle(t, k);
  const bool alpha_ok = alpha > 0 && alpha < kPi / 3.0;
  {
    std::optional<double> mu8;
    if (theta_positive) mu8 = mu_augmented(t, k, gamma_fsa);
    std::optional<double> zm, zt, z, zp;
    if (mu8 && alpha_ok) {
      zm = zeta_m_5_8(*mu8, alpha);
      zt = zeta_t_5_8(*mu8, alpha);
      z = 1.0 + *zm + *zt;
      zp = zeta_prime_5_8(*mu8, t, alpha);
    }
    const std::vector<std::pair<std::string, double>> params = {{"gamma", gamma_fsa}, {"alpha_deg", deg(alpha)}};
    auto z58 = [&](Constant& c) {
      c.parameters = params;
      if (!c.value && !alpha_ok) null_reason(c, "alpha = 0 (kappa-hat = 0): h_alpha and 21.5/alpha are infinite");
      adaptive(c, true);
      require(c, gamma_fsa >= 3, "Corollary 5.7.3 needs gamma >= 3");
    };
    z58(b.add("zeta", "zeta(theta*)", z, "", "Section 5.8 (Corollary 5.7.3)", "1 + zeta_m + zeta_t"));
    z58(b.add("zeta_m", "zeta_m(theta*)", zm, "", "Section 5.8, Corollary 7.2.3",
              "1.02 (mu + 1) 6 [ln 3/2 + h_alpha pi + sqrt(h_alpha^2 + 1)(ln(h_alpha + 1/h_alpha) - ln(2 sin(ln 3/8)))]"));
    z58(b.add("zeta_t", "zeta_t(theta*)", zt, "", "Section 5.8", "(2 mu + 3)^2/pi (21.5/alpha + 11.9)"));
    z58(b.add("zeta_prime", "zeta'(theta*)", zp, "", "Section 5.8",
              "1 + 2/pi (mu/sin(theta*/2) + 5)^2 (21.5/alpha + 11.9)"));
  }
  // ----- Chapter VII: the whirl at alpha (Params::alpha_deg, else §5.8's alpha) -----
  {
    // Chapter VII's functions are of α alone; --alpha reaches the whole of (0, π/3], which
    // min_output_angle (at most 30°) does not: Figure 33's curve runs to π/3.
    const double alpha7 = p.alpha_deg ? rad(*p.alpha_deg) : alpha;
    const bool alpha7_ok = alpha7 > 0 && alpha7 < kPi / 3.0;
    std::optional<double> h, spiral, jp, ja, b18, b19, f33;
    if (alpha7_ok) {
      h = h_alpha(alpha7);
      spiral = std::atan(1.0 / *h);
      jp = j_alpha(alpha7, kPi / 2.0);
      ja = j_alpha(alpha7, std::atan(*h));
      b18 = whirl_bound_18(alpha7);
      b19 = whirl_bound_19(alpha7);
    }
    if (alpha7 > 0 && alpha7 <= kPi / 3.0) f33 = figure33(alpha7);
    const std::string why_a = "alpha = 0 or alpha >= pi/3: h_alpha = ln(2 cos alpha)/alpha is not positive and finite";
    auto w = [&](Constant& c) {
      c.parameters = {{"alpha_deg", deg(alpha7)}};
      null_reason(c, why_a);
    };
    w(b.add("h_alpha", "h_alpha", h, "", "Definition 7.1.1", "ln(2 cos alpha)/alpha, alpha = min_output_angle"));
    std::optional<double> sp_deg;
    if (spiral) sp_deg = deg(*spiral);
    w(b.add("whirl_spiral_angle", "arctan(1/h_alpha)", sp_deg, "deg", "Section 7.1",
            "the alpha-whirl is two pieces of an equiangular spiral of this angle"));
    w(b.add("j_alpha_half_pi", "j_alpha(pi/2)", jp, "", "Section 7.1 (Table 1)", "h_alpha g_alpha(pi/2)"));
    w(b.add("j_alpha_arctan_h", "j_alpha(arctan h_alpha)", ja, "", "Section 7.1 (Table 1)",
            "g_alpha(arctan h_alpha) sqrt(h_alpha^2 + 1)/2"));
    w(b.add("half_edge_integral_18", "bound (18)", b18, "", "Theorem 7.2.2 (18)",
            "ln 3/2 + h pi + sqrt(h^2 + 1)[ln(h + 1/h) - ln(2 sin(ln 3/8))]"));
    w(b.add("half_edge_integral_19", "bound (19)", b19, "", "Theorem 7.2.2 (19)",
            "ln 3/2 + h pi + sqrt(h^2 + 1)[(h^2 + 1)/(2 sin(ln 3/4)) - h]"));
    w(b.add("figure33_value", "sqrt(h^2+1) tan(alpha)/2 g_alpha(-arctan(1/h))", f33, "", "Lemma 7.2.1 (Figure 33)",
            "Lemma 7.2.1's lower bound on k_psi at alpha; the thesis: least, sqrt 3/2, at alpha = pi/3"));
  }
  b.angle("whirl_tradeoff_alpha", "alpha : (18) = (19)", solve_whirl_tradeoff(), "Theorem 7.2.2",
          "the alpha at which bounds (18) and (19) agree")
      .method = "bisection on [30, 45] deg, tolerance 1e-13 rad";
  {
    const auto [a33, v33] = solve_figure33_min();
    b.add("figure33_min", "min sqrt(h^2+1) tan(alpha)/2 g_alpha(-arctan(1/h))", v33, "", "Lemma 7.2.1 (Figure 33)",
          "minimum over alpha in (0, pi/3]; the thesis: sqrt 3/2 at alpha = pi/3")
        .method = "600-point scan of [0.1, 60] deg, then golden section (tolerance 1e-10 rad)";
    b.angle("figure33_argmin", "argmin of Figure 33's function", a33, "Lemma 7.2.1 (Figure 33)",
            "where Figure 33's function is least on (0, pi/3]")
        .method = "as figure33_min";
    const auto [hj, vj] = solve_j_pi2_max();
    b.add("j_alpha_half_pi_max", "max_h h e^(-pi h/2)", vj, "", "Section 7.1", "2/(pi e) < 1/4, at h = 2/pi")
        .method = "golden section on h in [0, 10], tolerance 1e-10";
    (void)hj;
    b.add("j_alpha_arctan_h_max", "sup_h e^(-h arctan h) sqrt(h^2+1)/2", 0.5, "", "Section 7.1",
          "the supremum, at h = 0 (the function decreases on [0, inf))");
    b.add("h_alpha_at_pi_over_6", "h_(pi/6)", h_alpha(kPi / 6.0), "", "Corollary 7.2.3 (proof)",
          "h_alpha > 1 for alpha in (0, pi/6]");
    b.add("h_alpha_at_pi_over_10", "h_(pi/10)", h_alpha(kPi / 10.0), "", "Theorem 7.3.2 (proof)",
          "N >= 10 ensures h_alpha >= 2");
    b.add("spiral_mesh_N_bound", "10 pi/ln 2", 10.0 * kPi / std::log(2.0), "", "Theorem 7.3.2 (remark)",
          "N >= max{10 pi/(eps ln 2), pi/arccos(2^(-eps/2))} at eps = 1; the thesis: N > 46 for all eps < 1");
  }
  // ----- §7.4: Ruppert's algorithm at alpha = kappa -----
  {
    const std::string why_r = "kappa >= arcsin(1/(2 sqrt 2)) = 20.7 deg: 1 - 2 sqrt 2 sin alpha <= 0";
    const bool nonacute = theta_given >= kPi / 2.0 - 1e-12;
    auto r = [&](Constant& c) {
      c.parameters = {{"alpha_deg", p.kappa_deg}};
      if (!c.value && !(k > 0)) null_reason(c, "kappa = 0: 21.5/alpha is infinite");
      null_reason(c, why_r);
      require(c, nonacute, "section 7.4's constants are Ruppert's for non-acute input (theta* >= 90 deg)");
    };
    r(b.add("ruppert_C_T", "C_T", ruppert_ct(k), "", "Section 7.4", "(1 + 2 sin alpha)/(1 - 2 sqrt 2 sin alpha)"));
    r(b.add("ruppert_C_S", "C_S", ruppert_cs(k), "", "Section 7.4", "(1 + sqrt 2)/(1 - 2 sqrt 2 sin alpha)"));
    r(b.add("ruppert_zeta_prime", "zeta'(alpha)", zeta_prime_ruppert(k), "", "Section 7.4, section 1.1",
            "2/pi (2 C_S + 3)^2 (21.5/alpha + 11.9)"));
    r(b.add("ruppert_zeta_m", "zeta_m(alpha)", zeta_m_ruppert(k), "", "Section 7.4",
            "6/(2 ln(1 + 1/(2(C_S + 1)))) [bound (18)]"));
    r(b.add("ruppert_zeta_t", "zeta_t(alpha)", zeta_t_ruppert(k), "", "Section 7.4",
            "(2 C_T + 3)^2/pi (21.5/alpha + 11.9)"));
    r(b.add("ruppert_zeta", "zeta(alpha)", zeta_ruppert(k), "", "Section 7.4", "1 + zeta_m + zeta_t"));
  }
  return b.out;
}

const Constant& find(const std::vector<Constant>& cs, const std::string& name) {
  for (const auto& c : cs) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("no constant named " + name);
}

nlohmann::ordered_json to_json(const std::vector<Constant>& cs) {
  auto arr = nlohmann::ordered_json::array();
  for (const auto& c : cs) {
    nlohmann::ordered_json j;
    j["name"] = c.name;
    j["symbol"] = c.symbol;
    if (c.value && finite(*c.value)) {
      j["value"] = *c.value;
    } else {
      j["value"] = nullptr;
    }
    j["unit"] = c.unit;
    j["section"] = c.section;
    j["formula"] = c.formula;
    j["applies"] = c.applies && c.value.has_value();
    if (!c.applies || !c.value) j["why_not"] = c.why_not.empty() ? std::string("undefined") : c.why_not;
    if (!c.method.empty()) j["method"] = c.method;
    if (!c.parameters.empty()) {
      nlohmann::ordered_json ps = nlohmann::ordered_json::object();
      for (const auto& [k, v] : c.parameters) ps[k] = v;
      j["parameters"] = ps;
    }
    arr.push_back(std::move(j));
  }
  return arr;
}

}  // namespace drlab::verify::constants
