// The named hypotheses of the theorem checks (issue #21): each a predicate on what a check
// reads (CheckContext) that decides, exactly, whether the hypothesis holds, and when it does
// not says where, with a witness. verify/registry.cpp lists, per check, the hypotheses it
// rests on in the order they are decided; the driver (verify/verify.cpp) decides them before
// the check runs, so a check whose hypothesis fails ends `n/a` (or `measured`, for the
// hypotheses a check still measures without) through one helper, not_applicable() below,
// and never reads as a pass.
//
// A hypothesis is about one of three things, and its name says which:
//   the mesh        "mesh: ..."        the basic checks of Assumption 2.2.2 (verify/mesh/)
//   the run         "engine", "kappa", "kappa-hat", "event log", "augmented"   what made the
//                                      mesh (run.json, or the flags that override it)
//   the input       "Assumption 2.2.1", "Assumption 3.2.1", "Assumption 3.3.3",
//                   "Assumption 5.4.1", "theta*"   decided on the input by verify/hypotheses/
//                                      assumptions.h, with the thesis's witnesses
// A hypothesis that is a claim about the run (this mesh was made by engine adaptive) reads as
// a requirement ("requires: a run of the Adaptive Delaunay Refinement Algorithm"), not as a
// statement about the mesh.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/hypotheses/assumptions.h"
#include "verify/verify.h"

