// Issue #12: the verifier's replay of an event log (verify/events/event_replay.h) and the per-event
// grading checks on it (verify/events/event_checks.h). Hand-made logs on the unit square break one
// claim each and must fail exactly the matching part or check; the shipped engines' own logs
// must replay without a false claim and pass every applicable check.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/engines/domain.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/corpus.h"
#include "generators/params.h"
#include "generators/registry.h"
#include "tests/verify/engine_runs.h"
#include "tests/verify/hand_logs.h"
#include "verify/events/event_checks.h"
#include "verify/events/event_log.h"
#include "verify/hypotheses/hypotheses.h"
#include "verify/verify.h"
#include "verify/report/verify_cli.h"
#include "verify/report/reproducer.h"
#include "engine/core/io.h"
#include <filesystem>
#include <fstream>

namespace {

using namespace drlab::verify::testing;  // the hand-made logs and their names (tests/verify/hand_logs.h)

// Section 6.2's visibility: the open segment pq against the closed segment ab, exactly.
TEST(EventReplay, OpenSegmentMeetsCountsCrossingsAndTouchingInsideButNotAtItsEnds) {
  using drlab::verify::open_segment_meets;
  const Point2 p{0, 0}, q{2, 0};
  EXPECT_TRUE(open_segment_meets(p, q, {1, -1}, {1, 1}));     // a proper crossing
  EXPECT_TRUE(open_segment_meets(p, q, {1, 0}, {1, 1}));      // ab's endpoint inside pq
  EXPECT_FALSE(open_segment_meets(p, q, {0, 0}, {0, 1}));     // touching at p only
  EXPECT_FALSE(open_segment_meets(p, q, {2, -1}, {2, 1}));    // through q only
  EXPECT_FALSE(open_segment_meets(p, q, {3, -1}, {3, 1}));    // beyond q
  EXPECT_FALSE(open_segment_meets(p, q, {1, 1e-300}, {1, 1}));  // just above pq
  EXPECT_TRUE(open_segment_meets(p, q, {1.5, 0}, {3, 0}));    // collinear overlap
  EXPECT_FALSE(open_segment_meets(p, q, {2, 0}, {3, 0}));     // collinear, meeting at q only
  EXPECT_TRUE(open_segment_meets(p, q, {-1, 0}, {3, 0}));     // collinear, covering pq
  EXPECT_FALSE(open_segment_meets({0, 0}, {0, 2}, {0, 3}, {0, 4}));  // vertical, disjoint
}

// A miller log on the unit square with a slit y = 0.2, x in [0.1, 0.9]: a circumcenter above
// the slit at (0.5, 0.25) is committed, then it encroaches the bottom side, whose midpoint
// (0.5, 0) it is nearest to -- but the slit hides it. The nearest visible point is the slit's
// endpoint (0.1, 0.2) (the smaller id of two at sqrt(0.2)); engines other than miller get no
// visible nearest points.
TEST(EventReplay, AMillerMidpointsNearestVisiblePointIsNotTheOneBehindTheSlitNorIsItsEncroacher) {
  HandRun run;
  run.input.points.push_back({0.1, 0.2});
  run.input.points.push_back({0.9, 0.2});
  run.input.segments.push_back({4, 5, 0});
  std::uint64_t step = 0;
  for (Index i = 0; i < 6; ++i) {
    const Point2& v = run.input.points[i];
    run.lines.push_back({{"step", step++}, {"kind", "input"}, {"id", i}, {"x", v.x}, {"y", v.y}});
  }
  const Point2 c{0.5, 0.25};
  run.lines.push_back({{"step", step++}, {"kind", "circumcenter"}, {"id", 6}, {"x", c.x}, {"y", c.y},
                       {"triangle", {4, 5, 2}}, {"circumradius", dist(c, run.input.points[4])},
                       {"short_edge", {5, 2}}, {"min_angle_deg", 10.0}, {"encroached", json::array()},
                       {"nearest", 4}, {"nearest_distance", dist(c, run.input.points[4])}});
  run.lines.push_back({{"step", step++}, {"kind", "midpoint"}, {"id", 7}, {"x", 0.5}, {"y", 0.0}, {"input_segment", 0},
                       {"subsegment", {0, 1}}, {"radius", 0.5}, {"cause", "encroached"}, {"encroached_by", 6},
                       {"nearest", 6}, {"nearest_distance", 0.25}});
  run.mesh.points = run.input.points;
  run.mesh.points.push_back(c);
  run.mesh.points.push_back({0.5, 0});
  run.mesh.first_index = 0;
  const EventLog log = drlab::verify::parse_event_log(run.text(), "slit.jsonl");
  Options o;
  o.engine = "miller";
  const drlab::verify::EventReplay miller = drlab::verify::replay_event_log(run.input, run.mesh, log, o);
  ASSERT_EQ(miller.events.size(), 8u);
  const drlab::verify::ReplayedEvent& m = miller.events[7];
  EXPECT_EQ(m.nearest, 6u);
  EXPECT_EQ(m.nearest_visible, 4u);
  EXPECT_EQ(m.nearest_visible_unprovoking, 4u);
  EXPECT_NEAR(std::sqrt(m.visible_d2.hi), std::sqrt(0.2), 1e-12);
  // The split claims c encroached the bottom side; c is in its disc but the slit hides the side
  // from it, so (CONFORMALITY') of section 6.2 would not split it: a false claim of a miller log.
  EXPECT_FALSE(part_passed(miller.check, "encroached_by")) << miller.check.details.dump(1);
  o.engine = "adaptive";
  const drlab::verify::EventReplay adaptive = drlab::verify::replay_event_log(run.input, run.mesh, log, o);
  EXPECT_EQ(adaptive.events[7].nearest_visible, drlab::kNoIndex);
  EXPECT_EQ(adaptive.events[7].nearest, 6u);
  // (CONFORMALITY) of the engines that yield counts every committed point.
  EXPECT_TRUE(part_passed(adaptive.check, "encroached_by")) << adaptive.check.details.dump(1);
  // Moved below the slit, to (0.5, 0.1), c sees all of the bottom side.
  HandRun seen = run;
  const Point2 below{0.5, 0.1};
  seen.lines[6]["y"] = below.y;
  seen.lines[6]["circumradius"] = dist(below, run.input.points[4]);
  seen.lines[6]["nearest_distance"] = dist(below, run.input.points[4]);
  seen.lines[7]["nearest_distance"] = dist(below, {0.5, 0});
  seen.mesh.points[6] = below;
  const EventLog seen_log = drlab::verify::parse_event_log(seen.text(), "slit-seen.jsonl");
  o.engine = "miller";
  const drlab::verify::EventReplay visible = drlab::verify::replay_event_log(seen.input, seen.mesh, seen_log, o);
  EXPECT_TRUE(part_passed(visible.check, "encroached_by")) << visible.check.details.dump(1);
}

TEST(EventReplay, AHandMadeRunsFakeCircumcentersFailTheRederivedPartsOnly) {
  const Report r = verify(corner_run(3), "adaptive");
  const CheckResult& replay = check(r, "event-replay");
  // Its "circumcenters" are points inside the disc of the piece at the corner, not the
  // circumcenters of the triangles they name: the replay says so (issue #22 req 1).
  EXPECT_EQ(replay.verdict, drlab::verify::Verdict::Fails);
  EXPECT_TRUE(part_passed(replay, "ids"));
  EXPECT_FALSE(part_passed(replay, "circumcenter")) << replay.details.dump(1);
  EXPECT_TRUE(consistency_failures(replay).empty()) << replay.details.dump(1);
  EXPECT_EQ(replay.details.at("events").get<int>(), 4 + 2 * 3);
  EXPECT_TRUE(check(r, "complex").passed) << check(r, "complex").summary;
}

// The default gate (issue #22 req 1): the same hand-made run that breaks Lemma 2.5.4 with the
// gate off (Lemma254FailsWhenAMidpointIsFarTooCloseToItsNearestPoint) gives it no verdict with
// the gate on, because its circumcenters are not its triangles'. The check names the replay's
// part that failed instead of failing for the wrong reason.
TEST(EventReplay, AFalseLogGivesTheGradingChecksNoVerdict) {
  const HandRun run = corner_run(20);
  static EventLog log;
  log = drlab::verify::parse_event_log(run.text(), "hand.jsonl");
  Options o;
  o.events = &log;
  o.engine = "ruppert";
  o.theorems = {"events"};
  o.kappa_deg = 20.7;
  o.kappa_hat_deg = 20;
  const Report r = drlab::verify::verify_mesh(run.input, run.mesh, o);
  EXPECT_EQ(check(r, "event-replay").verdict, drlab::verify::Verdict::Fails);
  std::size_t gated = 0;
  for (const CheckResult& c : r.checks) {
    if (c.name == "event-replay") continue;
    if (!c.details.contains("theorem") || c.unmet.hypothesis.empty()) continue;
    EXPECT_NE(c.verdict, drlab::verify::Verdict::Fails) << c.name << ": " << c.summary;
    if (c.unmet.hypothesis != "event log") continue;
    ++gated;
    EXPECT_EQ(c.verdict, drlab::verify::Verdict::NotApplicable) << c.name;
    EXPECT_NE(c.unmet.requires_.find("part circumcenter"), std::string::npos) << c.unmet.requires_;
  }
  const CheckResult lemma = check(r, "lemma-2.5.4");
  EXPECT_EQ(lemma.verdict, drlab::verify::Verdict::NotApplicable) << lemma.summary;
  EXPECT_EQ(lemma.unmet.hypothesis, "event log");
  EXPECT_GE(gated, 10u);
}

TEST(EventReplay, AWrongNearestPointFailsTheNearestPartOnly) {
  HandRun run = corner_run(3);
  run.lines[5]["nearest"] = 1;  // the first midpoint (0.5, 0): (0,0) and (1,0) tie, 0 is logged
  const CheckResult& replay = check(verify(run, "adaptive"), "event-replay");
  EXPECT_FALSE(replay.passed);
  EXPECT_EQ(consistency_failures(replay), std::vector<std::string>{"nearest"});
}

TEST(EventReplay, AFakeEncroachmentClaimFailsExactlyThatPart) {
  HandRun run = corner_run(3);
  run.lines[4]["y"] = 0.6;  // the rejected circumcenter (0.5, 0.6) is outside the disc of [0, 1]
  const Report r = verify(run, "adaptive");
  const CheckResult& replay = check(r, "event-replay");
  EXPECT_FALSE(replay.passed);
  EXPECT_EQ(consistency_failures(replay), std::vector<std::string>{"rejected_encroaches"});
  // With a false claim in the log, the grading checks say nothing (and say why).
  EXPECT_FALSE(applicable(check(r, "lemma-5.4.3")));
  EXPECT_TRUE(check(r, "lemma-5.4.3").passed);
}

TEST(EventReplay, AnEncroachingPointOutsideTheDiscFailsExactlyThatPart) {
  HandRun run = corner_run(2);
  // The second split claims (1,1) encroached [0, 4]: it does not.
  run.lines[7]["cause"] = "encroached";
  run.lines[7]["encroached_by"] = 2;
  run.lines[7].erase("yield_to_step");
  EXPECT_EQ(consistency_failures(check(verify(run, "adaptive"), "event-replay")), std::vector<std::string>{"encroached_by"});
  run.lines[7]["encroached_by"] = 5;  // not yet committed
  EXPECT_EQ(consistency_failures(check(verify(run, "adaptive"), "event-replay")), std::vector<std::string>{"encroached_by"});
  run.lines[7]["encroached_by"] = 0;  // (0,0) is on the diametral circle of [0, 4]: closed disc only
  EXPECT_EQ(consistency_failures(check(verify(run, "adaptive"), "event-replay")), std::vector<std::string>{"encroached_by"});
}

TEST(EventReplay, ASplitOfASubsegmentThatIsNotCurrentFails) {
  HandRun run = corner_run(2);
  run.lines[7]["subsegment"] = {0, 1};  // [0, 1] was split at step 5
  EXPECT_FALSE(part_passed(check(verify(run, "adaptive"), "event-replay"), "subsegment"));
}

TEST(EventReplay, AFinalPointSetOtherThanTheMeshsFails) {
  HandRun run = corner_run(2);
  run.mesh.points.back().x *= 1.5;
  EXPECT_EQ(consistency_failures(check(verify(run, "adaptive"), "event-replay")), std::vector<std::string>{"final_set"});
}

TEST(EventReplay, AMalformedLineIsAnInputErrorNamingTheLine) {
  const std::string text = corner_run(1).text() + "{\"step\": 6, \"kind\": \"midpoint\"}\n";
  try {
    (void)drlab::verify::parse_event_log(text, "bad.jsonl");
    FAIL() << "no error";
  } catch (const drlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:7:"), std::string::npos) << e.what();
  }
}

// Issue 26: a log of another input. Its input section has 4 of the L-shape's 8 points, so its
// split points take the ids 4, 5 of the L-shape's input points: the split of [2, 3] made the
// piece [4, 3], the L-shape's segment 3-4, and the replay lost track of that segment's entry
// (a circumcenter in its disc then ended drlab verify by unordered_map::at, exit 3). The
// replay now stops at the input section, one `ids` defect naming the line, and says why.
Pslg l_shape() {
  Pslg g;
  g.points = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0.25, 0.25}, {0.75, 0.5}};
  for (Index i = 0; i < 6; ++i) g.segments.push_back({i, (i + 1) % 6, 0});
  g.segments.push_back({6, 7, 0});
  g.first_index = 0;
  return g;
}
std::string other_inputs_log(const Pslg& g, std::size_t input_points) {
  std::vector<json> lines;
  std::uint64_t step = 0;
  for (Index i = 0; i < input_points; ++i) {
    lines.push_back({{"step", step++}, {"kind", "input"}, {"id", i}, {"x", g.points[i].x}, {"y", g.points[i].y}});
  }
  const auto id = [&] { return static_cast<Index>(step); };
  lines.push_back({{"step", step}, {"kind", "midpoint"}, {"id", id()}, {"x", 1.5}, {"y", 1.0}, {"input_segment", 2},
                   {"subsegment", {2, 3}}, {"radius", 0.5}, {"cause", "encroached"}, {"encroached_by", 0},
                   {"nearest", 3}, {"nearest_distance", 0.5}});
  ++step;
  lines.push_back({{"step", step}, {"kind", "midpoint"}, {"id", id()}, {"x", 1.25}, {"y", 1.0}, {"input_segment", 2},
                   {"subsegment", {id() - 1, 3}}, {"radius", 0.25}, {"cause", "encroached"}, {"encroached_by", 0},
                   {"nearest", 3}, {"nearest_distance", 0.25}});
  ++step;
  lines.push_back({{"step", step}, {"kind", "circumcenter"}, {"id", id()}, {"x", 1.5}, {"y", 1.0}, {"triangle", {0, 1, 2}},
                   {"circumradius", 1.0}, {"short_edge", {0, 1}}, {"min_angle_deg", 10.0}, {"encroached", json::array()},
                   {"nearest", 3}, {"nearest_distance", 0.5}});
  std::string s;
  for (const json& j : lines) s += j.dump() + "\n";
  return s;
}

