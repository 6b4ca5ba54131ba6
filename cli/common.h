// Shared plumbing of the subcommands: loading a PSLG (read + exact validation, all
// problems reported, nothing half-loaded, within the run's deadline), writing JSON
// atomically, the validators every numeric option goes through, and the output-path
// checks that make an unusable --out a usage error (exit 2) before anything is written.
// The envelope every JSON output opens with is engine/core/envelope.h.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/budget.h"
#include "engine/core/pslg.h"

namespace drlab::cli {

// Reads a .poly (or .node) file and validates it; throws InputError listing every problem,
// or TimeBudgetExceeded (engine/core/budget.h) when `deadline` passes first.
// `where`, when given, receives the file's lines of every item (for later input checks).
Pslg load_pslg(const std::string& path, const Deadline& deadline = Deadline{}, SourceMap* where = nullptr);

// f() computed within `seconds`, in a child process killed at the deadline (fork; the result
// comes back as JSON through a pipe), or nullopt when it did not finish, failed or threw. For
// work without a budget of its own that must not outlast the command's (issue 26: drlab info's
// assumption classes, the cgal peer's output check): a value that is not computed is reported as
// not computed, never guessed.
std::optional<nlohmann::json> json_within(double seconds, const std::function<nlohmann::json()>& f);

// Writes `j` (pretty, 2-space indent, trailing newline) through AtomicFile
// (engine/core/atomic_file.h). Throws OutputError.
void write_json(const std::string& path, const nlohmann::json& j);

// Peak resident set size of this process in bytes (getrusage).
long long peak_rss_bytes();

// When the command began (set first thing in main): every time budget counts from here,
// so that reading and validating the input are inside --time-limit.
std::chrono::steady_clock::time_point program_start();
void set_program_start();

// ---------------------------------------------------------------------------------------
// Option validators. Every numeric option of every subcommand takes one of these, so its
// range is in --help (the validator's description, "FLOAT in [0, 60]") and a value outside
// it is exit 2 with a message naming the option and the range, e.g.
//   --min-angle: 180 is not in [0, 60]
// NaN and infinities are outside every range (a comparison with NaN is false, which is
// why CLI::Range alone would let NaN through).
// ---------------------------------------------------------------------------------------

// A finite double in [lo, hi].
CLI::Validator real_in(double lo, double hi);
// A non-negative integer in [lo, hi], written as decimal digits or as a number whose value is
// an integer ("1e9", "2.5e3"); the string is rewritten to its digits for CLI11's conversion,
// so attach it with ->transform() (->check() would discard the rewrite).
CLI::Validator count_in(std::uint64_t hi, std::uint64_t lo = 0);
// Decimal digits of a value below 2^64 (seeds).
CLI::Validator uint64_digits();

// The documented ranges (README, "The contract").
inline constexpr double kMaxMinAngleDeg = 60;         // a triangle's smallest angle is at most 60°
inline constexpr double kMaxTimeLimitS = 604800;      // one week
inline constexpr std::uint64_t kMaxSteinerLimit = 4000000000ULL;  // vertex ids are 32-bit (Index)
inline constexpr std::uint64_t kDefaultMaxEventsBytes = 1ULL << 30;  // 1 GiB
inline constexpr std::uint64_t kMaxEventsBytesLimit = 1ULL << 40;    // 1 TiB
inline constexpr std::uint64_t kMaxCorpusCount = 1000000;

// ---------------------------------------------------------------------------------------
// Output paths. An --out that cannot be used (empty, too long, a directory where a file
// is wanted or a file where a directory is, under a file, not writable, a device such as
// /dev/null) is a usage error: these throw OutputError naming the path, and main maps
// OutputError to exit 2. They run before a command does its work, so nothing is written.
// ---------------------------------------------------------------------------------------

// --out names a file to write: its directory must exist (or be creatable when
// `create_parent`) and be writable, and the path must not be an existing non-regular file.
void check_output_file(const std::string& path, bool create_parent = false);
// --out names a directory (created if missing) that files are written into.
void check_output_directory(const std::string& path);

}  // namespace drlab::cli

namespace drlab::cli {

// A directory's outputs written as one: every file goes first into a hidden staging
// directory inside DIR (".drlab-staging-PID"), each through AtomicFile, and only when all
// of them are complete are they renamed into DIR, in the order given (run.json last, so a
// reader that sees run.json sees the files it names). A failure on any file (a full disk)
// leaves DIR as it was: the destructor removes the staging directory unless commit() ran.
//
// With `owned` (the names of every file the command may write there: drlab mesh's), DIR is
// the run's alone ("one run, one directory"): the constructor refuses (OutputError, exit 2,
// nothing written) a DIR holding any other entry but another process's staging directory,
// and commit() removes the owned files this run did not write, so that DIR holds exactly
// the files of this run. A file that is not drlab's is never removed.
class StagedOutput {
 public:
  // Creates DIR if missing (OutputError naming it when that fails or DIR is unusable).
  explicit StagedOutput(const std::string& dir, std::vector<std::string> owned = {});
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  // Where to write `name` now.
  [[nodiscard]] std::string staged(const std::string& name) const;
  // Renames every staged file in `names` into DIR, in order. Throws OutputError.
  void commit(const std::vector<std::string>& names);

 private:
  std::string dir_, staging_;
  std::vector<std::string> owned_;
  bool committed_ = false;
};

}  // namespace drlab::cli
