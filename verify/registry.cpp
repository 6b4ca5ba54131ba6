#include "verify/registry.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "verify/events/event_checks.h"
#include "verify/events/support.h"
#include "verify/theorems/ch7_support.h"
#include "verify/theorems/output_checks.h"

namespace drlab::verify {

const char* to_string(CheckKind k) {
  switch (k) {
    case CheckKind::Mesh: return "mesh";
    case CheckKind::Output: return "output";
    case CheckKind::Replay: return "replay";
    case CheckKind::Event: return "event";
  }
  return "?";
}

namespace {

namespace H = hypotheses;

// A hypothesis the check decides itself (its predicate needs the check's own computation).
Hypothesis in_check(std::string name, std::string requires_, bool measure_when_unmet = false) {
  return Hypothesis{std::move(name), std::move(requires_), nullptr, measure_when_unmet};
}

// Chapter III's lemmas are about midpoint splitting of the input's own segments: an engine that
// splits at midpoints (ruppert, or adaptive, which differs only in its quality test) and a log
// with no augmenter, presplit or off-center split.
std::vector<Hypothesis> midpoint_splitting() {
  Hypothesis only{"event log", "every split a midpoint split of an input segment", [](const CheckContext& c) {
                    Decision d;
                    if (c.log == nullptr) return d;
                    for (const LoggedEvent& e : c.log->events) {
                      if (e.kind == LoggedKind::Augment || e.kind == LoggedKind::Presplit ||
                          e.kind == LoggedKind::SegmentOffCenter) {
                        d.holds = false;
                        d.requires_ = std::string("every split a midpoint split of an input segment (the log has a ") +
                                      to_string(e.kind) +
                                      " split: the claim is then about the augmented input's segments)";
                        d.where = std::string("a ") + to_string(e.kind) + " split at step " + std::to_string(e.step) +
                                  " (line " + std::to_string(e.line) + ")";
                        d.witness = Json{{"step", e.step}, {"line", e.line}, {"kind", to_string(e.kind)}};
                        return d;
                      }
                    }
                    return d;
                  }};
  return {H::engine_in({"ruppert", "adaptive"}, "midpoint splitting (engine ruppert or adaptive)", true),
          std::move(only)};
}

// A hypothesis decided by `where_not`: "" when it holds, else where (or why) it fails.
Hypothesis decided_by(std::string name, std::string requires_, std::function<std::string(const CheckContext&)> where_not) {
  Hypothesis h{std::move(name), std::move(requires_), nullptr};
  h.decide = [where_not = std::move(where_not), req = h.requires_](const CheckContext& c) {
    Decision d;
    d.where = where_not(c);
    d.holds = d.where.empty();
    // "maximal (an open boundary)" is the requirement as reported, and says where as "an open
    // boundary".
    const std::size_t open = d.where.find(" (");
    if (d.where.rfind(req, 0) == 0 && open != std::string::npos && d.where.back() == ')') {
      d.requires_ = d.where;
      d.where = d.where.substr(open + 2, d.where.size() - open - 3);
    }
    return d;
  };
  return h;
}

// Chapter VII's hypotheses on T (verify/theorems/ch7_support.h decides them).
Hypothesis ch7_triangulation() {
  return decided_by("mesh: triangulation", "T is a triangulation",
                    [](const CheckContext& c) { return chapter7::triangulation_not_met(c.basic, c.mesh); });
}
// A degenerate triangle (minimum angle 0, e.g. a run stopped at the precision floor) makes
// (2 cos α)^(∠/α) infinite: Chapter VII's bounds say nothing.
Hypothesis ch7_alpha_positive() {
  return decided_by("mesh: alpha > 0", "a minimum angle alpha > 0", [](const CheckContext& c) {
    return minimum_angle(c.mesh) > 0 ? std::string()
                                     : std::string("a minimum angle alpha > 0 (the mesh has a degenerate triangle)");
  });
}
Hypothesis ch7_maximal() {
  return decided_by("mesh: maximal", "maximal", [](const CheckContext& c) {
    const MeshTopology topo(c.mesh);
    return chapter7::maximality_not_met(c.mesh, topo);
  });
}
Hypothesis ch7_spiral() {
  return decided_by("mesh: spiral", "the spiral mesh",
                    [](const CheckContext& c) { return chapter7::recognise_spiral(c.mesh).not_met; });
}
Hypothesis ch7_spiral_n_at_least_10() {
  return decided_by("mesh: n >= 10", "n >= 10 (the proof's N >= 10, so that h_alpha >= 2)", [](const CheckContext& c) {
    const std::size_t n = chapter7::recognise_spiral(c.mesh).n;
    return n >= 10 ? std::string() : "the spiral mesh on n = " + std::to_string(n);
  });
}

// Definition 5.3.1's circumcenter sequences (Lemma 5.3.3, Corollary 5.3.4): empty circumcircles,
// and the angle below which the run's quality test splits known and under 30 degrees.
std::vector<Hypothesis> circumcenter_sequences() {
  return {H::engine_in({"ruppert", "ruppert-shells", "adaptive", "adaptive-shells"},
                       "a Delaunay refinement engine with empty circumcircles (ruppert, ruppert-shells, adaptive, "
                       "adaptive-shells)",
                       true),
          H::quality_angle_known("the run's kappa or kappa-hat (run.json, --kappa or --kappa-hat)"),
          H::quality_angle_below_30("kappa-hat < 30 degrees (2 sin kappa-hat < 1)")};
}

// A hypothesis whose failure leaves the check measuring its quantity without a verdict.
Hypothesis measuring(Hypothesis h) {
  h.measure_when_unmet = true;
  return h;
}

// Definition 7.3.1's spiral mesh itself, not a rounding of it. q_1 - p is q_0 - p turned by
// alpha = pi/n and divided by 2 cos alpha: (dx - tan(alpha) dy, tan(alpha) dx + dy)/2 for
// q_0 - p = (dx, dy), rational for rational (dx, dy) != 0 only if tan(pi/n) is; and tan(pi/n),
// in (0, 1) for n >= 5, is irrational (Niven: the only rational values of tan at rational
// multiples of pi are 0 and +-1). So no mesh with double coordinates is the spiral mesh on
// n >= 10: this hypothesis is decided exactly, by that argument, and never holds -- ch7_spiral
// recognises the rounding within 1e-9, which classifies the input and decides no claim. The
// check then measures its certified integrals against the bounds, with no verdict.
Hypothesis ch7_spiral_points() {
  return measuring(decided_by(
      "mesh: the spiral's points", "the vertices are Definition 7.3.1's points themselves", [](const CheckContext& c) {
        const std::size_t n = chapter7::recognise_spiral(c.mesh).n;
        return "the spiral mesh on n = " + std::to_string(n) +
               ": q_1 - p is (q_0 - p) turned by pi/n over 2 cos(pi/n), rational only if tan(pi/n) is, and "
               "tan(pi/n) is irrational for n >= 5 (Niven); double coordinates are the points rounded (within 1e-9)";
      }));
}

// Chapters V and VI state the same angle bounds -- no angle below alpha = min{kappa-hat,
// arctan(sin theta* / (2 - cos theta*))}, none above max{pi - 2 kappa-hat, pi - 2 arcsin((sqrt 3 -
// 1)/2)} -- in four corollaries, one per algorithm, each on its own input assumption (issue 22,
// requirement 4: a check decides only for the algorithm the thesis states it for):
//   Corollary 5.6.1  the Adaptive Delaunay Refinement Algorithm        (engine adaptive)        Assumption 5.4.1
//   Corollary 5.7.3  the same fed by a Chapter IV augmenter            (adaptive, --augment)    Assumption 2.2.1
//   Corollary 6.1.6  with the adaptive gamma-Feature Size Augmenter    (adaptive-shells, §6.1)  Assumption 2.2.1
//   Corollary 6.2.4  the analyzable variant                            (miller, §6.2)           Assumption 5.4.1
struct AdaptiveCorollary {
  const char* corollary;
  const char* assumption;
};
std::optional<AdaptiveCorollary> adaptive_corollary(const Options& o) {
  const std::string& a = o.augmenter;
  const bool augmented = o.augmented != nullptr;
  const bool chapter4 = augmented && (a == "bra" || a == "bra-all" || a == "fsa" || a == "fsa-all");
  if (o.engine == "adaptive" && !augmented) return AdaptiveCorollary{"Corollary 5.6.1", "Assumption 5.4.1"};
  if (o.engine == "adaptive" && chapter4) return AdaptiveCorollary{"Corollary 5.7.3", "Assumption 2.2.1"};
  if (o.engine == "adaptive-shells" && !augmented) return AdaptiveCorollary{"Corollary 6.1.6", "Assumption 2.2.1"};
  if (o.engine == "miller" && !augmented) return AdaptiveCorollary{"Corollary 6.2.4", "Assumption 5.4.1"};
  return std::nullopt;
}
std::vector<Hypothesis> adaptive_angle_corollaries() {
  Hypothesis which{"engine",
                   "a run of the Adaptive Delaunay Refinement Algorithm (engine adaptive: Corollary 5.6.1; with a "
                   "Chapter IV augmenter: 5.7.3), adaptive-shells (Corollary 6.1.6) or miller (Corollary 6.2.4)",
                   [](const CheckContext& c) {
                     Decision d;
                     d.details["engine"] = c.options.engine.empty() ? Json(nullptr) : Json(c.options.engine);
                     if (const auto k = adaptive_corollary(c.options)) {
                       d.details["corollary"] = k->corollary;
                       return d;
                     }
                     d.holds = false;
                     d.where = c.options.engine.empty() ? "the engine is not known (no run.json, no --engine)"
                               : c.options.augmented != nullptr
                                   ? "engine " + c.options.engine + " on an augmented input (augmenter '" +
                                         c.options.augmenter + "')"
                                   : "the mesh was made by engine " + c.options.engine;
                     return d;
                   }};
  Hypothesis input{"input assumption",
                   "the corollary's input assumption (Assumption 5.4.1 for Corollaries 5.6.1 and 6.2.4, Assumption "
                   "2.2.1 for 5.7.3 and 6.1.6)",
                   [](const CheckContext& c) {
                     const auto k = adaptive_corollary(c.options);
                     if (!k) return Decision{};  // not reached: `which` failed first
                     Decision d = H::input_assumption(k->assumption).decide(c);
                     if (!d.holds) d.requires_ = std::string(k->assumption) + " (" + k->corollary + ")";
                     return d;
                   }};
  return {std::move(which), std::move(input)};
}

std::vector<Hypothesis> join(std::vector<Hypothesis> a, std::vector<Hypothesis> b) {
  for (auto& h : b) a.push_back(std::move(h));
  return a;
}

const char* const kKappaHatOfAdaptiveRun = "a run of an adaptive engine at a known kappa-hat (run.json or --kappa-hat)";

std::vector<CheckRow> build() {
  std::vector<CheckRow> rows;
  const auto mesh = [&](const char* name, const char* ref, const char* what, const char* quantity, const char* file) {
    CheckRow r;
    r.name = name;
    r.reference = ref;
    r.what = what;
    r.kind = CheckKind::Mesh;
    r.quantity = quantity;
    r.file = file;
    rows.push_back(std::move(r));
  };
  const auto output = [&](const char* name, const char* ref, const char* what, std::vector<Hypothesis> hyps,
                          const char* quantity, const char* constant, const char* file,
                          CheckResult (*run)(const TheoremInput&, Check&), bool integrals = false) {
    CheckRow r;
    r.name = name;
    r.reference = ref;
    r.what = what;
    r.kind = CheckKind::Output;
    r.hypotheses = std::move(hyps);
    r.quantity = quantity;
    r.constant = constant;
    r.file = file;
    r.run_output = run;
    r.reads_integrals = integrals;
    rows.push_back(std::move(r));
  };
  const auto event = [&](const char* name, const char* ref, const char* what, std::vector<Hypothesis> hyps,
                         const char* quantity, const char* constant, const char* file,
                         CheckResult (*run)(const EventCheckInput&, Check&)) {
    CheckRow r;
    r.name = name;
    r.reference = ref;
    r.what = what;
    r.kind = CheckKind::Event;
    r.hypotheses = join({H::replay_true()}, std::move(hyps));
    r.quantity = quantity;
    r.constant = constant;
    r.file = file;
    r.run_event = run;
    rows.push_back(std::move(r));
  };

  // ---- the mesh: Assumption 2.2.2 (verify/mesh/) ------------------------------------------------
  mesh("complex", "Assumption 2.2.2 (a)",
       "the triangles form a simplicial complex covering exactly the domain (orientation, edges, fans, T-junctions, "
       "domain sides, exact area)",
       "defects, counted by kind", "verify/mesh/check_complex.cpp");
  mesh("delaunay", "Assumption 2.2.2 (b), Section 2.1",
       "every edge locally Delaunay (constrained mode: every edge off the input segments) and, in conforming mode, "
       "every subsegment's diametral disc empty (open or closed, --disc)",
       "edges that are not locally Delaunay; vertices in diametral discs", "verify/mesh/check_delaunay.cpp");
  mesh("conformality", "Assumption 2.2.2 (c)",
       "every input segment is a chain of mesh edges (its subsegments), and every declared output segment a mesh edge",
       "segments without a chain; chain vertices off their segment", "verify/mesh/check_conformality.cpp");
  mesh("angles", "Assumption 2.2.2 (d)",
       "the smallest and largest angle of the domain's triangles, certified against --min-angle / --max-angle",
       "angles below / above the bounds (MPFR brackets)", "verify/mesh/check_angles.cpp");
  mesh("holes", "Section 2.2 (the domain)",
       "no hole seed in a closed triangle, and the mesh's boundary edges are subsegments",
       "hole seeds covered; boundary edges off the input", "verify/mesh/check_holes.cpp");

  // ---- output theorems (verify/theorems/) -------------------------------------------------------
  output("lemma-2.5.6", "Lemma 2.5.6",
         "every output vertex p has another within sqrt(2) d1(p) (Lemma 2.5.6; d1 of Definition 2.5.5)",
         {in_check("mesh: conforming mode", "empty diametral circles of the subsegments"),
          in_check("mesh: conformality", "every input segment is a union of output subsegments"),
          measuring(H::mesh_chains_exact()),
          in_check("mesh: delaunay", "every subsegment has an empty diametral circle")},
         "|p - q| / d1(p), q the nearest other vertex", "sqrt 2", "verify/theorems/lemma_2_5_6.cpp", &lemma_2_5_6);
  output("lemma-5.5.3", "Lemma 5.5.3",
         "every angle at most kappa-hat lies opposite two midpoints on adjoining segments meeting at theta < 60 "
         "degrees and is at least arctan(sin theta / (2 - cos theta)) (Lemma 5.5.3)",
         {H::kappa_hat_known(kKappaHatOfAdaptiveRun), H::mesh_conforming({"complex", "delaunay", "conformality"}), measuring(H::mesh_chains_exact())},
         "every angle <= kappa-hat: case (b), and its angle against arctan(sin theta / (2 - cos theta))",
         "kappa-hat; arctan(sin theta / (2 - cos theta))", "verify/theorems/lemma_5_5_3.cpp", &lemma_5_5_3);
  output("corollary-5.5.4", "Corollary 5.5.4",
         "no angle above max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)} degrees (Corollary 5.5.4)",
         {H::kappa_hat_known(kKappaHatOfAdaptiveRun), H::mesh_conforming(), measuring(H::mesh_chains_exact())}, "the largest angle",
         "max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)} (137.06 deg at kappa-hat <= 21.47)",
         "verify/theorems/corollary_5_5_4.cpp", &corollary_5_5_4);
  output("corollary-5.6.1-angles", "Corollary 5.6.1 (and 5.7.3, 6.1.6, 6.2.4: the same bounds)",
         "every angle in [alpha, max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)}], alpha = "
         "min{kappa-hat, arctan(sin theta* / (2 - cos theta*))} (Corollary 5.6.1)",
         join(join({H::kappa_hat_known(kKappaHatOfAdaptiveRun)}, adaptive_angle_corollaries()),
              {H::mesh_conforming(), measuring(H::mesh_chains_exact()), H::theta_star_defined(),
               H::kappa_hat_at_most_limit("kappa-hat <= arcsin 2^(-7/6) (about 26.45 degrees)")}),
         "the smallest and the largest angle", "alpha; max{180 - 2 kappa-hat, 137.06}",
         "verify/theorems/corollary_5_6_1_angles.cpp", &corollary_5_6_1_angles);
  output("corollary-2.5.7", "Corollary 2.5.7 (1)",
         "|P' \\ P| <= 2(2(beta + C1) + 3)^2 / pi * integral over the domain of lfs^-2 (Corollary 2.5.7 (1))",
         {H::kappa_known("a run of the Delaunay Refinement Algorithm at a known kappa (run.json or --kappa)"),
          // The corollary is stated for the Delaunay Refinement Algorithm of section 2.3 on the input
          // itself; on the other engines (ruppert-shells, section 4.1) and augmented inputs the
          // count is measured against its constant without a verdict.
          measuring(H::engine_in({"ruppert"}, "a run of the Delaunay Refinement Algorithm (section 2.3: engine ruppert)",
                                 true)),
          measuring(H::augmented_absent("the input itself, not augmented")), H::mesh_conforming(), measuring(H::mesh_chains_exact()),
          in_check("Assumption 3.2.1 or 3.3.3", "Assumption 3.2.1 or 3.3.3")},
         "|P' \\ P| against the certified integral of lfs^-2", "2(2(beta + C1) + 3)^2 / pi",
         "verify/theorems/corollary_2_5_7.cpp", &corollary_2_5_7, true);
  output("corollary-5.6.1-counts", "Corollary 5.6.1 (7), (8)",
         "|P_m| <= 1.02(mu+1) * integral over S of 1/lfs (7) and |P_t| <= (2mu+3)^2/pi * integral over "
         "the domain of lfs^-2 (8) (Corollary 5.6.1)",
         {H::kappa_hat_known(kKappaHatOfAdaptiveRun),
          // (7) and (8) are Corollary 5.6.1's, with Lemma 5.4.3's mu: the Adaptive Delaunay
          // Refinement Algorithm on the input itself. Corollaries 5.7.3, 6.1.6 and 6.2.4 (augmented,
          // adaptive-shells, miller) state only O(alpha^-3) |P''|: there the counts are measured
          // against (7), (8) without a verdict.
          measuring(H::engine_in({"adaptive"}, "a run of the Adaptive Delaunay Refinement Algorithm (engine adaptive)",
                                 true)),
          measuring(H::augmented_absent("the input itself, not augmented (Corollary 5.7.3 covers augmented inputs)")),
          H::mesh_conforming(), measuring(H::mesh_chains_exact()), H::theta_star_defined(), H::input_assumption("Assumption 5.4.1"),
          H::kappa_hat_at_most_limit("kappa-hat <= arcsin 2^(-7/6) (about 26.45 degrees)")},
         "|P_m| and |P_t| against the certified integrals", "1.02(mu + 1); (2 mu + 3)^2 / pi",
         "verify/theorems/corollary_5_6_1_counts.cpp", &corollary_5_6_1_counts, true);
  output("mitchell-11", "Mitchell [31] Theorem 11",
         "|P'| (21.5 / alpha + 11.9) >= integral over the domain of lfs^-2, alpha the mesh's smallest angle "
         "in radians (Mitchell's Theorem 11, quoted in Corollary 2.5.7's proof)",
         {H::mesh_conforming(), measuring(H::mesh_chains_exact()), in_check("mesh: a triangle", "a mesh with at least one triangle")},
         "the certified integral of lfs^-2 over |P'|", "21.5 / alpha + 11.9", "verify/theorems/mitchell_11.cpp",
         &mitchell_11, true);
  output("corollary-5.7.3-optimality", "Corollary 5.7.3 (section 5.8)",
         "|P'| <= zeta(theta*) |P''| for every mesh P'' conforming to the input with no angle below alpha "
         "(Corollary 5.7.3, section 5.8's zeta = 1 + zeta_m + zeta_t), certified with lower bounds on |P''|",
         {H::engine_in({"adaptive"}, "a run of the Adaptive Delaunay Refinement Algorithm (engine adaptive; run.json or "
                                     "--engine)"),
          H::kappa_hat_known("a known kappa-hat (run.json or --kappa-hat)"),
          Hypothesis{"augmented", "the input fed to a gamma-Bounded Reduction or gamma-Feature Size Augmenter first "
                                  "(run.json's augmented.poly, or --augmented and --augmenter)",
                     [](const CheckContext& c) {
                       Decision d;
                       const std::string& a = c.options.augmenter;
                       if (c.options.augmented != nullptr &&
                           (a == "bra" || a == "bra-all" || a == "fsa" || a == "fsa-all"))
                         return d;
                       d.holds = false;
                       d.where = c.options.augmented == nullptr ? "no augmented PSLG (run.json names none)"
                                                                : "the augmenter is not known (--augmenter)";
                       return d;
                     }},
          H::kappa_hat_at_most_limit("kappa-hat <= arcsin 2^(-7/6) (about 26.45 degrees)"), H::mesh_conforming(), measuring(H::mesh_chains_exact()),
          in_check("Assumption 2.2.1", "Assumption 2.2.1", true),
          in_check("Assumption 5.4.1", "Assumption 5.4.1 of the augmented input", true)},
         "|P'| over the certified lower bounds on |P''|", "zeta(theta*) = 1 + zeta_m + zeta_t (section 5.8)",
         "verify/theorems/corollary_5_7_3_optimality.cpp", &corollary_5_7_3_optimality, true);
  output("section-7.4-optimality", "Section 7.4",
         "|P'| <= zeta(alpha) |P''| for every mesh P'' conforming to the input with no angle below alpha = "
         "kappa (section 7.4's zeta for Ruppert's algorithm on non-acute input), certified with lower "
         "bounds on |P''|",
         {H::engine_in({"ruppert"}, "a run of Ruppert's algorithm (engine ruppert; run.json or --engine)"),
          H::kappa_known("a known kappa (run.json or --kappa)"), H::augmented_absent("the input itself, not augmented"),
          H::mesh_conforming(), measuring(H::mesh_chains_exact()), in_check("theta*", "non-acute input (theta* >= 90 degrees)"),
          in_check("kappa", "0 < kappa < arcsin(1/(2 sqrt 2)) (about 20.7 degrees)")},
         "|P'| over the certified lower bounds on |P''|", "zeta(alpha) = 1 + zeta_m + zeta_t (section 7.4)",
         "verify/theorems/section_7_4_optimality.cpp", &section_7_4_optimality, true);
  output("lemma-7.0.5", "Lemma 7.0.5",
         "edges e, f at a common endpoint have |e|/|f| <= (2 cos alpha)^(angle ef / alpha), alpha the minimum "
         "angle (Lemma 7.0.5, Mitchell)",
         {ch7_triangulation(), ch7_alpha_positive()},
         "|ln(|e|/|f|)| / (h_alpha angle ef) over edge pairs at a vertex", "1 (h_alpha = ln(2 cos alpha)/alpha)",
         "verify/theorems/lemma_7_0_5.cpp", &lemma_7_0_5);
  output("theorem-7.2.2", "Theorem 7.2.2",
         "every half-edge (p, m), m the midpoint of edge pq, has int_p^m 1/lfs_T <= min{(18), (19)} at the "
         "minimum angle alpha (Theorem 7.2.2)",
         {ch7_triangulation(), ch7_maximal(), ch7_alpha_positive()},
         "int_p^m 1/lfs_T per half-edge (certified enclosure)", "min{(18), (19)} at alpha",
         "verify/theorems/theorem_7_2_2.cpp", &theorem_7_2_2);
  output("theorem-7.3.2", "Theorem 7.3.2",
         "on the spiral mesh on n, every spoke (p, q_i), i <= n/2, has int 1/lfs_T >= (1 - eps_n) ln 2 (1/alpha) "
         "ln(1/alpha), alpha = pi/n, and >= (h_alpha - 5) ln(1/alpha) (the proof's (23), n >= 10) (Theorem 7.3.2)",
         {ch7_triangulation(), ch7_spiral(), ch7_spiral_n_at_least_10(), ch7_spiral_points()},
         "int_p^{q_i} 1/lfs_T per spoke (certified enclosure)", "(1 - eps_n) ln 2 (1/alpha) ln(1/alpha); (23)",
         "verify/theorems/theorem_7_3_2.cpp", &theorem_7_3_2);
  output("theorem-4.1.2", "Theorem 4.1.2",
         "lfs'(x) >= sin(theta*) / (2 gamma - 1) lfs(x) for the gamma of Definition 4.1.1 (Theorem 4.1.2)",
         {in_check("augmented", "the augmented PSLG (P', S') is given"),
          in_check("augmented: an augmentation", "(P', S') an augmentation of the input"),
          in_check("augmented: points exact", "every augmenting point exactly on its input segment", true)},
         "lfs'(x) / lfs(x) over sample points", "sin(theta*) / (2 gamma - 1); the augmenter's claimed gamma",
         "verify/theorems/theorem_4_1_2.cpp", &theorem_4_1_2);
  output("theorem-4.2.2", "Theorem 4.2.2",
         "lfs'(x) >= sin(theta*) / (2 gamma + 3) lfs(x) for the gamma of Definition 4.2.1 (Theorem 4.2.2)",
         {in_check("augmented", "the augmented PSLG (P', S') is given"),
          in_check("augmented: an augmentation", "(P', S') an augmentation of the input"),
          in_check("augmented: points exact", "every augmenting point exactly on its input segment", true)},
         "lfs'(x) / lfs(x) over sample points", "sin(theta*) / (2 gamma + 3); the augmenter's claimed gamma",
         "verify/theorems/theorem_4_2_2.cpp", &theorem_4_2_2);

  // ---- the event log (verify/events/) -----------------------------------------------------------
  {
    CheckRow r;
    r.name = "event-replay";
    r.reference = "the event log (drlab mesh --events)";
    r.what = "every claim of the event log, recomputed with the verifier's own exact structures: each event "
             "re-derived (circumcenters of triangles present then, failing the run's quality test; splits of "
             "encroached subsegments; true reasons), and nothing omitted after the last event";
    r.kind = CheckKind::Replay;
    r.quantity = "claims of the log that are false";
    r.file = "verify/events/event_replay.cpp";
    rows.push_back(std::move(r));
  }
  event("claim-2.3.1", "Claim 2.3.1",
        "every circumcenter attempt (committed or rejected) made while no current segment is encroached by a "
        "committed point, of a triangle with committed corners and the Delaunay Property with respect to "
        "committed points, lies in the domain (each of these decided by the replay at that step)",
        {H::mesh_covers_domain(), measuring(H::mesh_chains_exact())}, "circumcenter attempts outside the domain while nothing was encroached", "",
        "verify/events/claim_2_3_1.cpp", &per_event::claim_2_3_1);
  event("claim-3.3.4", "Claim 3.3.4",
        "under midpoint splitting every current segment (a, b) on input segment (x, y) has "
        "|x - y|/|a - b| = 2^k, k >= 0, and |x - a|/|a - b| a nonnegative integer",
        midpoint_splitting(), "new pieces whose length or position is not as claimed", "",
        "verify/events/claim_3_3_4.cpp", &per_event::claim_3_3_4);
  event("lemma-3.2.5", "Lemma 3.2.5",
        "along every encroachment sequence radial about an input point x: distinct consecutive "
        "segments (l <= k), |x - p_0| prod 1/(2 cos theta_i) <= |p_j - p_{j-1}| < r_j = |x - p_j|, and "
        "the bounds (c) on lfs(p_j) and (d) on |p_{l-1} - p_0|",
        join(midpoint_splitting(), {H::input_assumption("Assumption 3.2.1")}),
        "left side / right side of (b)-(d) per sequence", "1 (the sequence's own constants)",
        "verify/events/lemma_3_2_5.cpp", &per_event::lemma_3_2_5);
  event("lemma-3.3.6", "Lemma 3.3.6",
        "a midpoint p provoked by a committed midpoint q on an adjoining input segment (angle theta) "
        "has r_q <= r_p and |p - q| >= 2 r_q sin(theta/2)",
        join(midpoint_splitting(), {H::input_assumption("Assumption 3.3.3")}),
        "r_q / r_p; 2 r_q sin(theta/2) / |p - q|", "1", "verify/events/lemma_3_3_6.cpp", &per_event::lemma_3_3_6);
  event("lemma-5.3.3", "Lemma 5.3.3",
        "along every circumcenter sequence: r_{i-1} < 2 r_i sin kappa-hat, and |b_{l-1} - b_i|, "
        "|b_{l-1} - a_i| < r_{l-1} / (1 - 2 sin kappa-hat)",
        circumcenter_sequences(),
        "r_{i-1} / (2 r_i sin kappa-hat); |b_{l-1} - b_i| (1 - 2 sin kappa-hat) / r_{l-1}", "1",
        "verify/events/lemma_5_3_3.cpp", &per_event::lemma_5_3_3);
  event("corollary-5.3.4", "Corollary 5.3.4",
        "a midpoint p (radius r_p) of a segment split because a circumcenter b_{l-1} yielded: along "
        "b_{l-1}'s maximal circumcenter sequence r_i < (2 sin kappa-hat)^(l-1-i) sqrt2 r_p, |p - b_i|, "
        "|p - a_i| <= eta r_p",
        circumcenter_sequences(),
        "r_{l-1} / (sqrt2 r_p); r_i / ((2 sin kappa-hat)^(l-1-i) sqrt2 r_p); |p - b_i| / r_p", "1; 1; eta",
        "verify/events/corollary_5_3_4.cpp", &per_event::corollary_5_3_4);
  event("lemma-2.5.4", "Lemma 2.5.4",
        "lfs(p) <= (beta + C1)|p - q|, (1 + sqrt2 C2)|p - q| or C2 |p - q| for each committed or "
        "attempted point p and its nearest predecessor q, by case",
        {H::engine_in({"ruppert"},
                      "a run of the Delaunay Refinement Algorithm with midpoint splitting (engine ruppert: "
                      "Chapter III proves the Encroachment Sequence Bound Hypothesis for it)",
                      true),
         H::kappa_known("the run's kappa (run.json or --kappa)"), in_check("theta*", "an input angle (theta*)"),
         in_check("Assumption 3.2.1 or 3.3.3",
                  "Assumption 3.2.1 or 3.3.3 with kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence "
                  "Bound Hypothesis through Theorem 3.2.7 or 3.3.8)")},
        "lfs(p) / |p - q| by case", "beta + C1; 1 + sqrt2 C2; C2", "verify/events/lemma_2_5_4.cpp",
        &per_event::lemma_2_5_4);
  const auto chapter5 = [](std::vector<Hypothesis> lead, bool measure_541) {
    return join(std::move(lead),
                {H::kappa_hat_known("the run's kappa-hat (run.json or --kappa-hat)"), H::theta_star_defined(),
                 H::kappa_hat_at_most_limit("kappa-hat <= arcsin 2^(-7/6)"),
                 H::input_assumption("Assumption 5.4.1", measure_541)});
  };
  const Hypothesis no_augmenter = H::log_without(
      "augment", "no augmenter (the log has augment operations: Lemmas 5.7.1 and 5.7.2 are about such runs)");
  const Hypothesis adaptive = H::engine_in(
      {"adaptive"},
      "a run of the Adaptive Delaunay Refinement Algorithm (engine adaptive: midpoint splitting, (QUALITY') of Section "
      "5.1)",
      true);
  const auto augmented_lemma = [&] {
    return std::vector<Hypothesis>{
        adaptive,
        H::kappa_hat_known("the run's kappa-hat (run.json or --kappa-hat)"),
        H::theta_star_defined(),
        H::kappa_hat_at_most_limit("kappa-hat <= arcsin 2^(-7/6)"),
        in_check("augmented", "an augmented input"),
        in_check("augmented: an augmentation", "an augmentation of the input"),
        in_check("Assumption 5.4.1", "Assumption 5.4.1 of the augmented input", true),
        in_check("augmented: points exact", "every augmenting point exactly on its input segment", true)};
  };
  event("lemma-5.7.1", "Lemma 5.7.1",
        "lfs(p) <= mu r for every committed midpoint after a gamma-Bounded Reduction Augmenter, "
        "mu = (2 gamma + 1)(eta + 3 eta/sin theta*)",
        augmented_lemma(), "lfs(p) / r at every committed midpoint (lfs the original input's)",
        "mu = (2 gamma + 1)(eta + 3 eta/sin theta*), gamma = max{2, the augmentation's}",
        "verify/events/lemma_5_7_1.cpp", &per_event::lemma_5_7_1);
  event("lemma-5.7.2", "Lemma 5.7.2",
        "lfs(p) <= mu r for every committed midpoint after a gamma-Feature Size Augmenter (gamma >= "
        "3), mu = (2 gamma + 1)(eta + 3 eta/sin theta*)",
        augmented_lemma(), "lfs(p) / r at every committed midpoint (lfs the original input's)",
        "mu = (2 gamma + 1)(eta + 3 eta/sin theta*), gamma = max{3, the augmentation's}",
        "verify/events/lemma_5_7_2.cpp", &per_event::lemma_5_7_2);
  event("claim-6.1.2", "Claim 6.1.2",
        "lfs(p) <= gamma r for every committed off-center point p of radius r (the shorter piece)",
        {H::engine_in({"adaptive-shells", "ruppert-shells"},
                      "off-center splits (engine adaptive-shells, Section 6.1, or ruppert-shells)", true),
         in_check("gamma", "a stated gamma (Section 6.1 assumes the off-center splits form a gamma-Feature Size "
                           "Augmenter, and states none)",
                  true)},
        "lfs(p) / r at every committed off-center point (the gamma the run implies)", "none stated",
        "verify/events/claim_6_1_2.cpp", &per_event::claim_6_1_2);
  const auto section_6_1 = [&](bool measure) {
    return std::vector<Hypothesis>{
        H::engine_in({"adaptive-shells"},
                     "a run of the adaptive algorithm with off-center splits (engine adaptive-shells, Section 6.1)",
                     true),
        H::log_without("augment", "no preprocessing augmenter (Section 6.1 augments as it goes)"),
        H::kappa_hat_known("the run's kappa-hat (run.json or --kappa-hat)"),
        H::theta_star_defined(),
        H::kappa_hat_at_most_limit("kappa-hat <= arcsin 2^(-7/6)"),
        in_check("Assumption 6.1.1", "Assumption 6.1.1", measure)};
  };
  event("lemma-6.1.4", "Lemma 6.1.4",
        "lfs(p) <= mu r for every committed midpoint or off-center point p of radius r (adaptive-shells), "
        "mu = (2 gamma + 1)(eta + 3 eta/sin theta*)",
        section_6_1(true), "lfs(p) / r at every committed midpoint and off-center point",
        "mu = (2 gamma + 1)(eta + 3 eta/sin theta*), gamma the final imaginary input's",
        "verify/events/lemma_6_1_4.cpp", &per_event::lemma_6_1_4);
  event("theorem-6.1.5", "Theorem 6.1.5",
        "lfs(p) <= mu |p - q| (off-center p; midpoint p and q not an adjoining provoking point), "
        "(1 + mu/(2 sin(theta*/2)))|p - q| (midpoint p provoked by an adjoining midpoint or off-center q), "
        "C r (circumcenters) for every previously committed q (adaptive-shells)",
        section_6_1(false), "lfs(p) / |p - q| and lfs(p) / r by case", "mu; 1 + mu/(2 sin(theta*/2)); mu; C",
        "verify/events/theorem_6_1_5.cpp", &per_event::theorem_6_1_5);
  event("lemma-5.4.3", "Lemma 5.4.3", "lfs(p) <= mu r for every committed midpoint p of a subsegment of radius r",
        chapter5({adaptive, no_augmenter}, true), "lfs(p) / r at every committed midpoint",
        "mu = 4 eta (1 + 1/sin theta*)", "verify/events/lemma_5_4_3.cpp", &per_event::lemma_5_4_3);
  event("theorem-5.4.4", "Theorem 5.4.4",
        "lfs(p) <= (1 + mu/(2 sin(theta*/2)))|p - q|, mu |p - q| or C r for each committed or attempted "
        "point p and every previously committed q, by case",
        chapter5({adaptive, no_augmenter}, false), "lfs(p) / |p - q| and lfs(p) / r by case",
        "1 + mu/(2 sin(theta*/2)); mu; C", "verify/events/theorem_5_4_4.cpp", &per_event::theorem_5_4_4);
  event("theorem-6.2.3", "Theorem 6.2.3",
        "lfs(p) <= (1 + mu/(2 sin(theta*/2)))|p - q|, mu |p - q| or C r for each committed or attempted "
        "point p and every previously committed q visible to p, by case (miller, midpoint splitting)",
        chapter5({H::engine_in({"miller"},
                               "a run of the runtime-analyzable algorithm (engine miller: (CONFORMALITY') and "
                               "(QUALITY') of Section 6.2)",
                               true),
                  H::log_without("segment-offcenter",
                                 "midpoint splitting (the log has off-center points: drlab mesh --engine miller "
                                 "--miller-split midpoint, on an input under Assumption 5.4.1)"),
                  no_augmenter},
                 true),
        "lfs(p) / |p - q| (q visible) and lfs(p) / r by case", "1 + mu/(2 sin(theta*/2)); mu; C",
        "verify/events/theorem_6_2_3.cpp", &per_event::theorem_6_2_3);
  return rows;
}

}  // namespace

const std::vector<CheckRow>& check_registry() {
  static const std::vector<CheckRow> rows = build();
  return rows;
}

const CheckRow* find_check(std::string_view name) {
  for (const CheckRow& r : check_registry()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

namespace {
std::vector<const CheckRow*> of_kind(CheckKind k) {
  std::vector<const CheckRow*> out;
  for (const CheckRow& r : check_registry()) {
    if (r.kind == k) out.push_back(&r);
  }
  return out;
}
}  // namespace

const std::vector<const CheckRow*>& output_checks() {
  static const std::vector<const CheckRow*> v = of_kind(CheckKind::Output);
  return v;
}
const std::vector<const CheckRow*>& per_event_checks() {
  static const std::vector<const CheckRow*> v = of_kind(CheckKind::Event);
  return v;
}

std::optional<CheckResult> gate(const CheckRow& row, const CheckContext& ctx, Check& check) {
  for (const Hypothesis& h : row.hypotheses) {
    if (!h.decide) continue;  // decided by the check itself
    Decision d = h.decide(ctx);
    for (const auto& [k, v] : d.details.items()) check.details[k] = v;
    if (d.holds) continue;
    if (!h.measure_when_unmet) return not_applicable(check, unmet_of(h, d));
    if (!check.measured_only) check.measured_only = unmet_of(h, d);
  }
  return std::nullopt;
}

// A row's measure-when-unmet hypothesis that failed (check.measured_only) leaves no verdict,
// whatever the check itself decided: here, in one place, so that no check can forget it (the
// count checks and theorem-7.3.2 already end measured and pass through; n/a stays n/a).
namespace {
CheckResult measured_if_unmet(CheckResult r, const Check& check) {
  if (check.measured_only) demote_to_measured(r, *check.measured_only);
  return r;
}
}  // namespace

Check check_of(const CheckRow& row) {
  Check c;
  c.name = row.name;
  c.what = row.what;
  c.details = Json{{"theorem", row.reference}};
  return c;
}

CheckResult run_check(const CheckRow& row, const TheoremInput& in) {
  if (row.run_output == nullptr) throw std::logic_error("check " + row.name + " is not an output check");
  // The shared classification when the caller prepared one (verify_mesh does), else this
  // check's own (tests that run a check alone).
  std::optional<InputAssumptions> own;
  const InputAssumptions* a = in.assumptions;
  if (a == nullptr) a = &own.emplace(in.input);
  const CheckContext ctx{in.input, in.mesh, in.basic, in.options, *a};
  Check check = check_of(row);
  if (auto na = gate(row, ctx, check)) return *na;
  return measured_if_unmet(row.run_output(in, check), check);
}

CheckResult run_check(const CheckRow& row, const EventCheckInput& in) {
  if (row.run_event == nullptr) throw std::logic_error("check " + row.name + " is not a per-event check");
  const CheckContext ctx{in.input, in.mesh, in.basic, in.options, in.assumptions, &in.log, &in.replay};
  Check check = check_of(row);
  if (auto na = gate(row, ctx, check)) return *na;
  return measured_if_unmet(row.run_event(in, check), check);
}

// ---- the table --------------------------------------------------------------------------------

namespace {

std::string hypotheses_line(const CheckRow& r, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < r.hypotheses.size(); ++i) {
    const Hypothesis& h = r.hypotheses[i];
    if (i) s += sep;
    s += h.name + ": " + h.requires_;
    if (!h.decide) s += " [decided in the check]";
    if (h.measure_when_unmet) s += " [else measured]";
  }
  return s;
}

std::string md(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

}  // namespace

std::string checks_text() {
  std::ostringstream o;
  for (const CheckRow& r : check_registry()) {
    o << r.name << "  (" << to_string(r.kind) << "; " << r.reference << "; " << r.file << ")\n";
    o << "  claim:      " << r.what << "\n";
    if (!r.hypotheses.empty()) {
      o << "  hypotheses:\n";
      for (const Hypothesis& h : r.hypotheses) {
        o << "    - " << h.name << ": " << h.requires_;
        if (!h.decide) o << " [decided in the check]";
        if (h.measure_when_unmet) o << " [else measured]";
        o << "\n";
      }
    }
    o << "  quantity:   " << r.quantity << "\n";
    if (!r.constant.empty()) o << "  constant:   " << r.constant << "\n";
  }
  return o.str();
}

std::string checks_markdown() {
  std::ostringstream o;
  o << "| check | kind | thesis | claim | hypotheses (in the order decided) | quantity | constant | file |\n";
  o << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const CheckRow& r : check_registry()) {
    o << "| `" << r.name << "` | " << to_string(r.kind) << " | " << md(r.reference) << " | " << md(r.what) << " | "
      << (r.hypotheses.empty() ? "—" : md(hypotheses_line(r, "; "))) << " | " << md(r.quantity) << " | "
      << (r.constant.empty() ? "—" : md(r.constant)) << " | `" << r.file << "` |\n";
  }
  return o.str();
}

Json checks_json() {
  Json rows = Json::array();
  for (const CheckRow& r : check_registry()) {
    Json hs = Json::array();
    for (const Hypothesis& h : r.hypotheses) {
      hs.push_back(Json{{"name", h.name},
                        {"requires", h.requires_},
                        {"decided_by", h.decide ? "the driver, before the check" : "the check"},
                        {"when_unmet", h.measure_when_unmet ? "measured" : "n/a"}});
    }
    rows.push_back(Json{{"name", r.name},
                        {"kind", to_string(r.kind)},
                        {"thesis", r.reference},
                        {"claim", r.what},
                        {"hypotheses", hs},
                        {"quantity", r.quantity},
                        {"constant", r.constant.empty() ? Json(nullptr) : Json(r.constant)},
                        {"file", r.file}});
  }
  return Json{{"schema", "drlab.checks/1"}, {"checks", rows}};
}

}  // namespace drlab::verify