TEST(EventReplay, ALogOfAnotherInputIsAMismatchOfItsInputSectionNotAnException) {
  const Pslg g = l_shape();
  const EventLog log = drlab::verify::parse_event_log(other_inputs_log(g, 4), "other.jsonl");
  const auto m = drlab::verify::input_section_mismatch(log, g);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->line, 5);  // the first event after the log's 4 input points
  EXPECT_NE(m->message.find("input point 4"), std::string::npos) << m->message;
  TriMesh mesh;
  mesh.points = g.points;
  mesh.first_index = 0;
  Options o;
  o.engine = "ruppert";
  drlab::verify::EventReplay r;
  ASSERT_NO_THROW(r = drlab::verify::replay_event_log(g, mesh, log, o));
  EXPECT_FALSE(r.complete);
  EXPECT_FALSE(r.check.passed);
  // The ids defect, and the final point set undecided (the replay stopped).
  EXPECT_EQ(failed_parts(r.check), (std::vector<std::string>{"ids", "final_set"}));
  // The log of the same run with all 8 input points matches its input section.
  const EventLog whole = drlab::verify::parse_event_log(other_inputs_log(g, 8), "whole.jsonl");
  EXPECT_FALSE(drlab::verify::input_section_mismatch(whole, g).has_value());
}

TEST(EventReplay, TheInputSectionMustBeTheInputsPointsInOrderAndNothingMore) {
  const Pslg g = unit_square();
  const std::string good = corner_run(1).text();
  const auto mismatch_line = [&](const std::string& text) {
    const auto m = drlab::verify::input_section_mismatch(drlab::verify::parse_event_log(text, "t.jsonl"), g);
    return m ? m->line : -1;
  };
  EXPECT_EQ(mismatch_line(good), -1);
  // Another point's coordinates at the third input event.
  HandRun moved = corner_run(1);
  moved.lines[2]["x"] = 0.5;
  EXPECT_EQ(mismatch_line(moved.text()), 3);
  // An input event after the input's four points.
  HandRun extra = corner_run(1);
  extra.lines.push_back({{"step", extra.lines.size()}, {"kind", "input"}, {"id", extra.lines.size() - 1}, {"x", 0.5}, {"y", 0.5}});
  EXPECT_EQ(mismatch_line(extra.text()), static_cast<int>(extra.lines.size()));
  // A log that ends inside the input section (not cut by its budget).
  HandRun short_log = corner_run(1);
  short_log.lines.resize(2);
  EXPECT_EQ(mismatch_line(short_log.text()), 2);
  // ... and one that its size budget cut there: complete as far as it goes.
  EXPECT_EQ(mismatch_line(short_log.text() + "{\"truncated\":true,\"reason\":\"event-log budget\"}\n"), -1);
}

// Theorem 6.2.3 on the same hand-made halvings read as a miller run (midpoint splits): the
// creeping midpoint breaks its second case, lfs(p) <= mu |p - q| for the nearest visible q,
// which is (0, 0) on p's own segment; with section 6.1's off-center points in the log the
// theorem is not about the run, and says so.
TEST(EventChecks, Theorem623HoldsForOneHalvingAndFailsWhenTheMidpointCreepsIntoTheCorner) {
  const CheckResult ok = check(verify(corner_run(1), "miller"), "theorem-6.2.3");
  ASSERT_TRUE(applicable(ok)) << ok.details.dump(1);
  EXPECT_TRUE(ok.passed) << ok.summary;
  EXPECT_FALSE(applicable(check(verify(corner_run(1), "miller"), "theorem-5.4.4")));
  const CheckResult bad = check(verify(corner_run(12), "miller"), "theorem-6.2.3");
  ASSERT_TRUE(applicable(bad));
  EXPECT_FALSE(bad.passed);
  EXPECT_EQ(case_violations(bad, 0), 0);
  EXPECT_GT(case_violations(bad, 1), 0);
  EXPECT_EQ(bad.details.at("cases")[1].at("worst_step").get<int>(), 4 + 2 * 12 - 1);
  EXPECT_GT(case_value(bad, 1, "empirical_constant"), 4000);
  const CheckResult shells = check(verify(corner_run(3, Prefix::OffCenter), "miller"), "theorem-6.2.3");
  EXPECT_FALSE(applicable(shells));
  EXPECT_NE(shells.summary.find("midpoint splitting"), std::string::npos) << shells.summary;
}

TEST(EventChecks, Lemma543HoldsForOneHalvingAndFailsWhenTheMidpointCreepsIntoTheCorner) {
  const CheckResult& ok = check(verify(corner_run(1), "adaptive"), "lemma-5.4.3");
  ASSERT_TRUE(applicable(ok)) << ok.details.dump(1);
  EXPECT_TRUE(ok.passed) << ok.summary;
  const CheckResult& bad = check(verify(corner_run(12), "adaptive"), "lemma-5.4.3");
  ASSERT_TRUE(applicable(bad));
  EXPECT_FALSE(bad.passed);
  // The worst midpoint is the last: x = 2^-12, r = 2^-13, lfs about 1.
  const json& c = bad.details.at("cases")[0];
  EXPECT_GT(c.at("empirical_constant").get<double>(), 4000);
  EXPECT_EQ(c.at("worst_step").get<int>(), 4 + 2 * 12 - 1);
  EXPECT_GT(c.at("violations").get<int>(), 0);
}

