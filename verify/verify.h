// drlab's exact verifier: a second opinion on a mesh, independent of the engine.
//
// It sees the input PSLG and the output mesh only as engine/core values (or the files of
// io.h), never the engine's kernel or triangulation, and decides every geometric question
// in exact rational arithmetic (GMP) on the coordinates exactly as written; angle bounds
// are certified with MPFR brackets (verify/mesh/angle_bound.h). A check never passes something
// it could not decide.
//
// Checks (thesis Assumption 2.2.2; section 2.1 for Delaunay):
//   complex       (a) the triangles form a simplicial complex covering exactly the domain
//   delaunay      (b) locally Delaunay edges; empty closed diametral discs of subsegments
//                     (conforming mode) or only non-segment edges (constrained mode)
//   conformality  (c) every input segment is a chain of mesh edges (its subsegments), and
//                     every output segment the mesh declares (mesh.poly) is a mesh edge
//   angles        (d) smallest / largest angle, certified against optional bounds
//   holes             no hole seed in a closed triangle; mesh boundary = subsegments
//
// Why complex + holes + conformality certify that the mesh is a triangulation of the
// domain: for a generic point x let deg(x) be the number of triangles containing it.
// With all triangles counter-clockwise, deg(x) is the winding number of the mesh's
// boundary chain around x (interior edges cancel when shared by two oppositely oriented
// triangles). Every boundary edge is a subsegment (holes), so deg is constant on each face
// of the input PSLG; it is >= 1 on every domain face because each subsegment has a
// triangle on the side facing the domain (complex, "domain sides"), and the area of the
// triangles equals the area of the domain (complex, "area"): so deg = 1 on the domain and
// 0 elsewhere. No overlap, no gap; the fan windings and T-junction tests then locate any
// defect vertex by vertex.
//
// Numbering: ids in witnesses are as in the files (0- or 1-based, from first_index).
#pragma once

#include <nlohmann/json.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::verify {

// Insertion-ordered, so a report reads top-down: schema, context, verdict, setup, then each check
// as name, what, status, summary, worst, witness, details.
using Json = nlohmann::ordered_json;

// Which diametral disc a vertex must stay out of in conforming mode: the open disc (the
// thesis's "inside the diametral circumball", §2.3; a vertex exactly on the circle is allowed,
// a cocircular tie) or the closed one (Triangle's and CGAL's). The engines' --disc.
enum class Disc { Open, Closed };

struct EventLog;  // verify/events/event_log.h

