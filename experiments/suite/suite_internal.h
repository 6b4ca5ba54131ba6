// Pieces of the suite runner shared between its files (not part of its interface).
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/suite/suite.h"

namespace drlab::suite {

// FNV-1a 64 of `bytes` as 16 hex digits: case ids and file fingerprints (not a security hash:
// it names directories, and a collision within one suite is reported, not silent).
std::string fnv1a_hex(std::string_view bytes);

// The JSON in `path`, or null when it is missing or not JSON (a step that died mid-write leaves
// no file: the writers are atomic).
nlohmann::json read_json_or_null(const std::filesystem::path& path);

// The command lines of a case's steps (argv without the executable).
std::vector<std::string> generate_args(const Case& c, const std::string& out_poly);
std::vector<std::string> mesh_args(const Case& c, const std::string& input, const std::string& out_dir);
// From the run's own record (run.json): its verify mode, the guarantee's angle bounds, the
// theorem lists of the case, the event log, kappa / kappa-hat and the augmented PSLG -- what
// scripts/main.sh's verify_args derives, for the same reasons.
std::vector<std::string> verify_args(const Case& c, const std::string& mesh_dir, const nlohmann::json& run,
                                     const std::string& out_json);

// One bisection (suite.h, Bisection) replayed from its finished probes: `finished` returns a
// probe's complete case.json or null. `needed` holds the probe(s) to run next (empty: the
// search is over, or waits on nothing); `ran` the finished probes' case.json in order (what the
// summary lists, read once); `record` the
// summary's entry (status running, bracketed, probe-limit, fails-at-low, terminates-at-high or
// error; the bracket [terminating, failing]; every probe's value, id and outcome). Probe k of
// bisection i has index first_index + k.
struct BisectionState {
  std::vector<Case> needed;
  std::vector<nlohmann::json> ran;
  nlohmann::json record;
};
BisectionState replay_bisection(const Bisection& b, std::size_t first_index,
                                const std::function<nlohmann::json(const Case&)>& finished);

}  // namespace drlab::suite
