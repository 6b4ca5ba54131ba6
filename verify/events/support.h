// What the per-event checks share (internal to verify/events/): the case of an inequality
// observed at each event (Case), the common shape of a result (finish), the reconstructions
// several checks read (circumcenter sequences, the augmented and imaginary inputs from the log)
// and the hypotheses several checks state. Each check is one file of this folder, named by its
// thesis number; verify/registry.cpp lists them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/hypotheses/constants_enclosed.h"
#include "verify/events/event_checks.h"
#include "verify/exact.h"
#include "verify/lfs/outward.h"
#include "verify/mesh/angle_bound.h"
#include "verify/mesh/verifier.h"
#include "verify/registry.h"
#include "verify/theorems/theorem_support.h"

namespace drlab::verify::per_event {

using basic::Part;


// The right side's geometry: rhs(p) = |a - b|, halved when `half` (a subsegment's radius).
struct RhsSpec {
  Point2 a, b;
  bool half = false;
};

// One case of an inequality lfs(p) <= C * rhs(p), observed at each event it covers.
struct Case {
  Case() = default;
  Case(std::string n, std::string c, double k) : name(std::move(n)), claim(std::move(c)), constant(k), bound{k, k} {}
  // A constant known only by an enclosure (verify/hypotheses/constants_enclosed.h): `k` is the
  // double formula's value (the reading the report and the ratios show), `enclosure` what
  // observe() decides against.
  Case(std::string n, std::string c, double k, outward::Interval enclosure)
      : name(std::move(n)), claim(std::move(c)), constant(k), bound(enclosure) {}
  std::string name;      // "midpoint provoked by an adjoining midpoint"
  std::string claim;     // "lfs(p) <= (beta + C1) |p - q|"
  double constant = 0;   // the thesis's C, as the double formula gives it (a reading)
  // The true C lies in [bound.lo, bound.hi]: an event holds when lfs(p) <= bound.lo rhs(p) and
  // fails when lfs(p) > bound.hi rhs(p), both decided exactly; between the two it is undecided
  // (`undecided`), and the check with it (finish). Exact constants (1, a stated gamma) have
  // bound.lo == bound.hi == constant.
  outward::Interval bound{0, 0};
  std::size_t items = 0, violations = 0, exact_decisions = 0, undecided = 0;
  double empirical = -1;  // the largest lfs(p) / rhs(p) seen (a lower end of its enclosure)
  std::uint64_t worst_step = 0;
  Json worst_witness;
  Json witnesses = Json::array();
  // The distribution of the events' ratios (left side / right side over the constant, from the
  // lower end of the enclosure: a reading, not a decision), 4 bins a decade from 1e-5 to 1, one
  // below and one at or above 1 (issue 22, requirement 7: the grading-ratios figure shows the
  // distribution over the decided events, not only the worst).
  static constexpr int kBinsPerDecade = 4, kDecades = 5, kBins = kBinsPerDecade * kDecades + 2;
  std::array<std::size_t, kBins> histogram{};
  void count_ratio(double r) {
    int b = 0;
    if (!(r < 1)) {
      b = kBins - 1;
    } else if (r >= 1e-5) {
      b = 1 + static_cast<int>(std::floor((std::log10(r) + kDecades) * kBinsPerDecade));
      b = std::clamp(b, 1, kBins - 2);
    }
    ++histogram[static_cast<std::size_t>(b)];
  }
  [[nodiscard]] Json histogram_json() const {
    Json edges = Json::array();
    edges.push_back(0.0);
    for (int k = 0; k <= kBinsPerDecade * kDecades; ++k) {
      edges.push_back(std::pow(10.0, static_cast<double>(k) / kBinsPerDecade - kDecades));
    }
    return Json{{"what", "events per bin of ratio / constant: [edges[i], edges[i+1]), the last bin [1, inf)"},
                {"edges", edges},
                {"counts", histogram}};
  }

