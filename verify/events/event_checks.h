// Issue #12, requirement 2: the grading lemmas checked at every logged event of a run. Each
// check reads the replay (verify/events/event_replay.h: the committed point set, the exact nearest
// previously committed point, the current subsegments), the exact lfs of the input
// (verify/lfs/lfs.h) and the input's classification (verify/hypotheses/assumptions.h), decides whether the
// thesis's hypotheses hold for this run (the engine, its κ or κ̂, the input's assumptions, a
// replay whose claims are all true) and, when they do, checks the inequality at every event it
// is about. The result has the shape of the output theorems' (verify/theorems/theorems.h): applicable
// or the hypothesis that fails, events checked, pass/fail, and per case of the claim the worst
// observed ratio (left side / right side) with its step, the empirical constant (the largest
// left/right-without-the-constant seen) beside the thesis's constant.
//
// `drlab verify INPUT MESH --events DIR/events.jsonl --theorems events|all|NAME,...`; the
// engine and its angle parameter come from DIR/run.json (or --engine, --kappa, --kappa-hat).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/events/event_log.h"
#include "verify/events/event_replay.h"
#include "verify/exact.h"
#include "verify/lfs/lfs.h"
#include "verify/theorems/theorems.h"
#include "verify/registry.h"
#include "verify/verify.h"

namespace drlab::verify {

struct EventCheckInput {
  const Pslg& input;
  const TriMesh& mesh;
  const Report& basic;
  const Options& options;  // engine, kappa_deg / kappa_hat_deg
  const LfsIndex& lfs;
  const EventLog& log;
  const EventReplay& replay;
  const InputAssumptions& assumptions;
};

// A row of verify/registry.h (its per-event checks).
using EventCheck = CheckRow;

// Lemma 3.3.6's second inequality, exactly: |p - q| >= 2 r_q sin(theta/2), r_q^2 = rq2, theta
// the angle yxz (the input segments (x, y) of p and (x, z) of q). Shared by the check and the
// reproducer's re-check (verify/report/reproducer.cpp).
bool lemma_3_3_6_separation_holds(const Point2& p, const Point2& q, const Rational& rq2, const Point2& x,
                                  const Point2& y, const Point2& z);

// Every per-event check, in the order `--theorems events` runs them.
const std::vector<const CheckRow*>& event_checks();
// Is `name` a per-event check or the group "events"?
bool is_event_check_name(const std::string& name);
// The per-event checks among `names` ("events" and "all" expand to every one).
std::vector<const EventCheck*> select_event_checks(const std::vector<std::string>& names);

}  // namespace drlab::verify
