#include "verify/events/support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "verify/hypotheses/constants.h"
#include "verify/lfs/rounded.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify::per_event {

namespace K = constants;

namespace {

// ---- Lemmas 5.7.1 and 5.7.2: midpoints after a Chapter IV augmenter --------------------------

// The augmented PSLG (P', S') the engine refined, rebuilt from the log alone: the input's
// points, then each `augment` operation's point; each input segment replaced by the chain of
// its augmenting points in order along it. (It is what `drlab mesh --augment` wrote as
// augmented.poly, but the check needs neither that file nor the engine's code.)
// The input with the points of the log's splits that `take` selects put on their input
// segments: each input segment replaced by the chain of those points in order along it.
template <class Take>
Pslg input_with_split_points(const EventCheckInput& in, Take take, std::size_t& added) {
  Pslg g = in.input;
  g.point_markers.clear();
  g.point_attributes.clear();
  g.attributes_per_point = 0;
  g.segments.clear();
  g.first_index = 0;
  std::vector<std::vector<std::pair<Rational, Index>>> on(in.input.segments.size());
  added = 0;
  for (const LoggedEvent& e : in.log.events) {
    if (!take(e) || e.input_segment < 0) continue;
    const auto s = static_cast<std::size_t>(e.input_segment);
    Rational d2;
    exact::squared_distance(in.input.points[in.input.segments[s].a], e.p, d2);
    on[s].emplace_back(d2, static_cast<Index>(g.points.size()));
    g.points.push_back(e.p);
    ++added;
  }
  for (std::size_t s = 0; s < in.input.segments.size(); ++s) {
    std::sort(on[s].begin(), on[s].end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    Index from = in.input.segments[s].a;
    for (const auto& [d2, v] : on[s]) {
      g.segments.push_back({from, v, in.input.segments[s].marker});
      from = v;
    }
    g.segments.push_back({from, in.input.segments[s].b, in.input.segments[s].marker});
  }
  return g;
}
}  // namespace

bool assumption_holds(const nlohmann::json& a, const char* name) {
  for (const auto& x : a.at("assumptions")) {
    if (x.at("name") == name) return x.at("holds").get<bool>();
  }
  return false;
}


outward::Interval sqrt_of(outward::Interval d2) { return outward::sqrt(d2); }

outward::Interval lfs_of(const EventCheckInput& in, const Point2& p) {
  const auto [lo, hi] = in.lfs.enclose_lfs(p);
  return {lo, hi};
}

Json point_json(const EventReplay& r, Index v) {
  return Json{{"id", v}, {"x", r.points[v].x}, {"y", r.points[v].y}, {"kind", to_string(r.kind[v])},
              {"step", r.step[v]}};
}
Json event_witness(const LoggedEvent& e, const outward::Interval& lfs) {
  return Json{{"step", e.step}, {"line", e.line}, {"kind", to_string(e.kind)}, {"x", e.p.x}, {"y", e.p.y},
              {"lfs", lfs.lo}};
}

void observe_distance(const EventCheckInput& in, Case& k, const LoggedEvent& e, const Point2& q, const char* key) {
  const outward::Interval lfs = lfs_of(in, e.p);
  const outward::Interval d = length_of(e.p, q);
  k.observe(e, lfs, d, RhsSpec{e.p, q}, in.lfs, [&] {
    Json w = event_witness(e, lfs);
    w[key] = d.lo;
    return w;
  });
}

// The common shape of a per-event result.
std::vector<bool> exact_midpoints(const EventCheckInput& in) {
  const EventReplay& r = in.replay;
  std::vector<bool> exact(r.points.size(), false);
  for (const LoggedEvent& e : in.log.events) {
    if (e.id == kNoIndex || e.id >= exact.size()) continue;
    if (e.kind == LoggedKind::Input) {
      exact[e.id] = true;
    } else if (e.kind == LoggedKind::Midpoint && e.sub_a < exact.size() && e.sub_b < exact.size() && exact[e.sub_a] &&
               exact[e.sub_b]) {
      const Point2 &a = r.points[e.sub_a], &b = r.points[e.sub_b], &p = r.points[e.id];
      exact[e.id] = Rational(a.x) + Rational(b.x) == 2 * Rational(p.x) &&
                    Rational(a.y) + Rational(b.y) == 2 * Rational(p.y);
    }
  }
  return exact;
}

CheckResult finish(Check check, const std::vector<Case>& cases, std::vector<Part*> parts, bool undecided) {
  CheckResult r = check.result();
  Json& details = check.details;
  std::size_t items = 0, violations = 0;
  Json cj = Json::array();
  double worst = -1;
  const Case* worst_case = nullptr;
  for (const Case& c : cases) {
    items += c.items;
    violations += c.violations;
    undecided = undecided || c.undecided > 0;  // an event between its constant's enclosure's ends
    cj.push_back(c.to_json());
    if (c.items > 0 && c.empirical / c.constant > worst) {
      worst = c.empirical / c.constant;
      worst_case = &c;
    }
  }
  bool parts_ok = true;
  Json pj = Json::array();
  for (Part* p : parts) {
    parts_ok = parts_ok && p->passed();
    violations += p->count;
    pj.push_back(p->to_json());
  }
  details["applicable"] = true;
  details["events_checked"] = items;
  details["cases"] = cj;
  if (!parts.empty()) details["parts"] = pj;
  r.details = std::move(details);
  r.passed = violations == 0 && parts_ok && !undecided;
  r.verdict = violations > 0 ? Verdict::Fails : (!parts_ok || undecided) ? Verdict::Undecided : Verdict::Holds;
  if (worst_case != nullptr) {
    r.worst = Json{{"ratio", worst}, {"case", worst_case->name}, {"step", worst_case->worst_step},
                   {"empirical_constant", worst_case->empirical}, {"thesis_constant", worst_case->constant}};
    r.witness = worst_case->violations > 0 ? worst_case->witnesses[0] : worst_case->worst_witness;
  }
  for (const Case& c : cases) {
    if (c.violations > 0) {
      r.witness = c.witnesses[0];
      // What `drlab verify --reproducer` re-checks on its own (verify/report/reproducer.h); the caller
      // (verify_cli.cpp) adds the input and the options and writes it beside the report.
      if (!r.details.contains("violation")) r.details["violation"] = c.seed;
    }
  }
  char buf[256];
  if (items == 0 && violations == 0) {
    std::snprintf(buf, sizeof buf, "%s: no event the claim is about (0 checked)",
                  r.passed ? "holds vacuously" : to_string(*r.verdict));
  } else {
    std::snprintf(buf, sizeof buf, "%s: %zu events, %zu violation(s), worst ratio %.3g", to_string(*r.verdict), items,
                  violations, worst);
  }
  r.summary = buf;
  return r;
}

bool is_circumcenter_attempt(const LoggedEvent& e) {
  // (QUALITY) commits p, or attempts to and yields: a circumcenter rejected for another reason
  // (outside the domain, at the precision floor) was never an attempt of the thesis's algorithm.
  return e.kind == LoggedKind::Circumcenter || (e.kind == LoggedKind::Rejected && e.reason == "encroaches");
}


AttackReasons::AttackReasons(const EventCheckInput& in)
    : in_(in), bound_(hypotheses::quality_angle_deg(in.options).value()), cache_(in.log.events.size(), 0) {}

Attack AttackReasons::of(std::size_t i) {
  if (cache_[i] == 0) cache_[i] = static_cast<std::uint8_t>(1 + static_cast<int>(decide(in_.log.events[i])));
  return static_cast<Attack>(cache_[i] - 1);
}

Attack AttackReasons::decide(const LoggedEvent& e) const {
  const EventReplay& r = in_.replay;
  const bool bad = e.bad_a != kNoIndex && e.bad_b != kNoIndex;
  const Index u = bad ? e.bad_a : e.short_a, v = bad ? e.bad_b : e.short_b;
  const auto corner_of = [&](Index x) { return std::find(std::begin(e.tri), std::end(e.tri), x) - std::begin(e.tri); };
  if (u == v || corner_of(u) == 3 || corner_of(v) == 3 ||
      std::any_of(std::begin(e.tri), std::end(e.tri), [&](Index x) { return x >= r.points.size(); })) {
    return Attack::Undecided;  // the log's edge is not an edge of its triangle: nothing to decide
  }
  // Each corner's angle against the bound: the rounded cosine's enclosure when it decides, else
  // exactly (AngleBound: squares of rationals against an MPFR bracket of cos(bound)).
  AngleBound::Order order[3];
  for (int k = 0; k < 3; ++k) {
    const Point2& c = r.points[e.tri[k]];
    const Point2& p = r.points[e.tri[(k + 1) % 3]];
    const Point2& q = r.points[e.tri[(k + 2) % 3]];
    double lo = 0, hi = 0;
    std::optional<AngleBound::Order> o;
    if (rounded::cosine_enclosure(c, p, q, lo, hi)) o = bound_.compare_enclosure(lo, hi);
    if (!o) {
      Rational dot, la, lb;
      exact::dot(c, p, q, dot);
      exact::squared_distance(c, p, la);
      exact::squared_distance(c, q, lb);
      o = la * lb > 0 ? bound_.compare(dot, la * lb) : AngleBound::Order::Undecided;
    }
    order[k] = *o;
  }
  const int opposite = 3 - static_cast<int>(corner_of(u)) - static_cast<int>(corner_of(v));
  if (order[opposite] == AngleBound::Order::Below) return Attack::Angle;
  if (order[opposite] == AngleBound::Order::Undecided) return Attack::Undecided;
  for (int k = 0; k < 3; ++k) {
    if (k != opposite && order[k] == AngleBound::Order::Below) return Attack::OtherEdge;
  }
  return Attack::Size;
}

// The maximal circumcenter sequence ending with the circumcenter attempt of event `i`, b_{l-1}
// first (so index k of the result is b_{l-1-k}); b_{l-1} itself is represented by kNoIndex
// (a rejected circumcenter has no id) and its point is the event's.
CircumcenterSequence circumcenter_sequence(const EventCheckInput& in, std::size_t i, AttackReasons& why) {
  const EventReplay& r = in.replay;
  CircumcenterSequence out;
  out.links.push_back({kNoIndex, kNoIndex});
  out.head = why.of(i);
  if (out.head != Attack::Angle) {
    out.undecided = out.head == Attack::Undecided;
    return out;
  }
  std::size_t at = i;
  for (std::size_t guard = 0; guard <= r.points.size(); ++guard) {
    const LoggedEvent& e = in.log.events[at];
    const bool bad = e.bad_a != kNoIndex && e.bad_b != kNoIndex;
    const Index u = bad ? e.bad_a : e.short_a, v = bad ? e.bad_b : e.short_b;
    if (u == kNoIndex || v == kNoIndex || u >= r.points.size() || v >= r.points.size()) break;
    const Index b = std::max(u, v), a = std::min(u, v);
    out.links.push_back({b, a});
    if (r.kind[b] != LoggedKind::Circumcenter) break;
    at = r.event[b];
    const Attack w = why.of(at);
    if (w != Attack::Angle) {  // b is b_0: its own triangle does not extend the sequence
      out.truncated = true;
      out.undecided = w == Attack::Undecided;
      break;
    }
  }
  return out;
}

void AttackCounts::count(const CircumcenterSequence& s) {
  switch (s.head) {
    case Attack::Angle: ++angle; break;
    case Attack::Size: ++size; break;
    case Attack::OtherEdge: ++other_edge; break;
    case Attack::Undecided: break;
  }
  if (s.undecided) ++undecided;
  if (s.truncated) ++truncated;
}

Json AttackCounts::to_json(const char* heads) const {
  return Json{{"decided", "exactly, from the triangle's committed corners against the run's quality angle (not the "
                          "log's angles)"},
              {"heads", heads},
              {"attacked_for_an_angle", angle},
              {"attacked_for_size_left_out", size},
              {"log_edge_not_opposite_a_small_angle_left_out", other_edge},
              {"undecided", undecided},
              {"cut_at_a_circumcenter_not_attacked_for_an_angle", truncated}};
}

CheckResult with_attacks_note(CheckResult r, const AttackCounts& a, const char* what) {
  const std::size_t out = a.size + a.other_edge;
  if (out == 0 && a.truncated == 0 && a.undecided == 0) return r;
  char buf[256];
  std::snprintf(buf, sizeof buf, "; %zu %s left out (the triangle has no angle below the quality angle opposite the "
                "sequence's edge, exactly: attacked for its size), %zu sequences cut at such a circumcenter, %zu "
                "undecided", out, what, a.truncated, a.undecided);
  r.summary += buf;
  return r;
}

Part AttackCounts::part() const {
  Part p{"attack_reasons", "why each sequence element's triangle was attacked is decided exactly (an angle below the "
                           "quality angle opposite the sequence's edge, or not)"};
  p.undecidable = undecided > 0;
  p.extra["undecided"] = undecided;
  return p;
}

// A reproducer seed of a comparison F |a - b| < G |c - d| (<= unless strict): what
// `drlab verify --reproducer` re-checks exactly (F, G as the doubles the check used).
Json lengths_seed(const Point2& a, const Point2& b, double f, const Point2& c, const Point2& d, double g, bool strict) {
  return Json{{"form", "lengths"},
              {"lhs", {{"a", {a.x, a.y}}, {"b", {b.x, b.y}}, {"factor", f}}},
              {"rhs", {{"a", {c.x, c.y}}, {"b", {d.x, d.y}}, {"factor", g}}},
              {"strict", strict}};
}

outward::Interval length_of(const Point2& a, const Point2& b) { return outward::length(a.x, a.y, b.x, b.y); }
double mid(outward::Interval x) { return 0.5 * (x.lo + x.hi); }
double ratio_of(outward::Interval lhs, outward::Interval rhs) {
  return mid(rhs) > 0 ? mid(lhs) / mid(rhs) : (mid(lhs) > 0 ? INFINITY : 0);
}

// ---- Lemma 3.2.5: encroachment sequences ----------------------------------------------------

// cos of the angle yxz, enclosed (the exact points' dot product over the product of lengths).
outward::Interval cos_at(const Point2& x, const Point2& y, const Point2& z) {
  using outward::point;
  const outward::Interval ux = point(y.x) - point(x.x), uy = point(y.y) - point(x.y);
  const outward::Interval vx = point(z.x) - point(x.x), vy = point(z.y) - point(x.y);
  const outward::Interval n = outward::sqrt(outward::squared_distance(x.x, x.y, y.x, y.y) *
                                            outward::squared_distance(x.x, x.y, z.x, z.y));
  outward::Interval c = outward::divide_by_positive(ux * vx + uy * vy, n);
  c.lo = std::max(c.lo, -1.0);
  c.hi = std::min(c.hi, 1.0);
  return c;
}

// sin(kappa-hat), enclosed: glibc's sin is within an ulp.
outward::Interval sin_enclosure(double kappa_hat) {
  const double s = std::sin(kappa_hat);
  return {outward::down(outward::down(s)), outward::up(outward::up(s))};
}

outward::Interval sin_quality_angle(const EventCheckInput& in) {
  return sin_enclosure(K::rad(hypotheses::quality_angle_deg(in.options).value()));
}

SequenceGeometry::SequenceGeometry(const EventReplay& r, const std::vector<SequenceLink>& seq, const Point2& head)
    : r_(r), seq_(seq), head_(head), magnitude_(std::max(std::abs(head.x), std::abs(head.y))) {
  for (const SequenceLink& l : seq) {
    for (Index v : {l.b, l.a}) {
      if (v != kNoIndex) magnitude_ = std::max({magnitude_, std::abs(r.points[v].x), std::abs(r.points[v].y)});
    }
  }
}

// ---- Chapter V: Lemma 5.4.3 and Theorem 5.4.4 ------------------------------------------------

// The hypotheses of Lemma 5.4.3 / Theorem 5.4.4: an adaptive run (midpoint splitting, §5.1's
// (QUALITY')) at κ̂ <= arcsin 2^(-7/6) on an input under Assumption 5.4.1. Sets mu; empty when
// they hold.
// `augmented`: the check is about a run after a Chapter IV augmenter (Lemmas 5.7.1, 5.7.2);
// otherwise a log with augment operations is not the lemma's run (the algorithm's input is
// then the augmented PSLG, and lfs the original's is what Lemmas 5.7.1 / 5.7.2 bound).
// `miller`: the check is Theorem 6.2.3's, about §6.2's runtime-analyzable algorithm with
// (CONFORMALITY') splitting at midpoints, whose hypotheses are otherwise these.
namespace {
// θ* and κ̂ of a run whose row's gate has decided both (reported in `details`).
Chapter5 run_angles(const EventCheckInput& in, Json& details) {
  Chapter5 k;
  k.theta = K::rad(in.assumptions.get().at("theta_star_deg").get<double>());
  k.kappa_hat = K::rad(*in.options.kappa_hat_deg);
  k.theta_e = K::enclosed::theta_star_from_degrees(in.assumptions.get().at("theta_star_deg").get<double>());
  k.kappa_hat_e = K::enclosed::from_degrees(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = K::deg(k.theta);
  details["kappa_hat_max_deg"] = K::deg(std::asin(std::pow(2.0, -7.0 / 6.0)));
  return k;
}
}  // namespace

Chapter5 chapter5_constants(const EventCheckInput& in, Json& details) {
  Chapter5 k = run_angles(in, details);
  const std::optional<double> m = K::mu_5_4_3(k.theta, k.kappa_hat);
  if (!m) throw std::logic_error("mu of Lemma 5.4.3 infinite at kappa-hat <= arcsin 2^(-7/6)");
  k.mu = *m;
  // Unbounded only where theta*'s enclosure reaches 0 (a reading of a few subnormal degrees):
  // every event is then undecided against it (Case::observe), never a throw.
  k.mu_e = K::enclosed::mu_5_4_3(k.theta_e, k.kappa_hat_e);
  details["mu"] = k.mu;
  return k;
}

Pslg augmentation_from_log(const EventCheckInput& in, std::size_t& augmenting_points) {
  return input_with_split_points(in, [](const LoggedEvent& e) { return e.kind == LoggedKind::Augment; },
                                 augmenting_points);
}

// Lemma 5.7.1 (a gamma-Bounded Reduction Augmenter) and Lemma 5.7.2 (a gamma-Feature Size
// Augmenter, gamma >= 3): if the augmented input conforms to Assumption 5.4.1 and the
// adaptive algorithm refines it, every committed midpoint p of radius r has lfs(p) <= mu r,
// lfs the ORIGINAL input's, mu = (2 gamma + 1)(eta + 3 eta/sin theta*). Every augmentation is
// a gamma-BRA for gamma = max |S|/|S'| and a gamma-FSA for gamma = max lfs(x)/|S'| (Definitions
// 4.1.1 (d), 4.2.1 (d); verify/theorems/augmentation.h), so the check measures gamma on the
// augmentation the log records -- exactly for 5.7.1, by its upper enclosure for 5.7.2 -- and
// uses max{2, gamma} (5.7.1's proof uses gamma >= 2) or max{3, gamma} (5.7.2's hypothesis):
// the smallest gamma for which the lemma's hypothesis holds, hence its sharpest mu. The
// augmenter's own claim (5, or (5 + sqrt 13)/2 for Algorithms 3-4, Claim 4.2.3 corrected, with
// the claim's false (3 + sqrt 13)/2 beside it) is reported, not assumed. When only Assumption 5.4.1
// on the augmented input fails, lfs(p)/r is measured without a verdict, as for Lemma 5.4.3.
CheckResult augmented_midpoint_lemma(const EventCheckInput& in, Check& check, bool bounded_reduction) {
  // Lemma 5.4.3's hypotheses on the run (engine, kappa-hat: the row's gate), not on the input:
  // that is the augmented input here, whose Assumption 5.4.1 is decided below.
  const Chapter5 run = run_angles(in, check.details);
  std::size_t points = 0;
  const Pslg aug = augmentation_from_log(in, points);
  check.details["augmenting_points"] = points;
  if (points == 0) return not_applicable(check, "an augmented input (the log has no augment operation)");
  const AugmentationMatch m = match_augmentation(in.input, aug, in.options.segment_tol, in.options.segment_ulps);
  if (!m.ok) {
    return not_applicable(check,
                          "an augmentation of the input (the log's augment points: " + m.problem + ")");
  }
  // Assumption 5.4.1 of (P', S') first: without it there is no verdict and gamma (for 5.7.2,
  // exact lfs at nine points of every augmented segment) is not computed.
  const InputAssumptions aug_assumptions(aug);
  const bool measure_only = !assumption_holds(aug_assumptions.get(), "Assumption 5.4.1");
  double gamma = 0;
  Json gj;
  if (measure_only) {
    // lfs(p)/r measured without a verdict, as for Lemma 5.4.3 (no mu: no constant).
  } else if (bounded_reduction) {
    const Rational g2 = bounded_reduction_gamma_squared(in.input, aug, m);
    const double measured = outward::sqrt(outward::point(outward::up(exact::approx(g2)))).hi;
    gamma = std::max(2.0, measured);
    gj = Json{{"definition", "Definition 4.1.1 (d): max over S' on S of |S| / |S'|"}, {"measured", measured},
              {"used", gamma}, {"hypothesis", "gamma >= 2 (the proof's 'using gamma >= 2')"}};
  } else {
    const double measured = outward::up(exact::approx(feature_size_gamma_upper(in.lfs, aug, kFsaSubdivisions)));
    gamma = std::max(3.0, measured);
    gj = Json{{"definition", "Definition 4.2.1 (d): max over S' and x on S' of lfs(x) / |S'| (upper end of its "
                             "enclosure)"},
              {"measured", measured},
              {"used", gamma},
              {"hypothesis", "gamma >= 3"}};
  }
  const std::string& alg = in.options.augmenter;
  if (!alg.empty()) {
    gj["augmenter"] = alg;
    const bool alg_bra = alg == "bra" || alg == "bra-all";
    gj["claimed"] = alg_bra ? 5.0 : K::gamma_algorithms_3_4();  // Algorithms 3-4: Claim 4.2.3 corrected
    if (!alg_bra) gj["claimed_by_claim_4_2_3"] = K::gamma_claim_4_2_3();
  }
  if (!measure_only) check.details["gamma"] = gj;
  std::optional<double> mu = 1.0;  // measure_only: a placeholder, never reported
  outward::Interval mu_e = outward::point(1);
  if (!measure_only) {
    mu = K::mu_augmented(run.theta, run.kappa_hat, gamma);
    mu_e = K::enclosed::mu_augmented(run.theta_e, run.kappa_hat_e, outward::point(gamma));  // as chapter5_constants'
    if (!mu) throw std::logic_error("mu of Lemma 5.7.x infinite at kappa-hat <= arcsin 2^(-7/6)");
    check.details["mu"] = *mu;
  }
  std::vector<Case> cases(1);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r, mu = (2 gamma + 1)(eta + 3 eta/sin theta*)", *mu, mu_e};
  observe_committed_midpoints(in, cases[0]);
  if (measure_only) {
    check.details["measured_without_hypothesis"] = cases[0].to_measured_json();
    return measured(check, "Assumption 5.4.1 of the augmented input");
  }
  CheckResult r = finish(check, cases);
  // Augmenting points rounded off their segments: the log's augmentation is one of a nearby
  // input, not of this one (verify/theorems/augmentation.h, (0)): measured.
  if (m.points_off_segment > 0) demote_to_measured(r, rounded_augmentation(m));
  return r;
}

// ---- Lemma 6.1.4 and Theorem 6.1.5: adaptive-shells (Section 6.1) ---------------------------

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
// When only that fails the checks measure without a verdict. Sets mu, C; empty when all hold.
Section61 section_6_1_constants(const EventCheckInput& in, Json& details) {
  const Chapter5 angles = run_angles(in, details);
  Section61 k;
  k.theta = angles.theta;
  k.kappa_hat = angles.kappa_hat;
  k.theta_e = angles.theta_e;
  k.kappa_hat_e = angles.kappa_hat_e;
  std::size_t points = 0;
  const Pslg imaginary = input_with_split_points(
      in, [](const LoggedEvent& e) { return e.kind == LoggedKind::SegmentOffCenter && e.imaginary; }, points);
  details["imaginary_input"] = Json{{"off_center_points", points}, {"segments", imaginary.segments.size()}};
  // Assumption 6.1.1 first: when it is not decided there is no verdict, and gamma (exact lfs
  // at nine points of every imaginary segment: most of the checks' time on a coastline) is not
  // needed; mu stays 0 and the measurement carries no thesis constant.
  const InputAssumptions imag_assumptions(imaginary);
  if (!assumption_holds(imag_assumptions.get(), "Assumption 5.4.1")) {
    k.unmet = "Assumption 6.1.1 (decided by Assumption 5.4.1 of the final imaginary input, which fails)";
    return k;
  }
  const double measured = outward::up(exact::approx(feature_size_gamma_upper(in.lfs, imaginary, kFsaSubdivisions)));
  const double gamma = std::max(3.0, measured);
  details["gamma"] = Json{{"definition", "Definition 4.2.1 (d) on the final imaginary input: max over its segments S' "
                                         "and x on S' of lfs(x) / |S'| (upper end of its enclosure)"},
                          {"measured", measured},
                          {"used", gamma},
                          {"hypothesis", "gamma >= 3 (Lemma 6.1.3)"}};
  const std::optional<double> m = K::mu_augmented(k.theta, k.kappa_hat, gamma);
  if (!m) throw std::logic_error("mu of Lemma 6.1.4 infinite at kappa-hat <= arcsin 2^(-7/6)");
  k.mu = *m;
  k.c = K::c_5_4_4(k.kappa_hat, k.mu);
  k.mu_e = K::enclosed::mu_augmented(k.theta_e, k.kappa_hat_e, outward::point(gamma));
  k.c_e = K::enclosed::c_5_4_4(k.kappa_hat_e, k.mu_e);  // unbounded: as chapter5_constants' mu_e
  details["mu"] = k.mu;
  details["C"] = k.c;
  return k;
}

// The radius of a committed split: half the subsegment for a midpoint, the shorter piece for
// an off-center point (Section 6.1: "the radius of a segment split by an off-center point").
std::pair<outward::Interval, RhsSpec> split_radius(const EventReplay& r, const LoggedEvent& e) {
  const Point2& a = r.points[e.sub_a];
  const Point2& b = r.points[e.sub_b];
  if (e.kind == LoggedKind::Midpoint) return {length_of(a, b) * outward::point(0.5), RhsSpec{a, b, true}};
  Rational pa, pb;
  exact::squared_distance(e.p, a, pa);
  exact::squared_distance(e.p, b, pb);
  const Point2& near = pa <= pb ? a : b;
  return {length_of(e.p, near), RhsSpec{e.p, near}};
}


// Theorem 5.4.4's three cases at every event -- Theorem 6.2.3's when `visible`, q then among the
// previously committed points visible to p (the replay's nearest_visible*). For a midpoint, the
// nearest q that provoked it as an adjoining midpoint (case 0) and the nearest other q (case 1):
// the nearest q of a kind gives its largest lfs(p)/|p - q|, so checking it checks every q. For a
// committed or attempted circumcenter, lfs(p) <= C r (case 2). Returns how many midpoints have
// their nearest committed point hidden behind an input segment (0 unless `visible`).
std::size_t observe_good_grading(const EventCheckInput& in, std::vector<Case>& cases, bool visible) {
  const EventReplay& r = in.replay;
  std::size_t hidden = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    const ReplayedEvent& x = r.events[i];
    if (e.kind == LoggedKind::Midpoint) {
      const Index any = visible ? x.nearest_visible : x.nearest;
      const outward::Interval any_d2 = visible ? x.visible_d2 : x.nearest_d2;
      const Index other = visible ? x.nearest_visible_unprovoking : x.nearest_unprovoking;
      const outward::Interval other_d2 = visible ? x.visible_unprovoking_d2 : x.unprovoking_d2;
      if (visible) hidden += x.nearest != x.nearest_visible;
      const outward::Interval lfs = lfs_of(in, e.p);
      const auto observe = [&](Case& k, Index q, outward::Interval d2) {
        k.observe(e, lfs, outward::sqrt(d2), RhsSpec{e.p, r.points[q]}, in.lfs, [&] {
          Json w = event_witness(e, lfs);
          w["q"] = point_json(r, q);
          return w;
        });
      };
      if (any != kNoIndex && any != other) observe(cases[0], any, any_d2);
      if (other != kNoIndex) observe(cases[1], other, other_d2);
    } else if (is_circumcenter_attempt(e)) {
      observe_distance(in, cases[2], e, r.points[e.tri[0]], "circumradius");
    }
  }
  return hidden;
}

void observe_committed_midpoints(const EventCheckInput& in, Case& c) {
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind == LoggedKind::Midpoint) observe_split(in, c, e);
  }
}

void observe_split(const EventCheckInput& in, Case& k, const LoggedEvent& e) {
  const std::pair<outward::Interval, RhsSpec> split = split_radius(in.replay, e);
  const outward::Interval radius = split.first;  // captured below: not a structured binding (clang 14)
  const outward::Interval lfs = lfs_of(in, e.p);
  k.observe(e, lfs, radius, split.second, in.lfs, [&] {
    Json w = event_witness(e, lfs);
    w["radius"] = radius.lo;
    return w;
  });
}

}  // namespace drlab::verify::per_event