  // lfs(p) in `lfs`, rhs(p) in `rhs` (enclosures, not squared), rhs(p) = |spec.a - spec.b|
  // (halved when spec.half); the exact lfs(p)^2 and rhs(p)^2 decide when the enclosures cannot.
  // The first violation is kept as a reproducer seed (verify/report/reproducer.h).
  void observe(const LoggedEvent& e, outward::Interval lfs, outward::Interval rhs, const RhsSpec& spec,
               const LfsIndex& index, const std::function<Json()>& witness) {
    ++items;
    const outward::Interval ratio = rhs.lo > 0 ? outward::divide_by_positive(lfs, rhs) : outward::Interval{lfs.lo > 0 ? outward::kInf : 0, outward::kInf};
    bool violated = false;
    if (ratio.hi <= bound.lo) {
      violated = false;
    } else if (ratio.lo > bound.hi) {
      violated = true;
    } else {
      ++exact_decisions;
      Rational r2;
      exact::squared_distance(spec.a, spec.b, r2);
      if (spec.half) r2 /= 4;
      const Rational lfs2 = index.query(e.p).lfs2;
      if (bound.lo > 0 && lfs2 <= Rational(bound.lo) * Rational(bound.lo) * r2) {
        violated = false;
      } else if (std::isfinite(bound.hi) && lfs2 > Rational(bound.hi) * Rational(bound.hi) * r2) {
        violated = true;
      } else {
        ++undecided;  // between the constant's enclosure's ends (or an unbounded one)
      }
    }
    count_ratio(ratio.lo / constant);
    if (ratio.lo > empirical) {
      empirical = ratio.lo;
      worst_step = e.step;
      worst_witness = witness();
    }
    if (violated) {
      ++violations;
      if (witnesses.size() < basic::kMaxListed) witnesses.push_back(witness());
      if (seed.is_null()) {
        // The enclosure's upper end: lfs(p) exceeds it, so the true constant too (the reproducer
        // re-decides lfs(p) > constant rhs(p) exactly).
        seed = Json{{"form", "lfs"}, {"case", name},     {"claim", claim},       {"constant", bound.hi}, {"step", e.step},
                    {"line", e.line},   {"kind", to_string(e.kind)}, {"p", {e.p.x, e.p.y}},
                    {"rhs", {{"a", {spec.a.x, spec.a.y}}, {"b", {spec.b.x, spec.b.y}}, {"half", spec.half}}},
                    {"lfs", lfs.lo},    {"rhs_value", rhs.lo}};
      }
    }
  }
  // A ratio left/right (its lower end `ratio_lo`) whose violation the caller decided exactly;
  // `seed` is what the reproducer of its first violation holds (verify/report/reproducer.h).
  void observe_ratio(const LoggedEvent& e, double ratio_lo, bool violated, const std::function<Json()>& witness,
                     const std::function<Json()>& make_seed) {
    ++items;
    count_ratio(ratio_lo / constant);
    if (ratio_lo > empirical) {
      empirical = ratio_lo;
      worst_step = e.step;
      worst_witness = witness();
    }
    if (violated) {
      ++violations;
      if (witnesses.size() < basic::kMaxListed) witnesses.push_back(witness());
      if (seed.is_null()) {
        seed = make_seed();
        seed["case"] = name;
        seed["claim"] = claim;
        if (!seed.contains("constant")) seed["constant"] = constant;  // an "lfs" seed states its own
        seed["step"] = e.step;
        seed["line"] = e.line;
        seed["kind"] = to_string(e.kind);
      }
    }
  }
  // The same without a verdict: what `measured_without_hypothesis` reports when a hypothesis
  // (or the constant itself) is missing -- the ratios seen, no violations, no constant.
  [[nodiscard]] Json to_measured_json() const {
    Json j = to_json();
    for (const char* f : {"violations", "violation_witnesses", "worst_ratio", "ratio_histogram", "thesis_constant_enclosure",
                          "undecided_events"}) {
      j.erase(f);
    }
    j["thesis_constant"] = nullptr;
    return j;
  }
  Json seed;  // the first violation: what a reproducer needs
  [[nodiscard]] Json to_json() const {
    Json j{{"case", name}, {"claim", claim}, {"events", items}, {"violations", violations},
           {"thesis_constant", constant}};
    j["empirical_constant"] = items > 0 ? Json(empirical) : Json(nullptr);
    j["worst_ratio"] = items > 0 ? Json(empirical / constant) : Json(nullptr);
    j["worst_step"] = items > 0 ? Json(worst_step) : Json(nullptr);
    if (items > 0) j["worst"] = worst_witness;
    j["exact_decisions"] = exact_decisions;
    if (bound.lo != bound.hi) j["thesis_constant_enclosure"] = {bound.lo, bound.hi};
    if (undecided > 0) j["undecided_events"] = undecided;
    if (!witnesses.empty()) j["violation_witnesses"] = witnesses;
    if (items > 0) j["ratio_histogram"] = histogram_json();
    return j;
  }
};

// Definition 5.3.1 reconstructed from the log: b_i is the circumcenter of a triangle whose edge
// opposite its attacked angle (< kappa-hat; the log's `bad_edge` when it is not the smallest
// angle, else `short_edge`) has b_{i-1} as its more recently committed endpoint (the larger id:
// ids are in commit order, input points in file order -- the thesis's "total order on input
// points") and a_{i-1} as the other. The sequence ends backwards at the first b_0 that is not
// a circumcenter (an input point, a midpoint, an off-center point).
struct SequenceLink {
  Index b, a;  // b_i, a_i (a_{l-1} is kNoIndex: the last element has no short edge of its own)
};

// One comparison lhs < rhs (or <=) of lengths enclosed by outward-rounded intervals: holds when
// the enclosures decide it, violated when they decide the opposite by more than 8 ulps of the
// coordinates (an engine's circumcenters and midpoints are rounded to doubles: b_i is then not
// exactly equidistant from its triangle's corners), else `within_rounding` (no verdict).
// Where the enclosures overlap the comparison is not decided: counted as `within_rounding` and
// made the check's `undecided` (LengthComparison::undecided), never a pass (issue 22: no slack).
struct LengthComparison {
  std::size_t within_rounding = 0;
  bool violated(outward::Interval lhs, outward::Interval rhs, double big) {
    if (lhs.hi < rhs.lo) return false;
    if (lhs.lo - rhs.hi > 8 * basic::ulp_of(big)) return true;
    ++within_rounding;
    return false;
  }
  [[nodiscard]] bool undecided() const { return within_rounding > 0; }
};

bool assumption_holds(const nlohmann::json& a, const char* name);

// Per committed id: is the point where exact midpoint splitting puts it? Input points are; a
// midpoint is when it is exactly (in rationals) the midpoint of its subsegment and both of that
// subsegment's endpoints are (recursively); every other kind is not a point of midpoint splitting.
// Chapter III's claims about midpoints (Claim 3.3.4, Lemma 3.3.6) are statements about exact
// midpoints: an engine's midpoint rounded to doubles, or one on a piece that rounding moved, is
// outside their hypothesis, decided exactly here, never forgiven by a slack (issue 22).
std::vector<bool> exact_midpoints(const EventCheckInput& in);


outward::Interval sqrt_of(outward::Interval d2);

outward::Interval lfs_of(const EventCheckInput& in, const Point2& p);

Json point_json(const EventReplay& r, Index v);

Json event_witness(const LoggedEvent& e, const outward::Interval& lfs);

// Observes lfs(p) <= C |p - q| for the event's point p in `k`, its witness the event's with
// `key` = |p - q| (the lower end of its enclosure): a circumcenter against its circumradius
// (q a corner of its triangle), an off-center point against its radius (q its nearer end).
void observe_distance(const EventCheckInput& in, Case& k, const LoggedEvent& e, const Point2& q, const char* key);

// The common shape of a per-event result. `undecided`: some event could not be decided (the
// verdict is then undecided unless a violation makes it FAILS).
CheckResult finish(Check check, const std::vector<Case>& cases, std::vector<Part*> parts = {},
                   bool undecided = false);

bool is_circumcenter_attempt(const LoggedEvent& e);


// Why (QUALITY) attacked the triangle of a circumcenter attempt, decided exactly from its
// committed corners, never from the log's angles: Definition 5.3.1 asks that b_{i-1} be an
// endpoint of an edge opposite an angle below the run's quality angle (kappa for ruppert,
// kappa-hat for the adaptive engines; hypotheses::quality_angle_deg). A triangle attacked for
// its size (--max-area, --max-edge) has no such angle and is outside Lemma 5.3.3's hypothesis.
//   Angle      the angle opposite the log's edge (`bad_edge`, else `short_edge`) is below it;
//   Size       no angle of the triangle is below it (attacked for its size, or by the engine's
//              double-precision test on an angle that is not below it exactly);
//   OtherEdge  some angle is below it, but not the one opposite the log's edge;
//   Undecided  the comparison exceeded AngleBound's precision, or the log's edge is not an
//              edge of the logged triangle.
enum class Attack : std::uint8_t { Angle, Size, OtherEdge, Undecided };

class AttackReasons {
 public:
  explicit AttackReasons(const EventCheckInput& in);
  // Event `i` is a circumcenter attempt (committed or rejected); cached.
  Attack of(std::size_t i);