struct Options {
  // Constrained mode: only edges not on input segments must be locally Delaunay, and
  // subsegments' diametral discs are not tested (a constrained Delaunay triangulation).
  bool constrained = false;
  Disc disc = Disc::Open;
  // Largest allowed distance of a chain vertex from its input segment, relative to the
  // segment's length (0, with segment_ulps = 0, demands that every Steiner point lies exactly
  // on its segment).
  // The area of the mesh may then differ from the domain's by at most
  // segment_tol * sum over input segments of |s|^2 (each segment's chain deviates from it
  // by at most segment_tol * |s| over a length |s|).
  double segment_tol = 1e-12;
  // ... or, whichever is larger, this many units in the last place of the chain vertex's
  // largest coordinate (ulp(x) = 2^(e - 52) for 2^e <= |x| < 2^(e+1)): the correctly rounded
  // image of a point of the segment lies within √2/2 ulp of it, so 1 accepts every such
  // split point however short its segment, and nothing farther. The area tolerance grows
  // accordingly (segment_ulps * U * sum over input segments of |dx| + |dy|, U the ulp of the
  // mesh's largest coordinate).
  double segment_ulps = 1;
  std::optional<double> min_angle_deg;  // in [0, 180]
  std::optional<double> max_angle_deg;  // in [0, 180]
  // Theorem checks to run after the basic ones (verify/theorems/theorems.h: names of its table, or
  // "output" for all); each adds a CheckResult.
  std::vector<std::string> theorems;
  // κ̂ of the adaptive run whose output this is (degrees, in (0, 60]): Lemma 5.5.3's check
  // applies only to such an output and is reported not applicable without it.
  std::optional<double> kappa_hat_deg;
  // κ of a run of the Delaunay Refinement Algorithm (Ruppert's, §2.3; degrees): Corollary
  // 2.5.7's count check applies only to such an output and is reported not applicable without.
  std::optional<double> kappa_deg;
  // Tightest relative gap, and seconds, of the certified integrals the count checks read
  // (verify/lfs/integrals.h). A check starts at a gap of 8 (upper <= 9 x lower) and tightens (x1/4)
  // only while its claim is undecided: the bounds are so loose that a coarse interval decides.
  double integral_gap = 0.02;
  double integral_seconds = 120;  // per check that integrates (the count checks, theorem-7.2.2)
  // A count check refines the area integral only until its verdict is decided, so the ratio
  // it reports (count / bound, integral / left side) is the bound at that moment; true refines
  // to integral_gap whatever the verdict, for the tightest ratio the gap gives.
  bool integral_to_gap = false;
  // Threads for the basic checks (two at most: verify/verify.cpp's stages) and the theorem checks
  // (verify/theorems/theorems.h run_theorem_checks); 0: the hardware's. The report is the same
  // for every value, only the wall clock differs.
  unsigned threads = 0;
  // Chapter IV (verify/theorems/augmentation.h): the augmented PSLG (P', S') of the input that the
  // mesh was made from (drlab verify --augmented AUG.poly; not owned, must outlive the call).
  // Theorems 4.1.2 / 4.2.2 apply only with it (they are about it, not about the mesh).
  const Pslg* augmented = nullptr;
  // The augmenter that made it ("" unknown; bra, bra-all, fsa, fsa-all as drlab mesh
  // --augment): its claimed γ (5; (5 + √13)/2, Claim 4.2.3 corrected: verify/hypotheses/constants.h)
  // is then checked as well.
  std::string augmenter;
  // Issue #12: the run's event log (verify/events/event_log.h; drlab verify --events; not owned, must
  // outlive the call). With it the check "event-replay" replays the log (verify/events/event_replay.h),
  // and the per-event checks of `theorems` (verify/events/event_checks.h: "events", "all" or their
  // names) run on the replay.
  const EventLog* events = nullptr;
  // The registry name of the engine that made the mesh and the log (drlab verify --engine, or
  // the run.json beside the log): the per-event checks' hypotheses name the algorithm.
  std::string engine;
  // Issue #22 req 1: what the replay needs to re-derive each circumcenter's quality test and the
  // run's final state (run.json's parameters and status; drlab verify reads them from the
  // run.json beside the log). The size bounds (--max-area, --max-edge; 0: none) make a triangle
  // bad without a small angle; chew_h is Chew's h (engine chew: bad when R > h). run_status is
  // run.json's "status" ("" unknown): the final-state part is decided only for "ok".
  double max_area = 0;
  double max_edge = 0;
  double chew_h = 0;
  std::string run_status;
  // The per-event checks decide only on a log every part of event-replay re-derived (the
  // "event log" hypothesis, verify/hypotheses/hypotheses.cpp). Off, they ask only for its
  // consistency parts (ids, nearest points, subsegments, radii, encroachers, ...): for unit tests
  // of one inequality on a hand-made log whose circumcenters no run would attempt -- a true
  // theorem cannot fail on a true log, so a test that it can fail needs a log the replay refutes.
  // The CLI never turns it off; the reports say when it is off (details.replay_gate).
  bool rederived_parts_gate_checks = true;
  // Where the run's values came from (drlab verify: "run.json path" or the flag), reported as
  // setup.sources; empty when the caller gave the options directly.
  nlohmann::json sources = nlohmann::json::object();
};

