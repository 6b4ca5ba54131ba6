// libFuzzer target: every engine of the registry (engine/engines/registry.h) on small PSLGs
// under tight budgets.
//
// Contract (engine/core/status.h, README "The command line"): a valid input meshed by any
// engine ends with a RunStatus — never an exception, a crash, undefined behaviour or a hang —
// within its budgets (--max-steiner, --time-limit); and a run that ends `ok` passes the exact
// verifier (verify/verify.h) in the engine's verify mode (its row's OutputKind), with the angle
// bounds its theorem guarantees under the input's θ* (engine/core/guarantees.h), as the main
// job checks them. Inputs that do not read or do not validate are the readers' target's
// business (fuzz_readers.cpp) and are skipped here.
//
// The cgal peer is not run: CGAL's mesher crashes inside its own code on valid inputs (README,
// "Fuzzing"), which takes the fuzzing process down with it; DRLAB_FUZZ_ENGINES=name,name,...
// chooses the engines to run (for example to fuzz cgal alone once it runs out of process).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/guarantees.h"
#include "engine/core/io.h"
#include "engine/engines/engine.h"
#include "engine/engines/domain.h"
#include "engine/engines/registry.h"
#include "engine/inspect/pslg_metrics.h"
#include "engine/kernel/validate.h"
#include "fuzz/fuzz_support.h"
#include "fuzz/known_violations.h"
#include "verify/verify.h"

namespace {

using namespace drlab;
using fuzz::violated;

// Small inputs keep one iteration (every engine) in milliseconds.
constexpr std::size_t kMaxPoints = 48;
constexpr std::uint64_t kMaxSteiner = 200;
constexpr double kTimeLimitS = 0.2;
// Wall-clock slack over the time limit before a run counts as having ignored its budget
// (generous: the build is instrumented by ASan and UBSan, and the machine may be shared).
constexpr double kOverrunS = 5.0;

std::vector<const engines::EngineRow*> engines_to_run() {
  std::vector<const engines::EngineRow*> rows;
  const char* chosen = std::getenv("DRLAB_FUZZ_ENGINES");
  for (const auto& row : engines::engine_registry()) {
    if (chosen != nullptr) {
      const std::string list = std::string(",") + chosen + ",";
      if (list.find("," + std::string(row.name) + ",") == std::string::npos) continue;
    } else if (row.id == engines::EngineId::Cgal) {
      continue;
    }
    rows.push_back(&row);
  }
  return rows;
}

std::string describe(const engines::EngineRow& row, const Pslg& g) {
  std::ostringstream out;
  out << "engine " << row.name << " on\n";
  write_poly(out, g);
  return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<const engines::EngineRow*> rows = engines_to_run();
  Pslg input;
  try {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    SourceMap where;
    input = parse_poly(in, "fuzz.poly", &where);
    if (!kernel::validate_pslg(input, where).empty()) return 0;
  } catch (const InputError&) {
    return 0;
  }
  if (input.points.size() > kMaxPoints || input.segments.size() > kMaxPoints) return 0;
  // drlab mesh refuses an empty domain before any engine runs (exit 2; engine/engines/domain.h).
  if (!engines::check_domain(input, SourceMap{}).problems.empty()) return 0;

  const nlohmann::json theta = inspect::pslg_info(input).at("min_input_angle");
  const double theta_deg = theta.is_null() ? 90.0 : theta.at("degrees").get<double>();

  for (const engines::EngineRow* row : rows) {
    engines::EngineOptions o;
    o.engine = row->id;
    o.min_angle_deg = row->natural_min_angle_deg;
    o.max_steiner = kMaxSteiner;
    o.time_limit_s = kTimeLimitS;
    engines::EngineRun run;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      run = engines::run_engine(input, o);
    } catch (const std::exception& e) {
      fuzz::known_or_violated({row->name, input, e.what()}, "a valid input made the engine throw (drlab mesh exits 3)",
                              e.what() + std::string("\n") + describe(*row, input));
      continue;
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (secs > kTimeLimitS + kOverrunS) {
      violated("the run outlasted its time limit of " + std::to_string(kTimeLimitS) + " s: " + std::to_string(secs) + " s",
               describe(*row, input));
    }
    if (run.status != RunStatus::Ok) continue;

    // chew's theorem also needs Chew's hypotheses, which the run checked (engine_report.chew).
    const bool chew_hypotheses = run.report.contains("chew") && run.report.at("chew").value("hypotheses_hold", false);
    const AngleBounds b = guaranteed_angles(row->guarantee, o.min_angle_deg, theta_deg, chew_hypotheses);
    verify::Options vo;
    vo.constrained = row->output == engines::OutputKind::ConstrainedDelaunay;
    // As in the corpus test: the margin absorbs the rounding of the double bound itself.
    // Clamped to [0, 180]: at θ* of 1e-10° (a flat triangle) the guaranteed minimum is below
    // the margin, and the verifier rightly refuses a negative bound.
    if (b.min_deg) vo.min_angle_deg = std::max(0.0, *b.min_deg - 1e-9);
    if (b.max_deg) vo.max_angle_deg = std::min(180.0, *b.max_deg + 1e-9);
    verify::Report report;
    try {
      report = verify::verify_mesh(input, run.mesh, vo);
    } catch (const std::exception& e) {
      violated("the verifier threw on an engine's output", e.what() + std::string("\n") + describe(*row, input));
    }
    if (!report.passed()) {
      std::string failed;
      for (const auto& c : report.checks) {
        if (!c.passed) failed += " " + c.name + " (" + c.summary + ")";
      }
      fuzz::known_or_violated({row->name, input, "", &run.mesh, failed}, "an `ok` run does not verify:" + failed,
                              describe(*row, input));
    }
  }
  return 0;
}
