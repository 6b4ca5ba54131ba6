// Experiment suites (issue #13): `drlab suite CONFIG --out DIR` expands a configuration of
// studies -- input family x parameter grid x seeds (or input files) x engine x option grid x
// checks -- into cases, and runs each case as drlab's own subcommands in child processes
// (generate, mesh, verify), the way a cluster scheduler runs jobs:
//
//   * isolated: a case that crashes or hangs is a recorded outcome (`crashed`, `killed`),
//     never the suite's end; every step has a wall-clock bound beyond the engine's own budget;
//   * parallel: up to --jobs cases at once (default: every core), verify at one thread each;
//   * resumable: a case lives in DIR/cases/ID/, ID a hash of its input and options (and a
//     file input's bytes); a case.json whose ID matches and that says complete is kept, so an
//     interrupted suite continues where it stopped;
//   * distributable: --shard i/N takes every N-th case of the expansion order from i, so N
//     machines (a Slurm job array, experiments/suite.sbatch; MPI ranks, drlab-suite-mpi) run
//     disjoint parts into one DIR, and --merge writes the summary once every case is there.
//
// The runner meets the engines and the verifier only through their command lines, files and
// JSON (run.json, verify.json, the mesh files): it links drlab_core and nothing above it, so
// what a suite measures is what a user running the commands by hand would get.
//
// Schemas: the configuration drlab.suite-config/1 (docs/suite.md), each case drlab.suite-case/1,
// the summary drlab.suite-summary/1; every output a versioned envelope with `context`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace drlab::suite {

inline constexpr const char* kConfigSchema = "drlab.suite-config/1";
inline constexpr const char* kCaseSchema = "drlab.suite-case/1";
inline constexpr const char* kSummarySchema = "drlab.suite-summary/1";

// One case of the expansion: everything that decides its outcome, as explicit fields.
struct Case {
  std::size_t index = 0;  // in expansion order (studies, inputs, seeds, engines, options)
  std::string study;
  // {"generator": FAMILY, "params": {...}, "seed": S} or {"file": PATH, "bytes_hash": H}
  nlohmann::json input;
  std::string engine;
  nlohmann::json options;  // mesh options by name (min_angle, augment, ...), one grid point
  nlohmann::json checks;   // {"verify": bool, "theorems": [...], "events": bool, "time_limit_s": S}
  std::string id;          // 16 hex digits: FNV-1a 64 of the canonical JSON of the fields above
};

// A study's "bisect" block (docs/suite.md): for each input x engine x grid point the runner
// searches `option` on [low, high] for a switch between a value whose case ends `ok` and one
// whose case does not (budget-exhausted, precision-floor, ...), halving the bracket until it
// is at most `tolerance` wide or `max_probes` cases have run. Each probe is an ordinary case
// (its id hashes its options, the probed value included), so a resumed, sharded or merged
// suite replays the same search from the finished probes and runs only what is missing. The
// search finds *a* switch, the one bisection reaches: where termination is not monotone in
// the option a grid study shows the rest.
inline constexpr std::size_t kMaxProbes = 60;
// The most cases (grid points plus bisections) one configuration may expand to, counted
// before any is made (docs/suite.md); beyond it the configuration is refused, exit 2, with
// the count. A million cases is days of a cluster; 10^12 seeds would be memory until bad_alloc.
inline constexpr std::uint64_t kMaxCases = 1000000;
struct Bisection {
  std::size_t index = 0;  // among the configuration's bisections (a shard takes index % N)
  std::string study;
  nlohmann::json input;
  std::string engine;
  nlohmann::json options;  // the grid point, without `option`
  nlohmann::json checks;
  std::string option;
  double low = 0, high = 0, tolerance = 0;
  std::size_t max_probes = 24;
};

// What the configuration may name, supplied by the CLI (which knows the registries).
struct Known {
  std::vector<std::string> engines;
  std::vector<std::string> families;
  // drlab suite --define NAME=VALUE: ${NAME} in a file input's path becomes VALUE.
  std::map<std::string, std::string> defines;
};

struct Config {
  std::string path;
  std::string name;
  std::string description;
  bool quick = false;  // each study's "quick" overrides applied (drlab suite --quick)
  std::string hash;  // of the configuration's canonical JSON
  std::vector<Case> cases;
  std::vector<Bisection> bisections;
  // Studies left out because a --define they require was not given: {study, missing_defines, why}.
  std::vector<nlohmann::json> skipped;
};