// How a check ends (issue #21): exactly one of these, printed first in the text report and
// as `verdict` in the JSON. `holds` and `FAILS` only where every hypothesis was decided
// exactly; a check that did not run is never a pass.
enum class Verdict : std::uint8_t {
  Holds,          // every hypothesis holds, exactly, and so does the claim
  Fails,          // every hypothesis holds, exactly, and the claim does not (exit status 1)
  NotApplicable,  // a hypothesis fails: `unmet` names it, where, with its witness
  Measured,       // computed, no verdict: `unmet` says why (a hypothesis or a constant missing)
  Undecided,      // an exact decision exceeded its budget (cells, precision, seconds)
};
// "holds", "FAILS", "n/a", "measured", "undecided".
const char* to_string(Verdict v);

// The hypothesis that keeps a check from a verdict (n/a or measured): its name as the registry
// lists it (verify/registry.h), what it requires, where it fails, and the witness (ids and
// coordinates as in the files).
struct Unmet {
  std::string hypothesis;  // "Assumption 5.4.1", "engine", "kappa-hat", "mesh", ...
  std::string requires_;   // the requirement, one line
  std::string where;       // where it fails, in words
  Json witness;            // null when there is nothing to point at (an option not given)
  [[nodiscard]] Json to_json() const;
};

struct CheckResult {
  std::string name;          // "complex", "delaunay", ...
  std::string what;          // one line: what the check establishes
  // Not FAILS and not undecided: what `passed` meant before verdicts (an n/a or a measured
  // check "passes" vacuously). Kept for readers of drlab.verify/2; read `verdict`.
  bool passed = false;
  // Set by every check (verify_mesh refuses a result without one: std::logic_error).
  std::optional<Verdict> verdict;
  Unmet unmet;  // n/a and measured: why there is no verdict
  std::string summary;       // one line: the worst value, for the human summary
  Json worst;      // the worst value(s) found, exact where it matters
  Json witness;    // where: triangle / vertex / segment ids and coordinates
  Json details;    // counts, and the parts a check is made of
  [[nodiscard]] Json to_json() const;
};

// The verdict of a check that decided its claim: FAILS with a failure, else undecided when some
// decision exceeded its budget, else holds. Sets `passed` to match (no failure, nothing undecided).
inline void set_decided(CheckResult& r, std::size_t failures, std::size_t undecided) {
  r.verdict = failures > 0 ? Verdict::Fails : undecided > 0 ? Verdict::Undecided : Verdict::Holds;
  r.passed = failures == 0 && undecided == 0;
}

struct Report {
  std::vector<CheckResult> checks;     // complex, delaunay, conformality, angles, holes
  Json setup;                // options, arithmetic, sizes, input problems, timings
  // Every check passed (holds, n/a or measured): no FAILS and nothing undecided.
  [[nodiscard]] bool passed() const;
  // Some check FAILS: the only verdict that makes drlab verify exit 1.
  [[nodiscard]] bool failed() const;
  // The count line: "12 hold, 0 fail, 17 n/a (Assumption 5.4.1 x9, ...), 2 measured, 0 undecided".
  [[nodiscard]] std::string count_line() const;
  [[nodiscard]] const CheckResult* find(const std::string& name) const;
  // {"schema": "drlab.verify/2", "context" (engine/core/envelope.h), "what", "passed",
  //  "setup", "checks": [...]}. Version 2: what version 1 called "context" (the options,
  //  sizes and timings of this verification) is "setup"; "context" is the envelope's.
  [[nodiscard]] Json to_json() const;
};

inline constexpr const char* kReportSchema = "drlab.verify/2";

// Verifies `mesh` against the PSLG it was made from. Never throws on a bad mesh (every
// defect is a failed check); throws std::invalid_argument for options out of range.
Report verify_mesh(const Pslg& input, const TriMesh& mesh, const Options& options);

}  // namespace drlab::verify
