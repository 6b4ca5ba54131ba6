// Issue #12, requirement 3: a violated per-event inequality under satisfied hypotheses is a
// finding, and it is written out as a self-contained reproducer -- the input PSLG, the run's
// options, the step, the point p and the two points whose distance is the right side, the
// constant and both sides as the check computed them -- that `drlab verify --reproducer FILE`
// re-checks on its own, exactly: lfs(p)^2 against C^2 rhs^2 in GMP rationals with a fresh
// LfsIndex of the embedded input, without the log or the mesh.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/pslg.h"
#include "verify/verify.h"

namespace drlab::verify {

inline constexpr const char* kReproducerSchema = "drlab.reproducer/1";

// The reproducer of check `c`'s first violation (c.details["violation"], set by the per-event
// checks), or null when it has none.
nlohmann::json make_reproducer(const CheckResult& c, const Pslg& input, const Options& options);

// Issue #22 req 1: a false claim of the event log is event-replay's FAILS with a reproducer.
// `log_prefix`: the log's lines up to and including the event of the failing part's earliest
// witness (`part`, at `step`); the reproducer embeds them with the input (holes included) and
// the run's options, and the re-check replays them on its own: the claim is false when that
// part fails at that step. Parts decided at the end (final, final_state) have no event and no
// reproducer of this kind.
nlohmann::json make_replay_reproducer(const CheckResult& replay, const Pslg& input, const Options& options,
                                      const std::string& part, std::uint64_t step, const std::string& log_prefix);
// The earliest event-level witness of a failed event-replay check: its part, step and log line
// (0 when there is none: no reproducer).
struct ReplayWitness {
  std::string part;
  std::uint64_t step = 0, line = 0;
};
ReplayWitness earliest_replay_witness(const CheckResult& replay);

// A reproducer as read from its file, every field the re-check needs typed (the form decides
// which): the embedded input with the lines of its points and segments, so that the caller
// validates it as an input file (drlab verify: the checks drlab mesh applies, naming the
// reproducer's lines), and the violation's points and constants.
struct Reproducer {
  std::string check;
  std::uint64_t step = 0;
  std::string form = "lfs";  // "lfs", "lemma-3.3.6", "lengths" or "replay"
  Pslg input;
  // replay: the log's lines up to the false claim, the replay part that must fail at `step`,
  // and the run's options (engine, kappa, kappa-hat, disc, size bounds, Chew's h).
  std::string log_text, part;
  Options options;
  SourceMap where;
  // lfs: lfs(p) against constant * |a - b| (halved when half).
  // lemma-3.3.6: p, q on the subsegments ab, cd; the corner x with y, z.
  // lengths: lhs_factor |a - b| against rhs_factor |c - d|, strictly or not.
  Point2 p, q, a, b, c, d, x, y, z;
  bool half = false, strict = false;
  double constant = 0, lhs_factor = 0, rhs_factor = 0;
};
// Reads a reproducer through the bounded typed reader (engine/core/json_input.h: a FIFO
// refused, the input limits, nesting, numbers beyond double range). A missing or mistyped field,
// a segment naming no input point, a negative factor: an InputError naming the file, the line
// and the field (the CLI exits 2), never a nlohmann exception. The embedded input is not
// validated here (drlab_verify links no engine code): that is the caller's.
Reproducer read_reproducer(const std::string& path);
Reproducer parse_reproducer(std::string text, const std::string& name);

struct Recheck {
  bool violated = false;  // lfs(p) > C rhs(p), exactly
  nlohmann::json report;  // lfs(p)^2, rhs(p)^2, C, the verdict
};
// Re-checks a reproducer read so, whose embedded input is a valid PSLG.
Recheck recheck_reproducer(const Reproducer& reproducer);
// The same for a reproducer as make_reproducer returns it (its text parsed as a file named
// "<reproducer>"); throws InputError when it is malformed.
Recheck recheck_reproducer(const nlohmann::json& reproducer);

}  // namespace drlab::verify