// Lemmas 5.7.1 / 5.7.2 after the bottom side's augmentation (0.25, 0.75): the augmented square
// meets Assumption 5.4.1 (the pieces at each corner are 1/4 of the sides they adjoin), its
// bounded-reduction gamma is |S|/|S'| = 1/0.25 = 4 exactly, and the feature-size gamma is at
// least lfs(0,0)/0.25 = 4. One halving of [0, 0.25] (lfs(p)/r = 8) holds; eight (lfs(p)/r about
// 2^10) exceed mu = 9 (eta + 3 eta) = 197 at kappa-hat 20. Lemma 5.4.3 is not about such runs.
TEST(EventChecks, Lemma571And572HoldAfterAnAugmentationAndFailWhenTheMidpointCreepsIntoTheCorner) {
  const Report good = verify(corner_run(1, Prefix::Augment), "adaptive");
  ASSERT_TRUE(consistency_failures(check(good, "event-replay")).empty()) << check(good, "event-replay").details.dump(1);
  const double eta = 1 + std::sqrt(2.0) / (1 - 2 * std::sin(20 * M_PI / 180));
  for (const char* name : {"lemma-5.7.1", "lemma-5.7.2"}) {
    const CheckResult ok = check(good, name);
    ASSERT_TRUE(applicable(ok)) << name << ok.details.dump(1);
    EXPECT_TRUE(ok.passed) << name << ok.summary;
    EXPECT_EQ(ok.details.at("augmenting_points").get<int>(), 2);
    EXPECT_NEAR(ok.details.at("cases")[0].at("empirical_constant").get<double>(), 8 * (1 - 0.125), 1e-9) << name;
  }
  const CheckResult b = check(good, "lemma-5.7.1");
  EXPECT_NEAR(b.details.at("gamma").at("measured").get<double>(), 4, 1e-12);
  EXPECT_NEAR(b.details.at("mu").get<double>(), 9 * (eta + 3 * eta), 1e-9);
  EXPECT_GE(check(good, "lemma-5.7.2").details.at("gamma").at("measured").get<double>(), 4);
  EXPECT_FALSE(applicable(check(good, "lemma-5.4.3")));

  const Report bad = verify(corner_run(8, Prefix::Augment), "adaptive");
  ASSERT_TRUE(consistency_failures(check(bad, "event-replay")).empty());
  for (const char* name : {"lemma-5.7.1", "lemma-5.7.2"}) {
    const CheckResult fails = check(bad, name);
    ASSERT_TRUE(applicable(fails)) << name;
    EXPECT_FALSE(fails.passed) << name;
    const drlab::verify::Recheck re =
        drlab::verify::recheck_reproducer(drlab::verify::make_reproducer(fails, corner_run(8, Prefix::Augment).input, Options{}));
    EXPECT_TRUE(re.violated) << name << re.report.dump();
    // The same result demoted to measured (augmenting points rounded off their segments, say):
    // its violation is no claim that the lemma failed, so no reproducer is written for it.
    CheckResult demoted = fails;
    drlab::verify::demote_to_measured(
        demoted, drlab::verify::Unmet{"augmented: points exact", "every augmenting point exactly on its input segment",
                                      "1 augmenting point(s) off their input segment", nullptr});
    EXPECT_EQ(demoted.verdict, drlab::verify::Verdict::Measured);
    EXPECT_EQ(demoted.details.at("verdict_if_applicable"), "fails");
    EXPECT_FALSE(demoted.details.contains("violation"));
    EXPECT_TRUE(demoted.details.contains("violation_if_applicable"));
    EXPECT_TRUE(drlab::verify::make_reproducer(demoted, corner_run(8, Prefix::Augment).input, Options{}).is_null());
  }
  // Without the augmentation the same halvings are Lemma 5.4.3's business, not these lemmas'.
  EXPECT_FALSE(applicable(check(verify(corner_run(8), "adaptive"), "lemma-5.7.1")));
}

// Lemma 6.1.4 / Theorem 6.1.5 (adaptive-shells) on the same square when the points at 0.25 and
// 0.75 are off-center splits of the imaginary input: its feature-size gamma is lfs(0,0)/0.25 = 4
// (at least; the upper end of the enclosure is used), the final imaginary input meets
// Assumption 5.4.1 (so 6.1.1 holds), and mu = 9 (eta + 3 eta) = 197 at kappa-hat 20. One
// halving holds (midpoint lfs/r = 7, off-center lfs/r = 3); eight halvings break the lemma and
// the theorem's midpoint case. With a non-shell engine neither applies.
TEST(EventChecks, Lemma614AndTheorem615HoldForOffCenterSplitsAndFailWhenTheMidpointCreepsIntoTheCorner) {
  const Report good = verify(corner_run(1, Prefix::OffCenter), "adaptive-shells");
  ASSERT_TRUE(consistency_failures(check(good, "event-replay")).empty()) << check(good, "event-replay").details.dump(1);
  const CheckResult lemma = check(good, "lemma-6.1.4");
  ASSERT_TRUE(applicable(lemma)) << lemma.details.dump(1);
  EXPECT_TRUE(lemma.passed) << lemma.summary;
  EXPECT_EQ(lemma.details.at("imaginary_input").at("off_center_points").get<int>(), 2);
  EXPECT_GE(lemma.details.at("gamma").at("measured").get<double>(), 4);
  EXPECT_LT(lemma.details.at("gamma").at("measured").get<double>(), 4.2);
  EXPECT_NEAR(case_value(lemma, 0, "empirical_constant"), 7, 1e-9);  // the midpoint (0.125, 0)
  EXPECT_NEAR(case_value(lemma, 1, "empirical_constant"), 3, 1e-9);  // both off-center points
  const CheckResult theorem = check(good, "theorem-6.1.5");
  ASSERT_TRUE(applicable(theorem)) << theorem.details.dump(1);
  EXPECT_TRUE(theorem.passed) << theorem.summary;
  EXPECT_EQ(case_violations(theorem, 0), 0);

  const Report bad = verify(corner_run(8, Prefix::OffCenter), "adaptive-shells");
  ASSERT_TRUE(consistency_failures(check(bad, "event-replay")).empty());
  const CheckResult lf = check(bad, "lemma-6.1.4");
  EXPECT_FALSE(lf.passed);
  EXPECT_GT(case_violations(lf, 0), 0);
  EXPECT_EQ(case_violations(lf, 1), 0);
  const CheckResult tf = check(bad, "theorem-6.1.5");
  EXPECT_FALSE(tf.passed);
  EXPECT_GT(case_violations(tf, 2), 0);  // midpoint, q the nearest (the corner, not provoking)
  EXPECT_TRUE(drlab::verify::recheck_reproducer(
                  drlab::verify::make_reproducer(lf, corner_run(8, Prefix::OffCenter).input, Options{}))
                  .violated);
  EXPECT_FALSE(applicable(check(verify(corner_run(8, Prefix::OffCenter), "adaptive"), "lemma-6.1.4")));
}

TEST(EventChecks, Lemma254FailsWhenAMidpointIsFarTooCloseToItsNearestPoint) {
  // The square (θ* = 90°, read as 60°: ρ = 1) at κ = 20.7°, just below arcsin(1/(2√2)) =
  // 20.705°: C₂ is about 2.3e4, so it takes x = 2^-20 (lfs(p)/|p - q| about 1e6) to break it.
  const CheckResult& ok = check(verify(corner_run(1), "ruppert"), "lemma-2.5.4");
  ASSERT_TRUE(applicable(ok)) << ok.details.dump(1);
  EXPECT_TRUE(ok.passed) << ok.summary;
  EXPECT_TRUE(check(verify(corner_run(12), "ruppert"), "lemma-2.5.4").passed);
  const CheckResult& bad = check(verify(corner_run(20), "ruppert"), "lemma-2.5.4");
  EXPECT_FALSE(bad.passed);
  // q = (0,0), an input point: the second case.
  EXPECT_GT(bad.details.at("cases")[1].at("violations").get<int>(), 0);
  EXPECT_EQ(bad.details.at("cases")[0].at("events").get<int>(), 0);
  // The rejected circumcenters are attempts: the third case saw them.
  EXPECT_EQ(bad.details.at("cases")[2].at("events").get<int>(), 20);
}

// At the precision floor a piece can be 2^-1060 of its segment (ping-pong and spiral reach
// k = 1070 in the main job): the ratio is past double's range, and the check must still read
// k, not an overflowed infinity.
TEST(EventChecks, Claim334ReadsPiecesBeyondDoublesExponentRange) {
  const CheckResult deep = check(verify(corner_run(1060), "ruppert", {"claim-3.3.4"}), "claim-3.3.4");
  ASSERT_TRUE(applicable(deep)) << deep.details.dump(1);
  EXPECT_TRUE(deep.passed) << deep.summary;
  EXPECT_EQ(deep.details.at("deepest_k").get<int>(), 1060);
  EXPECT_EQ(deep.details.at("events_checked").get<int>(), 2 * 1060);  // every piece decided exactly
  EXPECT_EQ(deep.details.at("rounded_pieces").at("pieces").get<int>(), 0);
}

TEST(EventChecks, Claim334HoldsExactlyForDyadicHalvingsAndLeavesAnOffMidpointSplitOutside) {
  const CheckResult ok = check(verify(corner_run(6), "ruppert"), "claim-3.3.4");
  ASSERT_TRUE(applicable(ok)) << ok.details.dump(1);
  EXPECT_TRUE(ok.passed) << ok.summary;
  EXPECT_EQ(ok.details.at("events_checked").get<int>(), 12);
  EXPECT_EQ(ok.details.at("rounded_pieces").at("pieces").get<int>(), 0);
  EXPECT_EQ(ok.details.at("deepest_k").get<int>(), 6);
  // The claim as printed ("zero or an integral power of two") already fails here: split i >= 2
  // makes [0, 2^-i] and [2^-i, 2^-(i-1)], each with an endpoint 2^i - 1 piece lengths from
  // y = (1, 0): two pieces for each of the splits 2..6. The integer form the proof uses holds.
  EXPECT_EQ(ok.details.at("printed_form").at("pieces_breaking_it").get<int>(), 10);
  HandRun run = corner_run(1);
  run.lines[5]["x"] = 0.3;  // split [0, 1] at 0.3, not at its midpoint
  run.lines[5]["nearest_distance"] = 0.3;
  run.mesh.points[4].x = 0.3;
  // A split at 0.3 is not an exact midpoint of [0, 1]: its two pieces are outside the claim (an
  // exact decision of its hypothesis), counted apart and not among the decided events -- never
  // a pass by a slack, and not a failure of the claim, which is a theorem about exact midpoints.
  const Report r = verify(run, "ruppert");
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult off = check(r, "claim-3.3.4");
  EXPECT_EQ(off.details.at("rounded_pieces").at("pieces").get<int>(), 2) << off.details.dump(1);
  EXPECT_EQ(off.details.at("events_checked").get<int>(), 0);
}