 private:
  Attack decide(const LoggedEvent& e) const;
  const EventCheckInput& in_;
  AngleBound bound_;
  std::vector<std::uint8_t> cache_;  // 0: not yet decided, else 1 + Attack
};

// The maximal circumcenter sequence ending with the circumcenter attempt of event `i`, b_{l-1}
// first (so index k of `links` is b_{l-1-k}); b_{l-1} itself is represented by kNoIndex
// (a rejected circumcenter has no id) and its point is the event's. Only elements whose
// triangle was attacked for an angle (Attack::Angle) extend it backwards: the first committed
// circumcenter whose triangle was not is its b_0 (Definition 5.3.1 asks nothing of b_0), and
// when b_{l-1}'s own triangle was not, the sequence is b_{l-1} alone (`head` says why).
struct CircumcenterSequence {
  std::vector<SequenceLink> links;
  Attack head = Attack::Angle;
  bool truncated = false;  // b_0 is a committed circumcenter whose triangle was not attacked for an angle
  bool undecided = false;  // an element's reason (head or b_0) was Attack::Undecided
};
CircumcenterSequence circumcenter_sequence(const EventCheckInput& in, std::size_t i, AttackReasons& why);

// What Lemma 5.3.3 / Corollary 5.3.4 report about the circumcenter attempts they left out or
// cut: `details.attacks` (heads per reason, sequences cut at a size-attacked circumcenter) and
// a part, undecided when some reason could not be decided exactly.
struct AttackCounts {
  std::size_t angle = 0, size = 0, other_edge = 0, undecided = 0, truncated = 0;
  void count(const CircumcenterSequence& s);
  [[nodiscard]] Json to_json(const char* heads) const;
  [[nodiscard]] Part part() const;
};
// `r`'s summary with how many `what` were left out as attacked for their size (and cut, and
// undecided), when any.
CheckResult with_attacks_note(CheckResult r, const AttackCounts& a, const char* what);

// A reproducer seed of a comparison F |a - b| < G |c - d| (<= unless strict): what
// `drlab verify --reproducer` re-checks exactly (F, G as the doubles the check used).
Json lengths_seed(const Point2& a, const Point2& b, double f, const Point2& c, const Point2& d, double g, bool strict);

outward::Interval length_of(const Point2& a, const Point2& b);

// The points and radii of a circumcenter sequence `seq` whose last element b_{l-1} is `head`
// (the event's point), as Lemma 5.3.3's proof indexes them backwards: at(k) = b_{l-1-k},
// far_end(k) the other end of the edge whose length is r_{l-1-k} (the next element's b, or
// a_0 at the sequence's start), radius(k) = |at(k) - far_end(k)| enclosed; magnitude() the
// largest coordinate of the sequence's points (LengthComparison's rounding scale).
class SequenceGeometry {
 public:
  SequenceGeometry(const EventReplay& r, const std::vector<SequenceLink>& seq, const Point2& head);
  [[nodiscard]] const Point2& at(std::size_t k) const { return k == 0 ? head_ : r_.points[seq_[k].b]; }
  [[nodiscard]] const Point2& far_end(std::size_t k) const {
    return k + 1 < seq_.size() ? at(k + 1) : r_.points[seq_[k].a];
  }
  [[nodiscard]] outward::Interval radius(std::size_t k) const { return length_of(at(k), far_end(k)); }
  [[nodiscard]] double magnitude() const { return magnitude_; }