// The case of the given fields, its id their hash (also a bisection's probes).
Case make_case(const std::string& study, const nlohmann::json& input, const std::string& engine,
               const nlohmann::json& options, const nlohmann::json& checks, std::size_t index);

// Parses and expands a configuration file. Throws InputError (engine/core/diagnostics.h)
// naming the file, the line for a JSON syntax error, and the JSON pointer of a wrong field.
// File inputs are resolved relative to the configuration's directory. `quick`: a study's
// "quick" object, when it has one, replaces its inputs / engines / options / checks (smaller
// sizes for a short run of the same studies).
Config load_config(const std::string& path, const Known& known, bool quick = false);
// The same from the configuration's text (`path` names it in messages and anchors its relative
// file inputs; the fuzz target fuzz_json_readers).
Config parse_config(const std::string& text, const std::string& path, const Known& known, bool quick = false);

struct Shard {
  std::size_t index = 0, count = 1;  // this shard runs the cases with index % count == index
};

struct RunOptions {
  std::string drlab;       // the drlab executable the steps run (default: this process's)
  std::string out;         // the suite directory
  unsigned jobs = 0;       // 0: every core
  Shard shard;
  bool progress = false;   // a progress line on stderr (the CLI turns it on for a terminal)
  bool merge_only = false; // write the summary from the finished cases; run nothing
  bool quiet = false;
  double grace_s = 30;     // a mesh step may run this long past its time_limit before it is killed
};

struct RunTally {
  std::size_t total = 0, ran = 0, resumed = 0, failed = 0, missing = 0;
  std::string summary_path;
};

// Runs (or, with merge_only, collects) the suite and writes the summary. Returns the tally;
// a case's failure is in its case.json and the summary, not an exception.
RunTally run_suite(const Config& config, const RunOptions& options, std::ostream& log);

// Runs those of `cases` without a trusted DIR/cases/ID/case.json, as run_suite runs a suite's
// cases (each a chain of drlab's own steps, bounded and isolated, options.jobs at once; a
// finished case is not run again), and returns every case's case.json in order (null for one
// left unfinished: an environment failure ends the call by OutputError first). No summary is
// written, no lock taken: the caller holds the directory (drlab search, experiments/search/).
// `config` names the suite in the case.json and anchors relative file inputs. The ids of
// `cases` must be distinct. Throws Interrupted as run_suite does.
std::vector<nlohmann::json> run_cases(const Config& config, const std::vector<Case>& cases, const RunOptions& options,
                                      std::ostream& log);

// The case.json of a case finished under DIR (options.out of run_cases), when it can stand for
// the case (the checks resume applies: its outcome agrees with its run.json and verify.json);
// null otherwise. What a shard of a search polls for the cases of the other shards.
nlohmann::json finished_case(const std::string& out, const Case& c);

// One runner at a time per shard of an --out directory: an exclusive flock on DIR/.lock-I-of-N,
// released when the process ends however it ends. Throws OutputError naming the holder's pid
// (`what`: "suite", "search", the command the refusal names).
class SuiteLock {
 public:
  SuiteLock(const std::filesystem::path& dir, const Shard& shard, const std::string& what);
  ~SuiteLock();
  SuiteLock(const SuiteLock&) = delete;
  SuiteLock& operator=(const SuiteLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// SIGINT or SIGTERM stopped the suite: the running steps were killed and their cases left
// unfinished; the finished ones stay, so the same command resumes (the CLI exits 130).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Keeps only the cases and bisections of the named studies (drlab suite --study; a name or a
// shell pattern, "figure-30-*"). Throws
// std::invalid_argument naming the unknown study and the configuration's studies.
void select_studies(Config& config, const std::vector<std::string>& studies);

// A summary's case rows as CSV (DIR/summary.csv, docs/suite.md): one column per scalar field
// of a row, nested objects flattened with dots (options.min_angle, angles_deg.min,
// counts_by_kind.circumcenter, worst_ratios.NAME), the columns the union over the rows in a
// fixed order; an empty cell is a null.
std::string summary_csv(const nlohmann::json& summary);

// Parses "i/N" (0 <= i < N). Throws std::invalid_argument.
Shard parse_shard(const std::string& text);

// The metrics of a finished mesh directory (run.json, mesh.node/.ele) and verify.json: counts
// by vertex kind, angle extremes, a one-degree histogram of triangle minimum angles, the per-
// theorem worst ratios. Exposed for tests.
nlohmann::json case_metrics(const std::string& mesh_dir, const std::string& verify_json);

}  // namespace drlab::suite
