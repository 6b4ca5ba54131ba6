// Issue #12, requirement 3: a violated per-event inequality under satisfied hypotheses is a
// finding, and it is written out as a self-contained reproducer -- the input PSLG, the run's
// options, the step, the point p and the two points whose distance is the right side, the
// constant and both sides as the check computed them -- that `drlab verify --reproducer FILE`
// re-checks on its own, exactly: lfs(p)^2 against C^2 rhs^2 in GMP rationals with a fresh
// LfsIndex of the embedded input, without the log or the mesh.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/pslg.h"
#include "verify/verify.h"

namespace drlab::verify {

inline constexpr const char* kReproducerSchema = "drlab.reproducer/1";

// The reproducer of check `c`'s first violation (c.details["violation"], set by the per-event
// checks), or null when it has none.
nlohmann::json make_reproducer(const CheckResult& c, const Pslg& input, const Options& options);

struct Recheck {
  bool violated = false;  // lfs(p) > C rhs(p), exactly
  nlohmann::json report;  // lfs(p)^2, rhs(p)^2, C, the verdict
};
// Re-checks a reproducer; throws std::invalid_argument naming what is missing or malformed.
Recheck recheck_reproducer(const nlohmann::json& reproducer);

}  // namespace drlab::verify