// Requirement 3: a violation under satisfied hypotheses exits 1 and leaves a reproducer beside
// the report, which `drlab verify --reproducer` re-checks on its own (exactly, from the
// embedded input alone): it confirms the violation, and a reproducer edited to a constant the
// point meets is reported as holding.
TEST(EventChecks, AViolationWritesAReproducerThatReChecksOnItsOwn) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("drlab-repro-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const HandRun run = corner_run(12);
  drlab::write_poly((dir / "in.poly").string(), run.input);
  drlab::write_mesh((dir / "mesh").string(), run.mesh);
  std::ofstream((dir / "events.jsonl").string()) << run.text();
  Options o;
  o.engine = "adaptive";
  o.kappa_hat_deg = 20;
  o.theorems = {"lemma-5.4.3"};
  o.rederived_parts_gate_checks = false;  // a hand-made log: see kRederived
  std::ostringstream log, err;
  const std::string report = (dir / "report.json").string();
  EXPECT_EQ(drlab::verify::run_verify_command((dir / "in.poly").string(), (dir / "mesh").string(), o, report, log,
                                              err, "", (dir / "events.jsonl").string()),
            1)
      << err.str();
  const fs::path repro = dir / "report.lemma-5.4.3.reproducer.json";
  ASSERT_TRUE(fs::exists(repro)) << log.str();
  std::ostringstream log2, err2;
  EXPECT_EQ(drlab::verify::run_reproducer_command(drlab::verify::read_reproducer(repro.string()), "", log2, err2), 1)
      << err2.str();
  EXPECT_NE(log2.str().find("violated, exactly"), std::string::npos) << log2.str();
  json j = json::parse(std::ifstream(repro.string()));
  // The reproducer names the report's own first witness (the event at which the check failed),
  // a midpoint, and its rechecked sides agree with the ones the check computed from the log.
  const json rep = json::parse(std::ifstream(report));
  const json* check = nullptr;
  for (const json& c : rep.at("checks")) {
    if (c.at("name") == "lemma-5.4.3") check = &c;
  }
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(j.at("violation").at("step"), check->at("witness").at("step"));
  EXPECT_EQ(j.at("violation").at("kind"), "midpoint");
  EXPECT_GT(j.at("violation").at("lfs").get<double>(),
            j.at("violation").at("constant").get<double>() * j.at("violation").at("rhs_value").get<double>());
  j["violation"]["constant"] = 1e9;
  std::ofstream((dir / "edited.json").string()) << j.dump();
  std::ostringstream log3, err3;
  EXPECT_EQ(
      drlab::verify::run_reproducer_command(drlab::verify::read_reproducer((dir / "edited.json").string()), "", log3, err3),
      0)
      << err3.str();
  std::ofstream((dir / "bad.json").string()) << "{\"schema\": \"something else\"}";
  try {
    (void)drlab::verify::read_reproducer((dir / "bad.json").string());
    ADD_FAILURE() << "a file of another schema was read as a reproducer";
  } catch (const drlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:1: /schema: not a reproducer"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(EventChecks, Lemma336HoldsForAnAdjoiningMidpointAndFailsForASplitCloserThanItAllows) {
  const Report good = verify_triangle(lemma_336_run(false), "ruppert");
  ASSERT_TRUE(consistency_failures(check(good, "event-replay")).empty()) << check(good, "event-replay").details.dump(1);
  const CheckResult ok = check(good, "lemma-3.3.6");
  ASSERT_TRUE(applicable(ok)) << ok.details.dump(1);
  EXPECT_TRUE(ok.passed) << ok.summary;
  EXPECT_EQ(ok.details.at("events_checked").get<int>(), 2);  // one event, two inequalities
  // The empirical constants: r_q/r_p = sqrt2/2, 2 r_q sin(22.5)/|p - q| = 2 sin 22.5.
  EXPECT_NEAR(ok.details.at("cases")[0].at("empirical_constant").get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(ok.details.at("cases")[1].at("empirical_constant").get<double>(), 2 * std::sin(M_PI / 8), 1e-12);

  const Report bad = verify_triangle(lemma_336_run(true), "ruppert");
  ASSERT_TRUE(consistency_failures(check(bad, "event-replay")).empty()) << check(bad, "event-replay").details.dump(1);
  const CheckResult fails = check(bad, "lemma-3.3.6");
  EXPECT_FALSE(fails.passed);
  for (int c : {0, 1}) EXPECT_EQ(fails.details.at("cases")[c].at("violations").get<int>(), 1) << fails.details.dump(1);
  EXPECT_EQ(fails.details.at("violation").at("step").get<int>(), 6);
  // Concentric-shell splitting is not the lemma's midpoint splitting: not applicable.
  EXPECT_FALSE(applicable(check(verify_triangle(lemma_336_run(true), "ruppert-shells"), "lemma-3.3.6")));
  // The reproducer re-checks both inequalities from the points alone.
  const json repro = drlab::verify::make_reproducer(fails, lemma_336_run(true).input, Options{});
  const drlab::verify::Recheck re = drlab::verify::recheck_reproducer(repro);
  EXPECT_TRUE(re.violated);
  EXPECT_FALSE(re.report.at("radius_order_holds").get<bool>());
  EXPECT_FALSE(re.report.at("separation_holds").get<bool>());
}


TEST(EventChecks, Lemma325HoldsAlongAnEncroachmentSequenceAndFailsItemAForAPingPong) {
  using drlab::verify::Disc;
  const Report good = verify_lemma_325(lemma_336_run(false), "ruppert", Disc::Open);
  ASSERT_TRUE(consistency_failures(check(good, "event-replay")).empty()) << check(good, "event-replay").details.dump(1);
  const CheckResult ok = check(good, "lemma-3.2.5");
  ASSERT_TRUE(applicable(ok)) << ok.details.dump(1);
  EXPECT_TRUE(ok.passed) << ok.details.dump(1);
  EXPECT_EQ(ok.details.at("sequences").get<int>(), 1);
  EXPECT_EQ(ok.details.at("longest_sequence").get<int>(), 2);
  EXPECT_EQ(ok.details.at("events_checked").get<int>(), 4);
  EXPECT_NEAR(case_value(ok, 0, "empirical_constant"), std::sqrt(0.5), 1e-12);       // (b) lower: 1 / sqrt2
  EXPECT_NEAR(case_value(ok, 1, "empirical_constant"), std::sqrt(0.5), 1e-12);       // (b) upper: sqrt2 / 2
  EXPECT_NEAR(case_value(ok, 2, "empirical_constant"), 1.0 / 3, 1e-12);              // (c): 2 / 6
  EXPECT_NEAR(case_value(ok, 3, "empirical_constant"), 1 / (1 + 2 * std::sqrt(2.0)), 1e-12);  // (d)
  // Concentric-shell splitting is not midpoint splitting.
  EXPECT_FALSE(applicable(check(verify_lemma_325(lemma_336_run(false), "ruppert-shells", Disc::Open), "lemma-3.2.5")));

  const Report bad = verify_lemma_325(lemma_325_ping_pong_run(), "ruppert", Disc::Closed);
  ASSERT_TRUE(consistency_failures(check(bad, "event-replay")).empty()) << check(bad, "event-replay").details.dump(1);
  const CheckResult fails = check(bad, "lemma-3.2.5");
  ASSERT_TRUE(applicable(fails)) << fails.details.dump(1);
  EXPECT_FALSE(fails.passed);
  EXPECT_EQ(failed_parts(fails), std::vector<std::string>{"consecutive"});
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(case_violations(fails, k), 0) << k << fails.details.dump(1);
  EXPECT_EQ(fails.details.at("longest_sequence").get<int>(), 3);  // > k = 2
  EXPECT_EQ(fails.details.at("on_circle").get<int>(), 2);
  // Under the thesis's open disc the same log claims encroachments that are not: the replay
  // fails, and the lemma is not applicable.
  const Report open = verify_lemma_325(lemma_325_ping_pong_run(), "ruppert", Disc::Open);
  EXPECT_FALSE(check(open, "event-replay").passed);
  EXPECT_FALSE(applicable(check(open, "lemma-3.2.5")));
}

// The tall triangle (0,0), (1,0), (0.5,5): its circumcenter (0.5, 2.475) (radius 2.525, angle
// 11.4 degrees at the apex, opposite the unit edge, b_0 = (1,0), a_0 = (0,0)) encroaches the
// right side and yields to its midpoint (0.75, 2.5) (r_p = 2.512): r_0 = 1 < 2 r_1 sin 20 = 1.73,
// r_1 <= sqrt2 r_p, and every point of the sequence within eta r_p of p. Both checks hold.
TEST(EventChecks, CircumcenterSequencesOfATrueSkinnyTriangleMeetLemma533AndCorollary534) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0.5, 5}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  g.first_index = 0;
  std::vector<json> lines = input_lines(g);
  const double y = 2.475, radius = std::sqrt(0.25 + y * y);
  lines.push_back({{"step", 3}, {"kind", "rejected"}, {"x", 0.5}, {"y", y}, {"triangle", {0, 1, 2}},
                   {"circumradius", radius}, {"short_edge", {0, 1}}, {"min_angle_deg", 11.4},
                   {"encroached", json::array({json::array({1, 2}), json::array({2, 0})})}, {"reason", "encroaches"}});
  lines.push_back({{"step", 4}, {"kind", "midpoint"}, {"id", 3}, {"x", 0.75}, {"y", 2.5}, {"input_segment", 1},
                   {"subsegment", {1, 2}}, {"radius", std::sqrt(6.3125)}, {"cause", "yield"}, {"yield_to_step", 3},
                   {"nearest", 1}, {"nearest_distance", std::sqrt(6.3125)}});
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {0.5, 5}, {0.75, 2.5}};
  m.triangles = {{{0, 1, 3}}, {{0, 3, 2}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, lines, "adaptive", {"lemma-5.3.3", "corollary-5.3.4"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult lemma = check(r, "lemma-5.3.3"), corollary = check(r, "corollary-5.3.4");
  ASSERT_TRUE(applicable(lemma) && applicable(corollary)) << lemma.details.dump(1);
  EXPECT_TRUE(lemma.passed) << lemma.details.dump(1);
  EXPECT_TRUE(corollary.passed) << corollary.details.dump(1);
  // The link's ratio is r_0 / (2 r_1 sin 20) = 1 / (2 * 2.525 * 0.342).
  EXPECT_NEAR(lemma.details.at("cases")[0].at("empirical_constant").get<double>(),
              1 / (2 * radius * std::sin(20 * M_PI / 180)), 1e-9);
  EXPECT_EQ(corollary.details.at("yielded_midpoints").get<int>(), 1);
  // miller and chew refine constrained triangulations (circumcircles need not be empty).
  EXPECT_FALSE(applicable(check(verify_log(g, m, lines, "chew", {"lemma-5.3.3"}), "lemma-5.3.3")));
}

// A log that claims the unit square's centre as the circumcenter of a skinny triangle over the
// bottom edge (its angles are 45 degrees, the log says 10): the triangle has no angle below
// kappa-hat = 20 degrees, decided exactly from its corners, so it was attacked for something else
// (its size, under --max-area or --max-edge) and is no element of a circumcenter sequence
// (Definition 5.3.1): Lemma 5.3.3 leaves it out and says so. (Taking the log's word, the check
// used to find r_0 = 1 not < 2 r_1 sin 20 = 0.48 and fail.)
TEST(EventChecks, Lemma533LeavesOutACircumcenterOfATriangleWithNoAngleBelowKappaHat) {
  const Pslg g = unit_square();
  std::vector<json> lines = input_lines(g);
  lines.push_back({{"step", 4}, {"kind", "circumcenter"}, {"id", 4}, {"x", 0.5}, {"y", 0.5}, {"triangle", {0, 1, 3}},
                   {"circumradius", std::sqrt(0.5)}, {"short_edge", {0, 1}}, {"min_angle_deg", 10.0},
                   {"encroached", json::array()}, {"nearest", 0}, {"nearest_distance", std::sqrt(0.5)}});
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  m.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, lines, "adaptive", {"lemma-5.3.3", "corollary-5.3.4"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult lemma = check(r, "lemma-5.3.3");
  ASSERT_TRUE(applicable(lemma));
  EXPECT_TRUE(lemma.passed) << lemma.summary << lemma.details.dump(1);
  EXPECT_EQ(*lemma.verdict, drlab::verify::Verdict::Holds);
  EXPECT_EQ(case_violations(lemma, 0), 0);
  EXPECT_EQ(lemma.details.at("sequences").get<int>(), 0);
  EXPECT_EQ(lemma.details.at("attacks").at("attacked_for_size_left_out").get<int>(), 1);
  EXPECT_EQ(lemma.details.at("attacks").at("attacked_for_an_angle").get<int>(), 0);
  EXPECT_NE(lemma.summary.find("1 circumcenter attempts left out"), std::string::npos) << lemma.summary;
  EXPECT_TRUE(check(r, "corollary-5.3.4").passed);
}

// The same lemma fails where its hypothesis holds: the skinny triangle (0,0), (1,0), (0.5,5)
// (its angle at the apex, opposite the short edge, is 11.4 degrees < 20, decided exactly) with an
// attempt logged at (0.5, 0.3) instead of its circumcenter (0.5, 2.475): r_1 = |b_1 - b_0| = 0.583
// and the link r_0 = 1 is not < 2 r_1 sin 20 = 0.40. Its reproducer re-checks the link from the
// points alone.
TEST(EventChecks, Lemma533FailsForAnAttemptThatIsNotItsTrianglesCircumcenter) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0.5, 5}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  g.first_index = 0;
  std::vector<json> lines = input_lines(g);
  lines.push_back({{"step", 3}, {"kind", "rejected"}, {"x", 0.5}, {"y", 0.3}, {"triangle", {0, 1, 2}},
                   {"circumradius", 2.525}, {"short_edge", {0, 1}}, {"min_angle_deg", 11.4},
                   {"encroached", json::array({json::array({0, 1})})}, {"reason", "encroaches"}});
  TriMesh m;
  m.points = g.points;
  m.triangles = {{{0, 1, 2}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, lines, "adaptive", {"lemma-5.3.3"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult lemma = check(r, "lemma-5.3.3");
  EXPECT_FALSE(lemma.passed);
  EXPECT_EQ(*lemma.verdict, drlab::verify::Verdict::Fails);
  EXPECT_EQ(case_violations(lemma, 0), 1);
  EXPECT_EQ(lemma.details.at("attacks").at("attacked_for_an_angle").get<int>(), 1);
  const drlab::verify::Recheck re = drlab::verify::recheck_reproducer(drlab::verify::make_reproducer(lemma, g, Options{}));
  EXPECT_TRUE(re.violated) << re.report.dump(1);
}

// Lemma 5.3.3 along a sequence of three, every number dyadic: b_0 = (1, 0), a_0 = (-1, 0); b_1 =
// (0, 63/16) the circumcenter of (-1,0), (1,0), (0,8) (radius 65/16, the apex angle arcsin(16/65)
// = 14.25 degrees < 20); b_2 = (4095/512, 191/32) the circumcenter of b_1, a_1 = (0, 8) and
// (65/4, 191/32) (radius 4225/512, the same angle opposite the edge a_1 b_1). The link holds
// (r_1 = 65/16 < 2 r_2 sin 20). The second inequality's terms at i = l-2 = 1 are |b_2 - b_1| =
// |b_2 - a_1| = r_2 itself: r~ < r~/(1 - 2 sin kappa-hat), whose ratio 1 - 2 sin 20 = 0.316 is the
// same on every run. They are left out of the worst ratio (and counted), so the case has no
// term here; the check used to report them as its worst ratio.
// `b1_edge`: the edge b_1's event names as its triangle's short edge.
Report dyadic_chain(const std::vector<Index>& b1_edge) {
  Pslg g;
  g.points = {{-1, 0}, {1, 0}, {0, 8}, {16.25, 5.96875}};
  // The domain: an octagon of radius 100 about (8, 4), its sides' diametral discs far from the
  // four points (every point within 54 of the centre is in none).
  for (int k = 0; k < 8; ++k) {
    g.points.push_back({8 + 100 * std::cos(k * M_PI / 4), 4 + 100 * std::sin(k * M_PI / 4)});
    g.segments.push_back({static_cast<Index>(4 + k), static_cast<Index>(4 + (k + 1) % 8), 0});
  }
  g.first_index = 0;
  std::vector<json> lines = input_lines(g);
  const Point2 b1{0, 3.9375}, b2{7.998046875, 5.96875};
  lines.push_back({{"step", 12}, {"kind", "circumcenter"}, {"id", 12}, {"x", b1.x}, {"y", b1.y},
                   {"triangle", {0, 1, 2}}, {"circumradius", 4.0625}, {"short_edge", b1_edge}, {"min_angle_deg", 14.25},
                   {"encroached", json::array()}, {"nearest", 0}, {"nearest_distance", 4.0625}});
  lines.push_back({{"step", 13}, {"kind", "circumcenter"}, {"id", 13}, {"x", b2.x}, {"y", b2.y},
                   {"triangle", {12, 2, 3}}, {"circumradius", 8.251953125}, {"short_edge", {2, 12}},
                   {"min_angle_deg", 14.25}, {"encroached", json::array()}, {"nearest", 2},
                   {"nearest_distance", 8.251953125}});
  TriMesh m;
  m.points = g.points;
  m.points.push_back(b1);
  m.points.push_back(b2);
  m.first_index = 0;
  return verify_log(g, m, lines, "adaptive", {"lemma-5.3.3"});
}

TEST(EventChecks, Lemma533LeavesTheIdentityTermsOutOfTheWorstRatio) {
  const Report r = dyadic_chain({0, 1});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult lemma = check(r, "lemma-5.3.3");
  ASSERT_TRUE(applicable(lemma)) << lemma.details.dump(1);
  EXPECT_TRUE(lemma.passed) << lemma.summary << lemma.details.dump(1);
  EXPECT_EQ(lemma.details.at("longest_sequence").get<int>(), 3);
  EXPECT_EQ(lemma.details.at("attacks").at("attacked_for_an_angle").get<int>(), 2);
  EXPECT_EQ(lemma.details.at("trivial_terms").at("left_out_of_the_worst_ratio").get<int>(), 2);
  EXPECT_EQ(lemma.details.at("cases")[1].at("events").get<int>(), 0) << lemma.details.dump(1);
  // The link at b_2: r_1 / (2 r_2 sin 20).
  EXPECT_NEAR(case_value(lemma, 0, "empirical_constant"), 4.0625 / (2 * 8.251953125 * std::sin(20 * M_PI / 180)), 1e-9);
}

// The same chain with b_1's event naming the edge (-1,0)-(0,8), opposite the corner (1,0) whose
// angle is 82.9 degrees (the triangle's only angle below 20 is elsewhere): b_1 is no element of a
// sequence of its own, and b_2's sequence ends at it as b_0 (a_0 = (0,8)): two elements, the link
// r_0 = |b_1 - (0,8)| = 65/16 < 2 r_1 sin 20, no identity term.
TEST(EventChecks, Lemma533CutsTheSequenceAtACircumcenterNotAttackedForAnAngle) {
  const Report r = dyadic_chain({0, 2});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult lemma = check(r, "lemma-5.3.3");
  EXPECT_EQ(*lemma.verdict, drlab::verify::Verdict::Holds) << lemma.summary << lemma.details.dump(1);
  const json& a = lemma.details.at("attacks");
  EXPECT_EQ(a.at("attacked_for_an_angle").get<int>(), 1);
  EXPECT_EQ(a.at("log_edge_not_opposite_a_small_angle_left_out").get<int>(), 1);
  EXPECT_EQ(a.at("cut_at_a_circumcenter_not_attacked_for_an_angle").get<int>(), 1);
  EXPECT_EQ(lemma.details.at("longest_sequence").get<int>(), 2);
  EXPECT_EQ(lemma.details.at("trivial_terms").at("left_out_of_the_worst_ratio").get<int>(), 0);
  EXPECT_NEAR(case_value(lemma, 0, "empirical_constant"), 4.0625 / (2 * 8.251953125 * std::sin(20 * M_PI / 180)), 1e-9);
}

// ruppert on the unit square under an area bound (drlab mesh --max-area 0.2): every triangle it
// attacks has 45-degree angles, none below kappa = 20.7 degrees -- it attacks them for their size.
// Their circumcenters are outside Lemma 5.3.3's hypothesis, and the midpoints that yielded to them
// outside Corollary 5.3.4's: both checks leave them out, counted, and hold (they reported 5 and 8
// "violations" when they took every attack for a quality attack).
TEST(EventChecks, CircumcentersOfTrianglesAttackedForTheirSizeAreLeftOut) {
  drlab::engines::EngineOptions eo;
  eo.engine = drlab::engines::EngineId::Ruppert;
  eo.min_angle_deg = 20.7;
  eo.max_area = 0.2;
  std::ostringstream events;
  eo.events = &events;
  const Pslg g = unit_square();
  const TriMesh mesh = drlab::engines::run_engine(g, eo).mesh;
  const EventLog log = drlab::verify::parse_event_log(events.str(), "engine.jsonl");
  std::size_t attempts = 0, yielded = 0;
  for (const auto& e : log.events) {
    attempts += e.kind == drlab::verify::LoggedKind::Circumcenter ||
                (e.kind == drlab::verify::LoggedKind::Rejected && e.reason == "encroaches");
    yielded += e.kind == drlab::verify::LoggedKind::Midpoint && e.cause == drlab::verify::LoggedCause::Yield;
  }
  ASSERT_GT(attempts, 0u);
  ASSERT_GT(yielded, 0u);
  Options o;
  o.events = &log;
  o.engine = "ruppert";
  o.kappa_deg = 20.7;
  o.max_area = 0.2;  // the run's bound: the replay re-derives each size attack from it
  o.theorems = {"lemma-5.3.3", "corollary-5.3.4"};
  const Report r = drlab::verify::verify_mesh(drlab::engines::meshed_pslg(g, eo.domain).pslg, mesh, o);
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").summary;
  const CheckResult lemma = check(r, "lemma-5.3.3"), corollary = check(r, "corollary-5.3.4");
  ASSERT_TRUE(applicable(lemma) && applicable(corollary));
  EXPECT_EQ(*lemma.verdict, drlab::verify::Verdict::Holds) << lemma.summary;
  EXPECT_EQ(*corollary.verdict, drlab::verify::Verdict::Holds) << corollary.summary;
  EXPECT_EQ(lemma.details.at("attacks").at("attacked_for_size_left_out").get<std::size_t>(), attempts);
  EXPECT_EQ(corollary.details.at("attacks").at("attacked_for_size_left_out").get<std::size_t>(), yielded);
  EXPECT_EQ(lemma.details.at("events_checked").get<int>(), 0);
  EXPECT_EQ(corollary.details.at("events_checked").get<int>(), 0);
}

// A rejected "circumcenter" (0.75, 0.2) whose triangle's short edge (0.5,4)-(0.5,5) is far
// away (a circumcircle that is not empty: it would contain the bottom edge): it yields to the
// bottom edge's midpoint p = (0.5, 0) of radius 0.5 although r_1 = 3.81 > sqrt2 r_p and
// |p - b_0| = 4 > eta r_p = 2.9. The link itself holds (r_0 = 1 < 2.6), so Lemma 5.3.3 holds and
// every case of Corollary 5.3.4 fails.
TEST(EventChecks, Corollary534FailsForAYieldFromACircumcircleThatIsNotEmpty) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0.5, 5}, {0.5, 4}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  g.first_index = 0;
  std::vector<json> lines = input_lines(g);
  lines.push_back({{"step", 4}, {"kind", "rejected"}, {"x", 0.75}, {"y", 0.2}, {"triangle", {0, 2, 3}},
                   {"circumradius", 3.8}, {"short_edge", {2, 3}}, {"min_angle_deg", 15.0},
                   {"encroached", json::array({json::array({0, 1})})}, {"reason", "encroaches"}});
  lines.push_back({{"step", 5}, {"kind", "midpoint"}, {"id", 4}, {"x", 0.5}, {"y", 0.0}, {"input_segment", 0},
                   {"subsegment", {0, 1}}, {"radius", 0.5}, {"cause", "yield"}, {"yield_to_step", 4},
                   {"nearest", 0}, {"nearest_distance", 0.5}});
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {0.5, 5}, {0.5, 4}, {0.5, 0}};
  m.triangles = {{{0, 4, 3}}, {{4, 1, 3}}, {{1, 2, 3}}, {{2, 0, 3}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, lines, "adaptive", {"lemma-5.3.3", "corollary-5.3.4"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  EXPECT_TRUE(check(r, "lemma-5.3.3").passed) << check(r, "lemma-5.3.3").details.dump(1);
  const CheckResult corollary = check(r, "corollary-5.3.4");
  EXPECT_FALSE(corollary.passed);
  for (std::size_t k : {0, 1, 2}) EXPECT_GE(case_violations(corollary, k), 1) << k << corollary.details.dump(1);
  const drlab::verify::Recheck re =
      drlab::verify::recheck_reproducer(drlab::verify::make_reproducer(corollary, g, Options{}));
  EXPECT_TRUE(re.violated) << re.report.dump(1);
}

// Claim 6.1.2 measures the gamma a run implies: an off-center split of the unit square's bottom
// at (0.25, 0) has r = 0.25 (the shorter piece) and lfs = 0.75 (the disc about it that meets the
// left side and the disjoint point (1, 0), or the right side), so lfs/r = 3. There is no verdict:
// the thesis states no gamma for concentric shells.
TEST(EventChecks, Claim612MeasuresTheGammaAnOffCenterSplitImplies) {
  const Pslg g = unit_square();
  std::vector<json> lines = input_lines(g);
  lines.push_back({{"step", 4}, {"kind", "rejected"}, {"x", 0.5}, {"y", 0.25}, {"triangle", {0, 1, 3}},
                   {"circumradius", 0.7}, {"short_edge", {0, 1}}, {"min_angle_deg", 10.0},
                   {"encroached", json::array({json::array({0, 1})})}, {"reason", "encroaches"}});
  lines.push_back({{"step", 5}, {"kind", "segment-offcenter"}, {"id", 4}, {"x", 0.25}, {"y", 0.0},
                   {"input_segment", 0}, {"subsegment", {0, 1}}, {"radius", 0.25}, {"cause", "yield"},
                   {"yield_to_step", 4}, {"nearest", 0}, {"nearest_distance", 0.25}});
  const TriMesh m = unit_square_split_at(0.25);
  const Report r = verify_log(g, m, lines, "adaptive-shells", {"claim-6.1.2"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult c = check(r, "claim-6.1.2");
  EXPECT_FALSE(applicable(c));
  EXPECT_TRUE(c.passed);
  const json& measured = c.details.at("measured_without_hypothesis");
  EXPECT_EQ(measured.at("events").get<int>(), 1);
  EXPECT_NEAR(measured.at("implied_gamma").get<double>(), 3.0, 1e-12);
  EXPECT_FALSE(check(verify_log(g, m, lines, "adaptive", {"claim-6.1.2"}), "claim-6.1.2").details.contains(
      "measured_without_hypothesis"));
}

TEST(EventChecks, TheGradingChecksNameTheHypothesisThatFails) {
  const Report r = verify(corner_run(20), "ruppert-shells");
  for (const char* name : {"lemma-2.5.4", "lemma-5.4.3", "theorem-5.4.4"}) {
    const CheckResult& c = check(r, name);
    EXPECT_FALSE(applicable(c)) << name;
    EXPECT_TRUE(c.passed) << name;
    EXPECT_FALSE(c.details.at("hypothesis_not_met").get<std::string>().empty());
  }
}


TEST(EventChecks, Claim231FailsForARejectionOutsideTheDomainWhileNothingIsEncroached) {
  const Pslg g = unit_square();
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.9, 0.5}, {1, 0.5}};
  m.triangles = {{{0, 1, 4}}, {{1, 5, 4}}, {{5, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, claim_231_lines(true), "ruppert", {"claim-2.3.1"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  ASSERT_TRUE(check(r, "complex").passed && check(r, "holes").passed);
  const CheckResult claim = check(r, "claim-2.3.1");
  ASSERT_TRUE(applicable(claim)) << claim.details.dump(1);
  EXPECT_EQ(*claim.verdict, drlab::verify::Verdict::Fails) << claim.summary << claim.details.dump(1);
  EXPECT_EQ(claim.witness.at("reason").get<std::string>(), "outside-domain");
  EXPECT_EQ(claim.witness.at("x").get<double>(), -0.5);
  EXPECT_TRUE(claim.witness.at("exact_circumcenter_in_domain").get<bool>());  // the log's point is not it
  // Both attempts: the first (inside) and the rejection.
  EXPECT_EQ(claim.details.at("attempts").at("in_the_claims_hypothesis").get<int>(), 2);
  EXPECT_EQ(claim.details.at("attempts").at("rejected_in_the_claims_hypothesis").get<int>(), 1);
  EXPECT_EQ(claim.details.at("attempts").at("while_a_subsegment_was_encroached").get<int>(), 0);
}

TEST(EventChecks, Claim231SaysNothingAboutAnAttemptWhileASubsegmentIsEncroached) {
  const Pslg g = unit_square();
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.9, 0.5}};
  m.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, claim_231_lines(false), "ruppert", {"claim-2.3.1"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult claim = check(r, "claim-2.3.1");
  ASSERT_TRUE(applicable(claim));
  EXPECT_EQ(*claim.verdict, drlab::verify::Verdict::Holds) << claim.summary << claim.details.dump(1);
  EXPECT_EQ(claim.details.at("attempts").at("while_a_subsegment_was_encroached").get<int>(), 1);
  EXPECT_EQ(claim.details.at("attempts").at("in_the_claims_hypothesis").get<int>(), 1);  // the first, inside
}

// An attempt of a triangle whose circumcircle holds a committed point is outside the claim's
// hypothesis (the Delaunay property), whatever its point: (0,0), (1,0), (1,1) once (0.9, 0.5)
// is committed (0.4 from the center (0.5, 0.5), the radius 0.707). The replay decides it from
// its own points (ReplayedEvent::delaunay); a test that took every circumcircle for empty
// would count the attempt in the hypothesis.
TEST(EventChecks, Claim231LeavesOutAnAttemptWhoseCircumcircleHoldsACommittedPoint) {
  const Pslg g = unit_square();
  std::vector<json> lines = claim_231_lines(true);
  lines.push_back({{"step", lines.size()}, {"kind", "rejected"}, {"x", 0.5}, {"y", 0.5}, {"triangle", {0, 1, 2}},
                   {"circumradius", std::sqrt(0.5)}, {"short_edge", {0, 1}}, {"min_angle_deg", 45.0},
                   {"encroached", json::array()}, {"reason", "outside-domain"}});
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.9, 0.5}, {1, 0.5}};
  m.triangles = {{{0, 1, 4}}, {{1, 5, 4}}, {{5, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, lines, "ruppert", {"claim-2.3.1"});
  const CheckResult claim = check(r, "claim-2.3.1");
  ASSERT_TRUE(applicable(claim)) << claim.details.dump(1);
  const json& attempts = claim.details.at("attempts");
  EXPECT_EQ(attempts.at("circumcircle_not_empty").get<int>(), 1) << claim.details.dump(1);
  EXPECT_EQ(attempts.at("in_the_claims_hypothesis").get<int>(), 2);  // the two of claim_231_lines
  EXPECT_EQ(attempts.at("undecided").get<int>(), 0);
}

// An attempt whose triangle is degenerate (its corners collinear: (0,0), (0.5,0), (1,0)) has no
// circumcircle the replay could test for committed points: the event is undecided, and so is the
// check, never a pass.
TEST(EventChecks, Claim231IsUndecidedWhereTheReplayCannotDecideTheHypothesis) {
  const Pslg g = unit_square();
  std::vector<json> lines = input_lines(g);
  lines.push_back({{"step", 4}, {"kind", "rejected"}, {"x", 0.5}, {"y", 0.25}, {"triangle", {0, 1, 2}},
                   {"circumradius", 0.7}, {"short_edge", {0, 1}}, {"min_angle_deg", 10.0},
                   {"encroached", json::array({json::array({0, 1})})}, {"reason", "encroaches"}});
  lines.push_back({{"step", 5}, {"kind", "midpoint"}, {"id", 4}, {"x", 0.5}, {"y", 0.0}, {"input_segment", 0},
                   {"subsegment", {0, 1}}, {"radius", 0.5}, {"cause", "yield"}, {"yield_to_step", 4},
                   {"nearest", 0}, {"nearest_distance", 0.5}});
  lines.push_back({{"step", 6}, {"kind", "rejected"}, {"x", 0.5}, {"y", -3.0}, {"triangle", {0, 4, 1}},
                   {"circumradius", 3.0}, {"short_edge", {0, 4}}, {"min_angle_deg", 0.0},
                   {"encroached", json::array()}, {"reason", "outside-domain"}});
  const TriMesh m = unit_square_split_at(0.5);
  const Report r = verify_log(g, m, lines, "ruppert", {"claim-2.3.1"});
  ASSERT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  const CheckResult claim = check(r, "claim-2.3.1");
  ASSERT_TRUE(applicable(claim));
  EXPECT_EQ(*claim.verdict, drlab::verify::Verdict::Undecided) << claim.summary << claim.details.dump(1);
  EXPECT_FALSE(claim.passed);
  // Nothing fails but event-replay, whose re-derived parts see this hand-made log's
  // circumcenters for what they are (no triangle has them).
  for (const CheckResult& c : r.checks) {
    if (c.verdict == drlab::verify::Verdict::Fails) {
      EXPECT_EQ(c.name, "event-replay");
    }
  }
  EXPECT_EQ(claim.details.at("attempts").at("undecided").get<int>(), 1);
}

// The same attempt committed (its point a vertex of no triangle: the mesh still covers the
// square) fails the claim as well.
TEST(EventChecks, Claim231FailsForACommittedCircumcenterOutsideTheDomain) {
  const Pslg g = unit_square();
  std::vector<json> lines = claim_231_lines(true);
  json& last = lines.back();
  last["kind"] = "circumcenter";
  last["id"] = 6;
  last.erase("reason");
  last["nearest"] = 0;
  last["nearest_distance"] = std::sqrt(0.5);
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.9, 0.5}, {1, 0.5}, {-0.5, 0.5}};
  m.triangles = {{{0, 1, 4}}, {{1, 5, 4}}, {{5, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.first_index = 0;
  const Report r = verify_log(g, m, lines, "ruppert", {"claim-2.3.1"});
  EXPECT_TRUE(consistency_failures(check(r, "event-replay")).empty()) << check(r, "event-replay").details.dump(1);
  EXPECT_TRUE(check(r, "complex").passed);
  const CheckResult& claim = check(r, "claim-2.3.1");
  ASSERT_TRUE(applicable(claim));
  EXPECT_FALSE(claim.passed);
  EXPECT_EQ(claim.witness.at("id").get<int>(), 6);
}

// ---- the shipped engines' own logs ----------------------------------------------------------

struct EngineLog {
  Pslg meshed;
  TriMesh mesh;
  EventLog log;
  std::string status;  // the run's status, as run.json says it
  double h = 0;        // chew: the h it used (engine_report.h)
};

EngineLog run_with_log(const Pslg& input, drlab::engines::EngineId engine, double angle,
                       std::uint64_t max_steiner = 3000,
                       drlab::engines::Augmenter augment = drlab::engines::Augmenter::None,
                       const std::string& miller_split = "shells") {
  drlab::engines::EngineOptions o;
  o.engine = engine;
  o.augment = augment;
  o.miller_split = miller_split;
  o.min_angle_deg = angle;
  // Small budgets: a run that ends at the budget has a complete log of what it did, and the
  // ping-pong-like inputs (fan) would otherwise run to the precision floor.
  o.max_steiner = max_steiner;
  const drlab::verify::testing::EngineRunWithLog run = drlab::verify::testing::run_engine_with_log(input, o);
  return {run.meshed, run.mesh, drlab::verify::parse_event_log(run.events, "engine.jsonl"), run.status, run.h};
}

// A real miller run with midpoint splits on an input under Assumption 5.4.1 (a 4 x 4 square,
// a slit of length 2 inside it, away from the sides): Theorem 6.2.3 applies, every case is
// exercised and holds; with its default shells the same run is not the theorem's.
TEST(EventChecks, MillerWithMidpointSplitsMeetsTheorem623OnASquareWithASlit) {
  Pslg g;
  g.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}, {4, 5, 0}};
  g.first_index = 0;
  for (const char* split : {"midpoint", "shells"}) {
    const EngineLog run =
        run_with_log(g, drlab::engines::EngineId::Miller, 26.45, 3000, drlab::engines::Augmenter::None, split);
    Options o;
    o.events = &run.log;
    o.engine = "miller";
    o.constrained = true;
    o.kappa_hat_deg = 26.45;
    o.theorems = {"theorem-6.2.3"};
    const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
    ASSERT_TRUE(check(r, "event-replay").passed) << split;
    const CheckResult c = check(r, "theorem-6.2.3");
    if (std::string(split) == "shells") {
      EXPECT_FALSE(applicable(c)) << c.summary;
      continue;
    }
    ASSERT_TRUE(applicable(c)) << c.summary << "\n" << c.details.dump(1);
    EXPECT_TRUE(c.passed) << c.summary;
    EXPECT_GT(c.details.at("cases")[1].at("events").get<int>(), 0) << c.details.dump(1);
    EXPECT_GT(c.details.at("cases")[2].at("events").get<int>(), 0);
    EXPECT_TRUE(c.details.at("proof_constraints").at("1 + C <= mu").get<bool>());
  }
}

TEST(EventChecks, TheShippedEnginesReplayAndPassEveryApplicableCheck) {
  using drlab::engines::EngineId;
  using drlab::engines::Augmenter;
  struct Engine {
    EngineId id;
    const char* name;
    double angle;
    bool closed_disc_constrained;
    Augmenter augment = Augmenter::None;
    const char* miller_split = "shells";
  };
  // Adaptive also after Algorithms 2 and 4 (Section 5.7: Lemmas 5.7.1 / 5.7.2); miller also
  // with midpoint splits (Theorem 6.2.3).
  const Engine engines[] = {{EngineId::Ruppert, "ruppert", 20.7, false},
                            {EngineId::RuppertShells, "ruppert-shells", 20.7, false},
                            {EngineId::Adaptive, "adaptive", 26.45, false},
                            {EngineId::Adaptive, "adaptive", 26.45, false, Augmenter::BraAll},
                            {EngineId::Adaptive, "adaptive", 26.45, false, Augmenter::FsaAll},
                            {EngineId::AdaptiveShells, "adaptive-shells", 26.45, false},
                            {EngineId::Miller, "miller", 26.45, true},
                            {EngineId::Miller, "miller", 26.45, true, Augmenter::None, "midpoint"},
                            {EngineId::Chew, "chew", 30, false}};
  std::size_t applicable_checks = 0;
  for (const char* family : {"recursion-2", "lake", "grid", "fan", "spiral", "augment-demo"}) {
    const Pslg g = drlab::generators::generate(family, {}).pslg;
    for (const Engine& e : engines) {
      const EngineLog run = run_with_log(g, e.id, e.angle, 3000, e.augment, e.miller_split);
      Options o;
      o.events = &run.log;
      o.engine = e.name;
      o.theorems = {"events"};
      o.constrained = e.closed_disc_constrained;
      if (std::string(e.name).rfind("ruppert", 0) == 0) o.kappa_deg = e.angle;
      else o.kappa_hat_deg = e.angle;
      o.chew_h = run.h;  // the replay re-derives chew's quality test, R > h
      o.run_status = run.status;
      const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
      const CheckResult& replay = check(r, "event-replay");
      EXPECT_TRUE(replay.passed) << family << " " << e.name << "+" << to_string(e.augment) << ": " << replay.summary << "\n" << replay.details.dump(1);
      for (const drlab::verify::EventCheck* cp : drlab::verify::event_checks()) {
        const drlab::verify::EventCheck& c = *cp;
        const CheckResult& res = check(r, std::string(c.name));
        EXPECT_TRUE(res.passed) << family << " " << e.name << " " << c.name << ": " << res.summary;
        applicable_checks += applicable(res);
      }
    }
  }
  EXPECT_GT(applicable_checks, 0u);
}

// Figure 7 (recursion-1, which meets Assumption 3.2.1: theta* = 45 degrees, seven segments at
// its centre): "the midpoint of the longest segment has been committed, causing the midpoints
// of each of the segments to be committed, as each new midpoint encroaches another segment".
// Those cascades are Lemma 3.2.5's encroachment sequences; the lemma bounds their length by the
// degree k = 7, and ruppert's own log reaches it, one segment after the next around the centre.
// adaptive-shells on the generated lake: its off-center points are rounded, so the final
// imaginary input breaks Assumption 5.4.1 and Lemma 6.1.4 is measured without a verdict, as one
// object of the shape every check's `measured_without_hypothesis` has (events_table.py reads it).
TEST(EventChecks, Lemma614OnTheLakeIsMeasuredWithoutAVerdict) {
  const Pslg g = drlab::generators::generate("lake", {}).pslg;
  const EngineLog run = run_with_log(g, drlab::engines::EngineId::AdaptiveShells, 26.45);
  Options o;
  o.events = &run.log;
  o.engine = "adaptive-shells";
  o.kappa_hat_deg = 26.45;
  o.theorems = {"lemma-6.1.4"};
  const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
  ASSERT_TRUE(check(r, "event-replay").passed);
  const CheckResult c = check(r, "lemma-6.1.4");
  EXPECT_FALSE(applicable(c));
  EXPECT_NE(c.details.at("hypothesis_not_met").get<std::string>().find("Assumption 6.1.1"), std::string::npos);
  const json& m = c.details.at("measured_without_hypothesis");
  ASSERT_TRUE(m.is_object()) << m.dump();
  EXPECT_GT(m.at("events").get<int>(), 0);
  EXPECT_GT(m.at("empirical_constant").get<double>(), 1);  // lfs(p) > r somewhere: not a vacuous ratio
  EXPECT_TRUE(m.at("thesis_constant").is_null());  // no verdict, so gamma and mu are not computed
}

TEST(EventChecks, Figure7sCascadesAreEncroachmentSequencesAsLongAsLemma325Allows) {
  const Pslg g = drlab::generators::generate("recursion-1", {}).pslg;
  const EngineLog run = run_with_log(g, drlab::engines::EngineId::Ruppert, 20.7, 500);
  Options o;
  o.events = &run.log;
  o.engine = "ruppert";
  o.kappa_deg = 20.7;
  o.theorems = {"lemma-3.2.5"};
  const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
  ASSERT_TRUE(check(r, "event-replay").passed);
  const CheckResult c = check(r, "lemma-3.2.5");
  ASSERT_TRUE(applicable(c)) << c.details.dump(1);
  EXPECT_TRUE(c.passed) << c.summary;
  EXPECT_GT(c.details.at("sequences").get<int>(), 0);
  EXPECT_EQ(c.details.at("longest_sequence").get<int>(), 7) << c.details.at("sequence_lengths").dump();
  // (b)'s lower bound is nearly attained: Lemma 3.1.4's 2 cos theta is tight on this input.
  EXPECT_GT(case_value(c, 0, "empirical_constant"), 0.9);
}

// Figure 22 (§5.4.1): on the fan of n segments, theta = pi/n, the adaptive algorithm's midpoints
// percolate around the fan, and the last ones have lfs(m) about 1/2 but radius about theta:
// the worst lfs(m)/r over committed midpoints grows in proportion to n. The fan breaks
// Assumption 5.4.1 (a) by rounding alone (unit spokes from cos, sin are not exactly of equal
// length), so Lemma 5.4.3 is measured without a verdict.
double worst_midpoint_ratio(int n) {
  const Pslg g = drlab::generators::generate("fan", {{"n", std::to_string(n)}}).pslg;
  const EngineLog run = run_with_log(g, drlab::engines::EngineId::Adaptive, 26.45);
  Options o;
  o.events = &run.log;
  o.engine = "adaptive";
  o.kappa_hat_deg = 26.45;
  o.theorems = {"lemma-5.4.3"};
  const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
  EXPECT_TRUE(check(r, "event-replay").passed) << n;
  const CheckResult c = check(r, "lemma-5.4.3");
  EXPECT_EQ(c.details.at("hypothesis_not_met").get<std::string>(), "Assumption 5.4.1");
  return c.details.at("measured_without_hypothesis").at("empirical_constant").get<double>();
}

TEST(EventChecks, Figure22FanMidpointLfsOverRadiusGrowsInProportionToN) {
  std::vector<std::pair<int, double>> worst;
  for (int n : {32, 64, 128, 256}) worst.emplace_back(n, worst_midpoint_ratio(n));
  for (std::size_t i = 1; i < worst.size(); ++i) {
    // Doubling n (halving theta) at least multiplies the worst ratio by 1.5 ...
    EXPECT_GE(worst[i].second, 1.5 * worst[i - 1].second) << worst[i].first;
    // ... and it stays above a fixed fraction of n: Omega(1/theta).
    EXPECT_GE(worst[i].second, 0.2 * worst[i].first) << worst[i].first;
  }
  for (const auto& [n, w] : worst) std::printf("fan n = %d: worst lfs(m)/r = %.4g\n", n, w);
}

// Requirement 4 of issue #12: every shipped engine with an event log passes every applicable
// per-event check on a seeded corpus of 200 inputs (drlab generate corpus --count 200 --seed 12).
TEST(EventChecks, TheEnginesPassEveryApplicableCheckOnASeededCorpusOf200) {
  using drlab::engines::EngineId;
  using drlab::engines::Augmenter;
  struct Engine {
    EngineId id;
    const char* name;
    Augmenter augment = Augmenter::None;
    const char* miller_split = "shells";
  };
  // Adaptive also after Algorithms 2 and 4 (Section 5.7: Lemmas 5.7.1 / 5.7.2); miller also
  // with midpoint splits (Theorem 6.2.3).
  const Engine engines[] = {{EngineId::Ruppert, "ruppert"},
                            {EngineId::RuppertShells, "ruppert-shells"},
                            {EngineId::Adaptive, "adaptive"},
                            {EngineId::Adaptive, "adaptive", Augmenter::BraAll},
                            {EngineId::Adaptive, "adaptive", Augmenter::FsaAll},
                            {EngineId::AdaptiveShells, "adaptive-shells"},
                            {EngineId::Miller, "miller"},
                            {EngineId::Miller, "miller", Augmenter::None, "midpoint"},
                            {EngineId::Chew, "chew"}};
  std::size_t inputs = 0, runs = 0, applicable_results = 0, events = 0;
  std::size_t hidden_nearest = 0;  // Theorem 6.2.3: midpoints whose nearest point a segment hides
  std::map<std::string, std::pair<std::size_t, std::size_t>> per_check;  // applicable runs, events checked
  for (std::size_t i = 0; i < 200; ++i) {
    Pslg g;
    bool made = false;
    for (int redraw = 0; redraw < 16 && !made; ++redraw) {
      const drlab::generators::CorpusItem item = drlab::generators::corpus_item(12, i, redraw);
      try {
        g = drlab::generators::generate(item.family, item.settings, item.seed).pslg;
        made = true;
      } catch (const drlab::generators::ParameterError&) {
      }
    }
    ASSERT_TRUE(made) << i;
    ++inputs;
    for (const Engine& en : engines) {
      const std::string engine = en.name;
      const double angle = engine.rfind("ruppert", 0) == 0 ? 20.7 : engine == "chew" ? 30 : 26.45;
      const EngineLog run = run_with_log(g, en.id, angle, 1000, en.augment, en.miller_split);
      Options o;
      o.events = &run.log;
      o.engine = engine;
      o.theorems = {"events"};
      o.constrained = engine == "miller" || engine == "chew";
      if (engine.rfind("ruppert", 0) == 0) o.kappa_deg = angle;
      else o.kappa_hat_deg = angle;
      o.chew_h = run.h;  // the replay re-derives chew's quality test, R > h
      o.run_status = run.status;
      const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
      ++runs;
      events += run.log.events.size();
      const CheckResult replay = check(r, "event-replay");
      ASSERT_TRUE(replay.passed) << "corpus item " << i << " " << engine << "+" << to_string(en.augment) << ": " << replay.summary << "\n"
                                 << replay.details.dump(1);
      for (const drlab::verify::EventCheck* cp : drlab::verify::event_checks()) {
        const drlab::verify::EventCheck& c = *cp;
        const CheckResult res = check(r, std::string(c.name));
        EXPECT_TRUE(res.passed) << "corpus item " << i << " " << engine << "+" << to_string(en.augment) << " " << c.name << ": " << res.summary;
        applicable_results += applicable(res);
        if (applicable(res)) {
          per_check[std::string(c.name)].first += 1;
          per_check[std::string(c.name)].second += res.details.value("events_checked", std::size_t{0});
          hidden_nearest += res.details.value("hidden_nearest", std::size_t{0});
        }
      }
    }
  }
  std::printf("%zu inputs, %zu runs, %zu events, %zu applicable per-event results\n", inputs, runs, events,
              applicable_results);
  for (const auto& [name, t] : per_check) std::printf("  %s: applicable in %zu runs, %zu events\n", name.c_str(), t.first, t.second);
  std::printf("  theorem-6.2.3: %zu midpoints whose nearest committed point is hidden behind a segment\n",
              hidden_nearest);
  EXPECT_EQ(inputs, 200u);
  EXPECT_GT(applicable_results, 0u);
}

}  // namespace

// Claim 3.3.4 and Lemma 3.3.6 decide exactly on exact midpoints and put the rest outside their
// hypothesis (issue 22: no slack): on a grid (dyadic coordinates) every piece of ruppert's
// midpoint splitting is decided; on the generated lake (coordinates from cos / sin) rounded
// midpoints occur, their pieces are counted apart, and nothing fails.
TEST(EventChecks, Claim334DecidesExactMidpointsAndCountsRoundedOnesApart) {
  for (const char* family : {"grid", "lake"}) {
    const Pslg g = drlab::generators::generate(family, {}).pslg;
    const EngineLog run = run_with_log(g, drlab::engines::EngineId::Ruppert, 20.7, 3000);
    Options o;
    o.events = &run.log;
    o.engine = "ruppert";
    o.kappa_deg = 20.7;
    o.theorems = {"claim-3.3.4", "lemma-3.3.6"};
    const Report r = drlab::verify::verify_mesh(run.meshed, run.mesh, o);
    ASSERT_TRUE(check(r, "event-replay").passed) << family << ": " << check(r, "event-replay").details.dump(1);
    const CheckResult& c = check(r, "claim-3.3.4");
    if (!applicable(c)) continue;
    EXPECT_NE(c.verdict, drlab::verify::Verdict::Fails) << family << ": " << c.summary;
    const int rounded = c.details.at("rounded_pieces").at("pieces").get<int>();
    if (std::string(family) == "grid") {
      EXPECT_EQ(rounded, 0) << c.summary;
      EXPECT_GT(c.details.at("events_checked").get<int>(), 0) << c.summary;
    } else {
      EXPECT_GT(rounded, 0) << c.summary;
    }
  }
}
