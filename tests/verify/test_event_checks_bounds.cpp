// Issue 22, requirement 5: tests that can fail. For every per-event check (verify/registry.cpp),
// a hand-made log on which it FAILS while every other per-event check of the same report does
// not (the few that state the same inequality are named, each with the reason), and a log at
// its bound -- equality where binary floating point can represent it, else the nearest case on
// the holding side, said so -- on which it HOLDS. Where a violation is impossible under the
// check's exact hypothesis (Claim 3.3.4 on exact midpoints; Claim 6.1.2, which has no constant)
// the test says so and shows the check decides, instead of faking a failure. Every log here is
// hand-made, so every runner turns off the replay's re-derived gate (tests/verify/hand_logs.h).
// Also the exclusions of the exact hypotheses: Lemma 5.5.3's and Corollary 5.6.1's split points
// rounded off their segments, Lemma 3.3.6's rounded midpoints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tests/verify/hand_logs.h"
#include "verify/events/event_checks.h"
#include "verify/verify.h"

namespace {

using drlab::verify::Verdict;
using namespace drlab::verify::testing;

// The per-event checks of `r` whose verdict is FAILS, in registry order.
std::vector<std::string> failing_event_checks(const Report& r) {
  std::vector<std::string> out;
  for (const drlab::verify::EventCheck* c : drlab::verify::event_checks()) {
    const CheckResult* res = r.find(std::string(c->name));
    if (res != nullptr && res->verdict == Verdict::Fails) out.push_back(std::string(c->name));
  }
  return out;
}

// `name` FAILS, and the per-event checks that fail are exactly `name` and `with` (those that state
// the same inequality on this log). The replay's consistency parts hold: the log's claims are
// true but for its circumcenters, which only the re-derived parts see (kRederived).
void expect_fails_alone(const Report& r, const std::string& name, std::vector<std::string> with = {}) {
  EXPECT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult c = check(r, name);
  EXPECT_EQ(c.verdict, Verdict::Fails) << name << ": " << c.summary;
  with.push_back(name);
  std::vector<std::string> expected;
  for (const drlab::verify::EventCheck* e : drlab::verify::event_checks()) {
    if (std::find(with.begin(), with.end(), std::string(e->name)) != with.end()) expected.push_back(std::string(e->name));
  }
  EXPECT_EQ(failing_event_checks(r), expected) << name;
}

void expect_holds(const Report& r, const std::string& name) {
  EXPECT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult c = check(r, name);
  EXPECT_EQ(c.verdict, Verdict::Holds) << name << ": " << c.summary << "\n" << c.details.dump(1);
  EXPECT_TRUE(failing_event_checks(r).empty()) << name << ": " << ::testing::PrintToString(failing_event_checks(r));
}

// The corner halvings of hand_logs.h with round attempt triangles: midpoint k at x = 2^-k,
// radius r = 2^-k, lfs(p) = 1 - 2^-k exactly (the disc about p touching the left and the right
// side), so lfs(p)/r = 2^k - 1 -- an exact dyadic family. An inequality lfs(p) <= C r with a
// transcendental C cannot be met with equality by a dyadic point on this family; its boundary
// is the pair of consecutive k between which lfs(p)/r passes C: k - 1 holds, k fails. Returns
// that k (0 if no k up to 40 fails), checking that the case that fails at k holds at k - 1: its
// constant lies between the two runs' ratios.
int dyadic_boundary(const std::string& name, const std::function<Report(int)>& run) {
  for (int k = 1; k <= 40; ++k) {
    const CheckResult c = check(run(k), name);
    if (c.verdict != Verdict::Fails) continue;
    if (k == 1) return 1;
    const CheckResult prev = check(run(k - 1), name);
    EXPECT_EQ(prev.verdict, Verdict::Holds) << name << " at k = " << k - 1 << ": " << prev.summary;
    for (std::size_t i = 0; i < c.details.at("cases").size(); ++i) {
      if (case_violations(c, i) == 0) continue;
      const double constant = case_value(c, i, "thesis_constant");
      EXPECT_LE(case_value(prev, i, "empirical_constant"), constant) << name << " case " << i;
      EXPECT_GT(case_value(c, i, "empirical_constant"), constant) << name << " case " << i;
    }
    return k;
  }
  return 0;
}

// A rejected attempt at (1 - 2^-10, 1 - 2^-10), inside the diametral discs of the right and the
// top side, naming the round triangle (1,1), (0,1), (1,0) with (1,1) first: Theorems 5.4.4 and
// 6.1.5 read its circumradius as the distance to its first corner, 2^-10 sqrt 2, against lfs
// about 1 - 2^-10, a ratio of about 723, far above C (32 and 136 at kappa-hat 20). A triangle with
// no angle below kappa-hat is no element of a circumcenter sequence (Lemma 5.3.3 leaves it out).
HandRun with_close_attempt(HandRun run) {
  const double e = 1 - std::ldexp(1.0, -10);
  run.lines.push_back({{"step", run.lines.size()}, {"kind", "rejected"}, {"x", e}, {"y", e}, {"triangle", {2, 3, 1}},
                       {"circumradius", std::sqrt(0.5)}, {"short_edge", {2, 3}}, {"min_angle_deg", 45.0},
                       {"encroached", json::array({json::array({1, 2}), json::array({2, 3})})},
                       {"reason", "encroaches"}});
  return run;
}

// ---- Claim 2.3.1 -----------------------------------------------------------------------------

// The unit square's mesh after the right side's split at (1, 0.5) (hand_logs.h's claim_231_lines).
TriMesh claim_231_mesh() {
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.9, 0.5}, {1, 0.5}};
  m.triangles = {{{0, 1, 4}}, {{1, 5, 4}}, {{5, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.first_index = 0;
  return m;
}

// Claim 2.3.1: the attempt, made while nothing is encroached, "lies in the closed domain". At
// (-0.5, 0.5) it does not (FAILS); at (0, 0.5), exactly on the left side, it does: the bound
// of a closed domain, decided by exact orientations, holds.
TEST(EventChecksBounds, Claim231FailsAloneOutsideTheDomainAndHoldsOnItsBoundary) {
  const Pslg g = unit_square();
  expect_fails_alone(verify_log(g, claim_231_mesh(), claim_231_lines(true), "ruppert", {"events"}), "claim-2.3.1");
  std::vector<json> lines = claim_231_lines(true);
  lines.back()["x"] = 0.0;
  const Report r = verify_log(g, claim_231_mesh(), lines, "ruppert", {"events"});
  expect_holds(r, "claim-2.3.1");
  EXPECT_EQ(check(r, "claim-2.3.1").details.at("attempts").at("rejected_in_the_claims_hypothesis").get<int>(), 1);
}

// ---- Claim 3.3.4 -----------------------------------------------------------------------------

// Claim 3.3.4 is a theorem with exact hypotheses: on pieces whose endpoints are exact midpoints
// (exact_midpoints, recursively from the input points) |x - y|/|a - b| is 2^k and the endpoints
// are at integer multiples of |a - b| -- arithmetic, not a bound -- so no log meets the
// hypothesis and fails. What the test can show: the check decides every piece of dyadic
// halvings, each at its exact value (the bound is equality: 4^k and integer squares), and a
// split off the midpoint is outside the claim, counted apart, not a failure.
TEST(EventChecksBounds, Claim334CannotFailOnExactMidpointsDecidesEveryPieceAndLeavesAnOffMidpointSplitOutside) {
  const Report r = verify(corner_run(8, Prefix::None, true), "ruppert");
  expect_holds(r, "claim-3.3.4");
  const CheckResult c = check(r, "claim-3.3.4");
  EXPECT_EQ(c.details.at("events_checked").get<int>(), 16);
  EXPECT_EQ(c.details.at("deepest_k").get<int>(), 8);
  EXPECT_EQ(c.details.at("rounded_pieces").at("pieces").get<int>(), 0);
  HandRun off = corner_run(1, Prefix::None, true);
  off.lines[5]["x"] = 0.3;  // [0, 1] split at 0.3: not its midpoint
  off.lines[5]["nearest_distance"] = 0.3;
  off.mesh.points[4].x = 0.3;
  const Report o = verify(off, "ruppert");
  const CheckResult oc = check(o, "claim-3.3.4");
  EXPECT_NE(oc.verdict, Verdict::Fails) << oc.summary;
  EXPECT_EQ(oc.details.at("rounded_pieces").at("pieces").get<int>(), 2);
  EXPECT_EQ(oc.details.at("events_checked").get<int>(), 0);
  EXPECT_TRUE(failing_event_checks(o).empty()) << ::testing::PrintToString(failing_event_checks(o));
}

// ---- Lemma 3.2.5 -----------------------------------------------------------------------------

// Lemma 3.2.5 (a), distinct segments: hand_logs.h's ping-pong back onto the first segment at a
// 45-degree corner (closed disc) fails it alone. At the bound of (b) -- q on the diametral circle
// of p's subsegment, |p - q| = r_p (the closed disc's equality, decided exactly by the diametral
// sign) -- the right angle at q makes (b)'s lower side |x - q|/(2 cos theta) equal r_p too. The
// enclosures cannot tell equal sides apart; on exact midpoints the squared comparison is decided
// in rationals (lemma_3_2_5.cpp), so the equality case HOLDS. Strictly inside, the sequence
// q -> (2, 0), q inside the disc, holds with ratios 1/sqrt 2.
TEST(EventChecksBounds, Lemma325FailsAloneForAPingPongHoldsAtBsEqualityInRationalsAndInsideTheDisc) {
  using drlab::verify::Disc;
  expect_fails_alone(verify_triangle(lemma_325_ping_pong_run(), "ruppert", "events", Disc::Closed), "lemma-3.2.5",
                     // The ping-pong's second split, (1, 0) "encroached" by q = (1, 1) from its
                     // circle, is hand_logs.h's Lemma 3.3.6 violation: r_q = sqrt 2 > r_p = 1 and
                     // |p - q| = 1 < 2 r_q sin 22.5 -- a second lemma about the same event.
                     {"lemma-3.3.6"});
  const Report eq = verify_triangle(lemma_336_run(true), "ruppert", "lemma-3.2.5", Disc::Closed);
  const CheckResult e = check(eq, "lemma-3.2.5");
  // At (b)'s equality the enclosures cannot tell the sides apart; every point is an exact
  // midpoint, so the squared comparison is decided in rationals: equal, so it holds.
  EXPECT_EQ(e.verdict, Verdict::Holds) << e.summary << e.details.dump(1);
  EXPECT_EQ(e.details.at("on_circle").get<int>(), 1);
  EXPECT_GT(e.details.at("b_lower_decided_in_rationals").get<int>(), 0);
  EXPECT_EQ(e.details.at("within_rounding").get<int>(), 0);
  EXPECT_EQ(case_violations(e, 0) + case_violations(e, 1), 0);
  const Report inside = verify_triangle(lemma_336_run(false), "ruppert", "events", Disc::Closed);
  expect_holds(inside, "lemma-3.2.5");
  EXPECT_NEAR(case_value(check(inside, "lemma-3.2.5"), 0, "empirical_constant"), std::sqrt(0.5), 1e-12);
}

// ---- Lemma 3.3.6 -----------------------------------------------------------------------------

// Both of Lemma 3.3.6's inequalities at equality, exactly: x = (0,0), y = (5,0), z = (4,3), so
// cos theta = 4/5 and |x - y| = |x - z| = 5 (Assumption 3.3.3: equal lengths). q = (2, 1.5), the
// midpoint of xz (r_q = 5/2), encroaches xy (|q - (2.5, 0)|^2 = 2.5 < 6.25) and xy's midpoint
// p = (2.5, 0) has r_p = 5/2 = r_q and |p - q|^2 = 5/2 = 2 r_q^2 (1 - cos theta) = 4 r_q^2
// sin^2(theta/2): the symmetric configuration, where both sides are equal.
TriangleRun lemma_336_equality_run() {
  TriangleRun r;
  r.input.points = {{0, 0}, {5, 0}, {4, 3}};
  r.input.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  r.input.first_index = 0;
  r.lines = input_lines(r.input);
  // A circumcenter (2.2, 1.2) inside the discs of zx and xy (it lists both) yields to zx's midpoint.
  r.lines.push_back({{"step", 3}, {"kind", "rejected"}, {"x", 2.2}, {"y", 1.2}, {"triangle", {0, 1, 2}},
                     {"circumradius", 2.5}, {"short_edge", {1, 2}}, {"min_angle_deg", 36.87},
                     {"encroached", json::array({json::array({2, 0}), json::array({0, 1})})}, {"reason", "encroaches"}});
  r.lines.push_back({{"step", 4}, {"kind", "midpoint"}, {"id", 3}, {"x", 2.0}, {"y", 1.5}, {"input_segment", 2},
                     {"subsegment", {2, 0}}, {"radius", 2.5}, {"cause", "yield"}, {"yield_to_step", 3},
                     {"nearest", 0}, {"nearest_distance", 2.5}});
  r.lines.push_back({{"step", 5}, {"kind", "midpoint"}, {"id", 4}, {"x", 2.5}, {"y", 0.0}, {"input_segment", 0},
                     {"subsegment", {0, 1}}, {"radius", 2.5}, {"cause", "encroached"}, {"encroached_by", 3},
                     {"nearest", 3}, {"nearest_distance", std::sqrt(2.5)}});
  r.mesh.points = {{0, 0}, {5, 0}, {4, 3}, {2, 1.5}, {2.5, 0}};
  r.mesh.triangles = {{{0, 4, 3}}, {{4, 1, 2}}, {{4, 2, 3}}};
  r.mesh.first_index = 0;
  return r;
}

TEST(EventChecksBounds, Lemma336FailsAloneBelowTwoRqSinHalfThetaAndHoldsAtIt) {
  expect_fails_alone(verify_triangle(lemma_336_run(true), "ruppert", "events"), "lemma-3.3.6");
  const Report r = verify_triangle(lemma_336_equality_run(), "ruppert", "events");
  expect_holds(r, "lemma-3.3.6");
  const CheckResult c = check(r, "lemma-3.3.6");
  EXPECT_EQ(c.details.at("events_checked").get<int>(), 2);
  EXPECT_DOUBLE_EQ(case_value(c, 0, "empirical_constant"), 1.0);  // r_q / r_p = 1
  EXPECT_NEAR(case_value(c, 1, "empirical_constant"), 1.0, 1e-15);  // 2 r_q sin(theta/2) / |p - q|
  EXPECT_EQ(c.details.at("rounded_midpoints").at("events").get<int>(), 0);
}

// Lemma 3.3.6 is about exact midpoints: the same violating split at (1 - 2^-20, 0) instead of
// (1, 0) -- on [x, p], its radius still 1, but not the exact midpoint -- is outside the lemma:
// counted among `rounded_midpoints` (with "the inequalities would fail"), not decided, not a
// failure; the exact event before it (q -> (2, 0)) is still decided and holds.
TEST(EventChecksBounds, Lemma336LeavesARoundedMidpointOutsideCountedAndNotAFailure) {
  TriangleRun run = lemma_336_run(true);
  const double x = 1 - std::ldexp(1.0, -20);
  run.lines.back()["x"] = x;
  run.lines.back()["nearest_distance"] = x;  // (0, 0), nearer than q = (1, 1)
  run.mesh.points.back().x = x;
  const Report r = verify_triangle(run, "ruppert", "events");
  EXPECT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult c = check(r, "lemma-3.3.6");
  EXPECT_EQ(c.verdict, Verdict::Holds) << c.summary << c.details.dump(1);
  EXPECT_EQ(c.details.at("rounded_midpoints").at("events").get<int>(), 1);
  EXPECT_EQ(c.details.at("rounded_midpoints").at("of_which_the_inequalities_would_fail").get<int>(), 1);
  EXPECT_EQ(c.details.at("events_checked").get<int>(), 2);  // the exact event only, two inequalities
  EXPECT_TRUE(failing_event_checks(r).empty()) << ::testing::PrintToString(failing_event_checks(r));
}

// ---- Lemma 2.5.4 -----------------------------------------------------------------------------

// Lemma 2.5.4's second case, lfs(p) <= (1 + sqrt2 C2)|p - q| for a midpoint and its nearest
// q = (0, 0) at distance r: C2 is about 2.3e4 at kappa = 20.7 on the square, so the dyadic
// boundary is where lfs(p)/|p - q| = 2^k - 1 passes it: 2^15 - 1 = 32767 holds against
// 1 + sqrt2 C2 = 33368, and k = 16 fails.
TEST(EventChecksBounds, Lemma254FailsAloneWhenTheMidpointCreepsPastItsConstantAndHoldsOneHalvingBefore) {
  const auto run = [](int k) { return verify(corner_run(k, Prefix::None, true), "ruppert"); };
  const int k = dyadic_boundary("lemma-2.5.4", run);
  ASSERT_GT(k, 1);
  expect_fails_alone(run(k), "lemma-2.5.4");
  expect_holds(run(k - 1), "lemma-2.5.4");
}

// ---- Lemma 5.3.3 -----------------------------------------------------------------------------

// The tall triangle (0,0), (1,0), (0.5,5) (apex angle 2 atan(1/10) = 11.42 degrees, opposite the
// unit edge) and an attempt for it.
Pslg tall_triangle() {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0.5, 5}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  g.first_index = 0;
  return g;
}
Report tall_attempt(double y, double kappa_hat_deg) {
  const Pslg g = tall_triangle();
  std::vector<json> lines = input_lines(g);
  lines.push_back({{"step", 3}, {"kind", "rejected"}, {"x", 0.5}, {"y", y}, {"triangle", {0, 1, 2}},
                   {"circumradius", 2.525}, {"short_edge", {0, 1}}, {"min_angle_deg", 11.42},
                   // (0.5, 0.3) is in the bottom side's disc; (0.5, 2.475) in both slanted sides'.
                   {"encroached", y < 1 ? json::array({json::array({0, 1})})
                                        : json::array({json::array({1, 2}), json::array({2, 0})})},
                   {"reason", "encroaches"}});
  TriMesh m;
  m.points = g.points;
  m.triangles = {{{0, 1, 2}}};
  m.first_index = 0;
  return verify_log(g, m, lines, "adaptive", {"events"}, kappa_hat_deg);
}

// Lemma 5.3.3's link r_0 < 2 r_1 sin kappa-hat: for an attempt at its triangle's true
// circumcenter, r_0 = 2 r_1 sin(angle) (the law of sines), so the link's bound is exactly the
// attack's condition angle < kappa-hat. An attempt logged at (0.5, 0.3) (r_1 = 0.583) fails it
// alone. At the true circumcenter (0.5, 2.475) (r_1 = 2.525) and kappa-hat = 11.4212 degrees,
// just above the apex angle 11.42118: the ratio r_0 / (2 r_1 sin kappa-hat) is 1 - 2e-6, the
// nearest decided case on the holding side (equality, angle = kappa-hat, is no attack at all).
TEST(EventChecksBounds, Lemma533FailsAloneForAFalseCircumcenterAndHoldsWithKappaHatJustAboveTheAngle) {
  expect_fails_alone(tall_attempt(0.3, 20), "lemma-5.3.3");
  const Report r = tall_attempt(2.475, 11.4212);
  expect_holds(r, "lemma-5.3.3");
  const CheckResult c = check(r, "lemma-5.3.3");
  EXPECT_EQ(c.details.at("attacks").at("attacked_for_an_angle").get<int>(), 1);
  EXPECT_GT(case_value(c, 0, "empirical_constant"), 1 - 1e-5);
  EXPECT_LT(case_value(c, 0, "empirical_constant"), 1);
}

// ---- Corollary 5.3.4 -------------------------------------------------------------------------

// Corollary 5.3.4 fails alone for a yield from a circumcircle that is not empty (the far short
// edge (0.5,4)-(0.5,5): r_1 = 3.81 > sqrt2 r_p, hand-made as in test_event_checks). The nearest
// holding case: the tall triangle's true circumcenter yielding to its right side's midpoint
// (0.75, 2.5), r_1 = 2.525 <= sqrt2 r_p = 3.55; the bound r_{l-1} = sqrt2 r_p itself is irrational
// against a dyadic r_p and is not met exactly by any dyadic log of this shape.
Report corollary_534_run(bool empty_circumcircle) {
  Pslg g = tall_triangle();
  if (!empty_circumcircle) g.points.push_back({0.5, 4});
  std::vector<json> lines = input_lines(g);
  const std::uint64_t s = lines.size();
  if (empty_circumcircle) {
    const double y = 2.475;
    lines.push_back({{"step", s}, {"kind", "rejected"}, {"x", 0.5}, {"y", y}, {"triangle", {0, 1, 2}},
                     {"circumradius", std::sqrt(0.25 + y * y)}, {"short_edge", {0, 1}}, {"min_angle_deg", 11.4},
                     {"encroached", json::array({json::array({1, 2}), json::array({2, 0})})},
                     {"reason", "encroaches"}});
    lines.push_back({{"step", s + 1}, {"kind", "midpoint"}, {"id", 3}, {"x", 0.75}, {"y", 2.5}, {"input_segment", 1},
                     {"subsegment", {1, 2}}, {"radius", std::sqrt(6.3125)}, {"cause", "yield"}, {"yield_to_step", s},
                     {"nearest", 1}, {"nearest_distance", std::sqrt(6.3125)}});
  } else {
    lines.push_back({{"step", s}, {"kind", "rejected"}, {"x", 0.75}, {"y", 0.2}, {"triangle", {0, 2, 3}},
                     {"circumradius", 3.8}, {"short_edge", {2, 3}}, {"min_angle_deg", 15.0},
                     {"encroached", json::array({json::array({0, 1})})}, {"reason", "encroaches"}});
    lines.push_back({{"step", s + 1}, {"kind", "midpoint"}, {"id", 4}, {"x", 0.5}, {"y", 0.0}, {"input_segment", 0},
                     {"subsegment", {0, 1}}, {"radius", 0.5}, {"cause", "yield"}, {"yield_to_step", s},
                     {"nearest", 0}, {"nearest_distance", 0.5}});
  }
  TriMesh m;
  m.first_index = 0;
  if (empty_circumcircle) {
    m.points = {{0, 0}, {1, 0}, {0.5, 5}, {0.75, 2.5}};
    m.triangles = {{{0, 1, 3}}, {{0, 3, 2}}};
  } else {
    m.points = {{0, 0}, {1, 0}, {0.5, 5}, {0.5, 4}, {0.5, 0}};
    m.triangles = {{{0, 4, 3}}, {{4, 1, 3}}, {{1, 2, 3}}, {{2, 0, 3}}};
  }
  return verify_log(g, m, lines, "adaptive", {"events"});
}

TEST(EventChecksBounds, Corollary534FailsAloneForAYieldFromAFarShortEdgeAndHoldsForATrueOne) {
  expect_fails_alone(corollary_534_run(false), "corollary-5.3.4");
  const Report r = corollary_534_run(true);
  expect_holds(r, "corollary-5.3.4");
  EXPECT_EQ(check(r, "corollary-5.3.4").details.at("yielded_midpoints").get<int>(), 1);
}

// ---- Lemma 5.4.3 and Theorem 5.4.4 -----------------------------------------------------------

// Lemma 5.4.3, lfs(p) <= mu r (mu = 8 eta = 43.8 at theta* = 90, kappa-hat = 20): the corner
// halvings' dyadic boundary. Theorem 5.4.4's case lfs(p) <= mu |p - q| for the nearest q -- here
// (0, 0), at distance r -- is the same inequality with the same mu on these midpoints, so it
// fails with it (the round attempts' circumradii, read as the distance to (1, 0), are about 1:
// the circumcenter case holds).
TEST(EventChecksBounds, Lemma543FailsWithTheorem544AtTheCornerAndHoldsOneHalvingBefore) {
  const auto run = [](int k) { return verify(corner_run(k, Prefix::None, true), "adaptive"); };
  const int k = dyadic_boundary("lemma-5.4.3", run);
  ASSERT_GT(k, 1);
  expect_fails_alone(run(k), "lemma-5.4.3", {"theorem-5.4.4"});
  expect_holds(run(k - 1), "lemma-5.4.3");
  // lfs(p)/r = 2^(k-1) - 1, read from the lower end of lfs's enclosure.
  EXPECT_NEAR(case_value(check(run(k - 1), "lemma-5.4.3"), 0, "empirical_constant"), std::ldexp(1.0, k - 1) - 1, 1e-9);
}

// Theorem 5.4.4 alone: its circumcenter case lfs(p) <= C r at with_close_attempt's attempt
// (ratio about 723 > C = 31.6), on one halving that holds Lemma 5.4.3 (lfs/r = 1). At the bound,
// the corner halvings one before Lemma 5.4.3's boundary hold the theorem too (same mu).
// The circumcenter case of Theorems 5.4.4 and 6.1.5 (one shape, two prefixes and engines): a
// close attempt fails the theorem alone on one halving; the halvings one before the dyadic
// boundary hold it.
void circumcenter_case_fails_alone_and_holds_before_the_boundary(Prefix prefix, const std::string& engine,
                                                                 const std::string& theorem) {
  expect_fails_alone(verify(with_close_attempt(corner_run(1, prefix, true)), engine), theorem);
  const auto run = [&](int k) { return verify(corner_run(k, prefix, true), engine); };
  const int k = dyadic_boundary(theorem, run);
  ASSERT_GT(k, 1);
  expect_holds(run(k - 1), theorem);
}

TEST(EventChecksBounds, Theorem544FailsAloneForACircumcenterFarTooCloseToItsCornerAndHoldsBeforeTheBoundary) {
  circumcenter_case_fails_alone_and_holds_before_the_boundary(Prefix::None, "adaptive", "theorem-5.4.4");
}

// ---- Lemmas 5.7.1 and 5.7.2 ------------------------------------------------------------------

// After the bottom side's augmentation (0.25, 0.75): lfs(p) <= mu r with mu = (2 gamma + 1)(eta +
// 3 eta) and gamma = 4 for both lemmas (5.7.1's |S|/|S'| exactly; 5.7.2's lfs(x)/|S'| = 4 from
// the upper end of an enclosure): the same inequality, so they fail together.
TEST(EventChecksBounds, Lemma571And572FailTogetherAfterAnAugmentationAndHoldOneHalvingBefore) {
  const auto run = [](int k) { return verify(corner_run(k, Prefix::Augment, true), "adaptive"); };
  const int k = dyadic_boundary("lemma-5.7.1", run);
  ASSERT_GT(k, 1);
  EXPECT_EQ(dyadic_boundary("lemma-5.7.2", run), k);
  expect_fails_alone(run(k), "lemma-5.7.1", {"lemma-5.7.2"});
  expect_holds(run(k - 1), "lemma-5.7.1");
  expect_holds(run(k - 1), "lemma-5.7.2");
}

// ---- Claim 6.1.2 -----------------------------------------------------------------------------

// Claim 6.1.2 has no constant to fail: the thesis states no gamma for concentric shells, so the
// check measures lfs(p)/r at every off-center point (the gamma the run implies) without a
// verdict, on every log -- here lfs(0.25, 0)/0.25 = 3 and lfs(0.75, 0)/0.25 = 3.
TEST(EventChecksBounds, Claim612CannotFailItHasNoConstantAndMeasuresTheImpliedGamma) {
  const Report r = verify(corner_run(1, Prefix::OffCenter, true), "adaptive-shells");
  const CheckResult c = check(r, "claim-6.1.2");
  EXPECT_EQ(c.verdict, Verdict::Measured) << c.summary;
  EXPECT_EQ(c.details.at("measured_without_hypothesis").at("events").get<int>(), 2);
  EXPECT_NEAR(c.details.at("measured_without_hypothesis").at("implied_gamma").get<double>(), 3, 1e-12);
  EXPECT_TRUE(failing_event_checks(r).empty()) << ::testing::PrintToString(failing_event_checks(r));
}

// ---- Lemma 6.1.4 and Theorem 6.1.5 -----------------------------------------------------------

// After two off-center splits at 0.25 and 0.75: Lemma 6.1.4's lfs(p) <= mu r at the midpoints and
// Theorem 6.1.5's lfs(p) <= mu |p - q| for their nearest q = (0, 0) at distance r are the same
// inequality (same mu, section_6_1_constants), so they fail together at the dyadic boundary.
TEST(EventChecksBounds, Lemma614FailsWithTheorem615AtTheCornerAndHoldsOneHalvingBefore) {
  const auto run = [](int k) { return verify(corner_run(k, Prefix::OffCenter, true), "adaptive-shells"); };
  const int k = dyadic_boundary("lemma-6.1.4", run);
  ASSERT_GT(k, 1);
  expect_fails_alone(run(k), "lemma-6.1.4", {"theorem-6.1.5"});
  expect_holds(run(k - 1), "lemma-6.1.4");
}

// Theorem 6.1.5 alone: its circumcenter case (ratio about 723 > C = 1 + 2 sin 20 (1 + mu) = 136)
// on one halving after the off-center splits, where Lemma 6.1.4 holds (ratios 7 and 3).
TEST(EventChecksBounds, Theorem615FailsAloneForACircumcenterFarTooCloseToItsCornerAndHoldsBeforeTheBoundary) {
  circumcenter_case_fails_alone_and_holds_before_the_boundary(Prefix::OffCenter, "adaptive-shells", "theorem-6.1.5");
}

// ---- Theorem 6.2.3 ---------------------------------------------------------------------------

// Theorem 6.2.3 (miller, midpoint splits): its second case lfs(p) <= mu |p - q| for the nearest
// visible q = (0, 0). On a miller run no other per-event check decides but Claim 2.3.1, which
// holds, so it fails alone at the dyadic boundary and holds one halving before.
TEST(EventChecksBounds, Theorem623FailsAloneWhenTheMidpointCreepsPastMuAndHoldsOneHalvingBefore) {
  const auto run = [](int k) { return verify(corner_run(k, Prefix::None, true), "miller"); };
  const int k = dyadic_boundary("theorem-6.2.3", run);
  ASSERT_GT(k, 1);
  expect_fails_alone(run(k), "theorem-6.2.3");
  expect_holds(run(k - 1), "theorem-6.2.3");
}

// ---- the output checks' exact hypotheses: split points on their segments ---------------------

// A conforming Delaunay mesh of the triangle x = (0,0), U = (8,2), V = (8,-2) (theta = 2 atan(1/4)
// = 28.07 degrees at x; arctan(sin theta / (2 - cos theta)) = 22.83): split points p = (2, 0.5) on
// xU and q = (2, -0.5) on xV (exactly on their segments: 8 * 0.5 = 2 * 2), and r = (8, 0) on UV.
// The corner at r of the triangle p q r is 2 atan(0.5 / 6) = 9.53 degrees, opposite p and q: below
// both kappa-hat and the arctan bound -- Lemma 5.5.3's case (b) broken, and Corollary 5.6.1's
// alpha = min{kappa-hat, 22.83}. Every other angle is at least 18.8 degrees. `p_y`: p's ordinate
// (0.5 exactly on xU; one ulp above it, a split point rounded off its segment).
struct KiteMesh {
  Pslg input;
  TriMesh mesh;
};
KiteMesh kite(double p_y) {
  KiteMesh k;
  k.input.points = {{0, 0}, {8, 2}, {8, -2}};
  k.input.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  k.input.first_index = 0;
  k.mesh.points = {{0, 0}, {8, 2}, {8, -2}, {2, p_y}, {2, -0.5}, {8, 0}};
  k.mesh.triangles = {{{0, 4, 3}}, {{3, 4, 5}}, {{3, 5, 1}}, {{4, 2, 5}}};
  k.mesh.first_index = 0;
  return k;
}
Report verify_kite(const KiteMesh& k, const std::string& theorem, double kappa_hat_deg) {
  Options o;
  o.theorems = {theorem};
  o.kappa_hat_deg = kappa_hat_deg;
  o.engine = "adaptive-shells";  // Corollary 6.1.6 (Assumption 2.2.1) states Corollary 5.6.1's bounds
  return drlab::verify::verify_mesh(k.input, k.mesh, o);
}

// Lemma 5.5.3 case (b): at kappa-hat = 15 degrees only the corner at r (9.53) is at most kappa-hat,
// opposite two split points exactly on adjoining segments, and below the arctan bound: FAILS. With
// p one ulp off its segment the same corner is outside the lemma (its proof places p and q on
// their segments): counted in below_bound_off_segment, not a failure; and the mesh is then not
// exactly conforming (mesh: chains exact), so the whole check is measured, its would-be verdict
// (holds) kept in details.verdict_if_applicable.
TEST(EventChecksBounds, Lemma553FailsCaseBOnSegmentAndLeavesASplitPointRoundedOffItsSegmentOut) {
  const Report on = verify_kite(kite(0.5), "lemma-5.5.3", 15);
  for (const char* basic : {"complex", "delaunay", "conformality", "holes"}) {
    ASSERT_TRUE(check(on, basic).passed) << basic << ": " << check(on, basic).summary;
  }
  const CheckResult c = check(on, "lemma-5.5.3");
  EXPECT_EQ(c.verdict, Verdict::Fails) << c.summary << c.details.dump(1);
  EXPECT_EQ(c.details.at("angles_at_most_kappa_hat").get<int>(), 1);
  EXPECT_EQ(c.details.at("failures").get<int>(), 1);
  EXPECT_EQ(c.details.at("below_bound_off_segment").get<int>(), 0);
  EXPECT_EQ(c.witness.at("corner").at("vertex").get<int>(), 5);
  const Report off = verify_kite(kite(std::nextafter(0.5, 1.0)), "lemma-5.5.3", 15);
  ASSERT_TRUE(check(off, "conformality").passed) << check(off, "conformality").summary;
  const CheckResult o = check(off, "lemma-5.5.3");
  EXPECT_EQ(o.verdict, Verdict::Measured) << o.summary << o.details.dump(1);
  EXPECT_EQ(o.unmet.hypothesis, "mesh: chains exact");
  EXPECT_EQ(o.details.at("chain_vertices_off_segment").get<int>(), 1);
  EXPECT_EQ(o.details.at("verdict_if_applicable"), "holds");
  EXPECT_EQ(o.details.at("failures").get<int>(), 0);
  EXPECT_EQ(o.details.at("below_bound_off_segment").get<int>(), 1);
}

// Corollary 5.6.1's lower bound alpha = min{15, 22.83} = 15 degrees on the same mesh (kappa-hat 15:
// the corners at p and q of 18.8 degrees opposite U or V, input vertices, stay above it): the 9.53
// degree corner opposite two split points exactly on their segments is below alpha (FAILS); with
// p one ulp off its segment it is outside the corollary, counted in below_min_off_segment.
TEST(EventChecksBounds, Corollary561AnglesLeavesACornerOppositeASplitPointOffItsSegmentOut) {
  const CheckResult on = check(verify_kite(kite(0.5), "corollary-5.6.1-angles", 15), "corollary-5.6.1-angles");
  EXPECT_EQ(on.verdict, Verdict::Fails) << on.summary << on.details.dump(1);
  EXPECT_EQ(on.details.at("below_min").get<int>(), 1);
  EXPECT_EQ(on.details.at("below_min_off_segment").get<int>(), 0);
  const CheckResult off =
      check(verify_kite(kite(std::nextafter(0.5, 1.0)), "corollary-5.6.1-angles", 15), "corollary-5.6.1-angles");
  EXPECT_NE(off.verdict, Verdict::Fails) << off.summary << off.details.dump(1);
  EXPECT_EQ(off.details.at("below_min").get<int>(), 0);
  EXPECT_EQ(off.details.at("below_min_off_segment").get<int>(), 1);
}

}  // namespace