 private:
  const EventReplay& r_;
  const std::vector<SequenceLink>& seq_;
  Point2 head_;
  double magnitude_ = 0;
};

double mid(outward::Interval x);

double ratio_of(outward::Interval lhs, outward::Interval rhs);

// cos of the angle yxz, enclosed (the exact points' dot product over the product of lengths).
outward::Interval cos_at(const Point2& x, const Point2& y, const Point2& z);

// sin(kappa-hat), enclosed: glibc's sin is within an ulp.
outward::Interval sin_enclosure(double kappa_hat);
// sin of the angle below which the run's quality test splits (kappa for ruppert, kappa-hat for
// the adaptive engines), enclosed: the circumcenter sequences' ratio (Lemma 5.3.3, Corollary
// 5.3.4), once their rows' gate has found it known and under 30 degrees.
outward::Interval sin_quality_angle(const EventCheckInput& in);

// The constants of Lemma 5.4.3 / Theorem 5.4.4 (and of 5.7.x, 6.2.3, which take its run) for a
// check whose row's gate has decided θ* defined and κ̂ <= arcsin 2^(-7/6) (so κ̂ < 30°: η and μ
// are finite): θ*, κ̂ (radians) and μ = 4η(1 + 1/sin θ*), reported in `details`.
struct Chapter5 {
  double theta = 0, kappa_hat = 0, mu = 0;  // the double formulas' readings
  // Their enclosures (verify/hypotheses/constants_enclosed.h): what the cases decide against.
  outward::Interval theta_e, kappa_hat_e, mu_e;
};
Chapter5 chapter5_constants(const EventCheckInput& in, Json& details);

// The augmented PSLG (P', S') the engine refined, rebuilt from the log alone: the input's
// points, then each `augment` operation's point; each input segment replaced by the chain of
// its augmenting points in order along it. (It is what `drlab mesh --augment` wrote as
// augmented.poly, but the check needs neither that file nor the engine's code.)
Pslg augmentation_from_log(const EventCheckInput& in, std::size_t& augmenting_points);

// Lemma 5.7.1 (a gamma-Bounded Reduction Augmenter) and Lemma 5.7.2 (a gamma-Feature Size
// Augmenter, gamma >= 3): if the augmented input conforms to Assumption 5.4.1 and the
// adaptive algorithm refines it, every committed midpoint p of radius r has lfs(p) <= mu r,
// lfs the ORIGINAL input's, mu = (2 gamma + 1)(eta + 3 eta/sin theta*). Every augmentation is
// a gamma-BRA for gamma = max |S|/|S'| and a gamma-FSA for gamma = max lfs(x)/|S'| (Definitions
// 4.1.1 (d), 4.2.1 (d); verify/theorems/augmentation.h), so the check measures gamma on the
// augmentation the log records -- exactly for 5.7.1, by its upper enclosure for 5.7.2 -- and
// uses max{2, gamma} (5.7.1's proof uses gamma >= 2) or max{3, gamma} (5.7.2's hypothesis):
// the smallest gamma for which the lemma's hypothesis holds, hence its sharpest mu. The
// augmenter's own claim (5, or for Algorithms 3-4 the corrected (5 + sqrt 13)/2, with Claim
// 4.2.3's false (3 + sqrt 13)/2 beside it: verify/hypotheses/constants.h) is reported beside
// it, not assumed. When only Assumption 5.4.1
// on the augmented input fails, lfs(p)/r is measured without a verdict, as for Lemma 5.4.3.
CheckResult augmented_midpoint_lemma(const EventCheckInput& in, Check& check, bool bounded_reduction);

// Section 6.1's hypotheses on a run of the adaptive algorithm with off-center splits, decided
// from the log. The imaginary input at the end of the run is the input with every off-center
// point of an imaginary split (the log's `imaginary`) on its segment; it only grows, and each
// of its segments is a subset of one earlier, so its feature-size gamma (Definition 4.2.1 (d),
// the upper end of its enclosure) bounds that of the imaginary input at every earlier time:
// "some gamma such that at any time the imaginary input could be the output of a
// gamma-Feature Size Augmenter" holds for it, used as max{3, gamma} (Lemma 6.1.3's proof needs
// gamma >= 3). Assumption 6.1.1 (finished adjoining imaginary segments have lengths equal
// modulo a power of two) is decided by a sufficient condition: Assumption 5.4.1 of the final
// imaginary input, i.e. for every adjoining pair, finished or not (a finished segment is never
// split again, so every pair that is ever finished is a pair of the final imaginary input).
// When only that fails the checks measure without a verdict (`unmet` says so; mu and C are then
// not computed). θ* defined and κ̂ <= arcsin 2^(-7/6) are their rows' gate's.
struct Section61 {
  double theta = 0, kappa_hat = 0, mu = 0, c = 0;
  outward::Interval theta_e, kappa_hat_e, mu_e, c_e;  // enclosures, as Chapter5's
  std::string unmet;  // "Assumption 6.1.1 (...)" when it is not decided; empty when it holds
};
Section61 section_6_1_constants(const EventCheckInput& in, Json& details);

// The radius of a committed split: half the subsegment for a midpoint, the shorter piece for
// an off-center point (Section 6.1: "the radius of a segment split by an off-center point").
std::pair<outward::Interval, RhsSpec> split_radius(const EventReplay& r, const LoggedEvent& e);

// Theorem 5.4.4's three cases at every event -- Theorem 6.2.3's when `visible`, q then among the
// previously committed points visible to p (the replay's nearest_visible*). For a midpoint, the
// nearest q that provoked it as an adjoining midpoint (case 0) and the nearest other q (case 1):
// the nearest q of a kind gives its largest lfs(p)/|p - q|, so checking it checks every q. For a
// committed or attempted circumcenter, lfs(p) <= C r (case 2). Returns how many midpoints have
// their nearest committed point hidden behind an input segment (0 unless `visible`).
std::size_t observe_good_grading(const EventCheckInput& in, std::vector<Case>& cases, bool visible);

// lfs(p) / r at every committed midpoint p of a subsegment of radius r, into `c` (Lemmas 5.4.3,
// 5.7.1, 5.7.2).
void observe_committed_midpoints(const EventCheckInput& in, Case& c);
// Observes lfs(p) <= C r at the committed split `e` (a midpoint or an off-center point), r its
// radius (split_radius), witness the event's with the radius.
void observe_split(const EventCheckInput& in, Case& k, const LoggedEvent& e);

// ---- the checks, one file each ---------------------------------------------------------------
CheckResult claim_2_3_1(const EventCheckInput& in, Check& check);
CheckResult claim_3_3_4(const EventCheckInput& in, Check& check);
CheckResult lemma_3_3_6(const EventCheckInput& in, Check& check);
CheckResult lemma_3_2_5(const EventCheckInput& in, Check& check);
CheckResult lemma_5_3_3(const EventCheckInput& in, Check& check);
CheckResult corollary_5_3_4(const EventCheckInput& in, Check& check);
CheckResult lemma_2_5_4(const EventCheckInput& in, Check& check);
CheckResult lemma_5_4_3(const EventCheckInput& in, Check& check);
CheckResult lemma_5_7_1(const EventCheckInput& in, Check& check);
CheckResult lemma_5_7_2(const EventCheckInput& in, Check& check);
CheckResult claim_6_1_2(const EventCheckInput& in, Check& check);
CheckResult lemma_6_1_4(const EventCheckInput& in, Check& check);
CheckResult theorem_6_1_5(const EventCheckInput& in, Check& check);
CheckResult theorem_5_4_4(const EventCheckInput& in, Check& check);
CheckResult theorem_6_2_3(const EventCheckInput& in, Check& check);

}  // namespace drlab::verify::per_event