namespace drlab::verify {

struct EventLog;     // verify/events/event_log.h
struct EventReplay;  // verify/events/event_replay.h

// What a hypothesis may read: the input and its classification, the mesh and the basic checks'
// results, the options (the run's engine and angle), and for per-event checks the log and its
// replay (null for output checks).
struct CheckContext {
  const Pslg& input;
  const TriMesh& mesh;
  const Report& basic;
  const Options& options;
  const InputAssumptions& assumptions;
  const EventLog* log = nullptr;
  const EventReplay* replay = nullptr;
};

// A hypothesis decided: holds, or fails `where` with `witness`. `details` are values the check
// reports either way (the engine, κ̂, θ*), merged into its details.
struct Decision {
  bool holds = true;
  std::string requires_;  // when it fails: the requirement as reported, if more precise than the hypothesis's
  std::string where;
  Json witness;
  Json details = Json::object();
};

struct Hypothesis {
  std::string name;       // "engine", "Assumption 5.4.1", "mesh: conforming Delaunay", ...
  std::string requires_;  // one line: what must hold (the report's hypothesis_not_met)
  std::function<Decision(const CheckContext&)> decide;
  // When it fails the check still measures its quantity, without a verdict (`measured`), as
  // where only the input's shape is outside the theorem (Lemma 5.4.3 on Figure 22's fan).
  bool measure_when_unmet = false;
};

// A check as its registry row hands it over (verify/registry.h's run_check): the row's name and
// claim, and the details its report starts from -- details.theorem the row's thesis reference,
// plus what the row's hypotheses decided (the engine, kappa-hat). The checks receive it instead of
// restating their name, claim and n/a preamble (one row, one place: issue #21).
struct Check {
  std::string name, what;
  Json details;
  // The first of the row's measure-when-unmet hypotheses that failed (Assumption 5.4.1 on
  // Figure 22's fan): the check then measures its quantity without a verdict, `measured`.
  std::optional<Unmet> measured_only;
  // An empty result under the row's name and claim, for the check to fill.
  [[nodiscard]] CheckResult result() const;
};

// The one n/a helper: `r` becomes `n/a` because `h` failed as `d` says (passed vacuously for
// readers of drlab.verify/2: details.applicable = false, details.hypothesis_not_met).
// `summary_why`, when given, replaces the requirement in the one-line summary.
void set_not_applicable(CheckResult& r, Json details, const Unmet& unmet, const std::string& summary_why = {});
void set_not_applicable(CheckResult& r, Json details, const std::string& requires_, const std::string& summary_why = {});
CheckResult not_applicable(std::string name, std::string what, Json details, const Unmet& unmet);
// The same without a witness: the requirement is the hypothesis (an option not given, a value
// out of the theorem's range); `hypothesis` names it as the registry does.
CheckResult not_applicable(std::string name, std::string what, Json details, const std::string& requires_,
                           const std::string& hypothesis = {});
// The same under `check`'s row, with its details.
CheckResult not_applicable(const Check& check, const Unmet& unmet);
CheckResult not_applicable(const Check& check, const std::string& requires_, const std::string& hypothesis = {});
// A check that measured its quantity (in `details`) without a verdict, because `requires_` (a
// hypothesis, or a constant the thesis does not state) is missing.
CheckResult measured(std::string name, std::string what, Json details, const std::string& requires_);
CheckResult measured(const Check& check, const std::string& requires_);
// ... because check.measured_only failed (gate() found it), with its where and witness.
CheckResult measured(const Check& check);
// Undecided because whether `hypothesis` holds is within the rounding of the enclosures that
// decide it (a constant's limit: verify/hypotheses/constants_enclosed.h): no verdict either way.
CheckResult undecided_hypothesis(const Check& check, const std::string& hypothesis);
// `r` measured its quantity without a verdict because `unmet` (a hypothesis, or a constant the
// thesis does not state) is missing; details.applicable = false as for n/a.
void set_measured(CheckResult& r, const Unmet& unmet);
// A check that reached a verdict (holds, FAILS, undecided) on a quantity whose hypothesis `unmet`
// turned out to fail (a measure-when-unmet one): measured instead, the verdict it would have had
// kept as details.verdict_if_applicable (and removed from details.verdict), the summary prefixed
// with why. n/a and measured results are left as they are.
void demote_to_measured(CheckResult& r, const Unmet& unmet);
// The Unmet of a failed hypothesis.
Unmet unmet_of(const Hypothesis& h, const Decision& d);

// The hypothesis whose requirement is `requires_`, when it names one of the input's
// assumptions (the classification's first failing part is then the witness): the Unmet of an
// ad-hoc requirement, with the witness where the classification has one.
Unmet unmet_requirement(const std::string& requires_, const nlohmann::json* assumptions = nullptr,
                        const std::string& hypothesis = {});

namespace hypotheses {

// ---- the mesh (the basic checks, verify/mesh/) ----------------------------------------------
// The basic checks named passed: "a conforming Delaunay triangulation of the domain (the NAME
// check failed)", witness the failed check's.
Hypothesis mesh_conforming(std::initializer_list<const char*> checks = {"complex", "delaunay", "conformality",
                                                                         "holes"});
// complex and holes: the mesh covers exactly the domain.
Hypothesis mesh_covers_domain();
// Every chain vertex of every input segment lies exactly on it (the conformality check's
// chain_vertices_off_segment is 0, an exact count). The conformality check itself accepts a
// split point a rounding away from its segment (segment_tol, segment_ulps: the engine meant it
// there), and so does the complex check's area part; a theorem about the algorithm's output is
// not, on such a mesh: it conforms to a nearby input, not to this one. So the rows that rest on
// mesh_conforming() take this one after it, measuring: on a mesh with rounded split points they
// report their quantity without a verdict, `measured`, naming how many vertices are off.
Hypothesis mesh_chains_exact();

// ---- the run ------------------------------------------------------------------------------
// The whole event log replayed and every claim of it true (the event-replay check).
Hypothesis replay_true();
// The run's engine is one of `engines` (run.json's engine, or --engine); `report` puts the
// engine in the check's details.
Hypothesis engine_in(std::vector<std::string> engines, std::string requires_, bool report = false);
// The run's κ (--kappa or run.json) / κ̂ (--kappa-hat or run.json) is known (κ̂ reported in details).
Hypothesis kappa_known(std::string requires_);
Hypothesis kappa_hat_known(std::string requires_);
// κ̂ <= arcsin 2^(-7/6) (about 26.45°), with the value reported in details.
Hypothesis kappa_hat_at_most_limit(std::string requires_);
// The angle below which the run's quality test splits -- κ for ruppert and ruppert-shells, κ̂
// for the adaptive engines -- is known, and (below_30) under 30°, 2 sin κ̂ < 1: the hypotheses
// of the circumcenter sequences of Lemma 5.3.3 / Corollary 5.3.4. quality_angle_deg is it.
std::optional<double> quality_angle_deg(const Options& o);
Hypothesis quality_angle_known(std::string requires_);
Hypothesis quality_angle_below_30(std::string requires_);
// The log has no operation of `kind` (augment, presplit, segment-offcenter): the algorithm's
// input is the input itself; or (`present`) has at least one.
Hypothesis log_without(const char* kind, std::string requires_);
Hypothesis log_with(const char* kind, std::string requires_);
// The augmented PSLG (--augmented / run.json's augmented.poly) is given, or is not.
Hypothesis augmented_given(std::string requires_);
Hypothesis augmented_absent(std::string requires_);

// ---- the input (verify/hypotheses/assumptions.h, decided exactly) ----------------------------
// One of the thesis's input assumptions ("Assumption 5.4.1"); witness the first failing part.
Hypothesis input_assumption(std::string assumption, bool measure_when_unmet = false);
// The input has an angle between segments (θ* defined; its value in details.theta_star_deg).
Hypothesis theta_star_defined(std::string requires_ = "an input angle (theta*)");
// θ* >= 90°.
Hypothesis non_acute_input();

}  // namespace hypotheses

}  // namespace drlab::verify
