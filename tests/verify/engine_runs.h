// One engine run with its event log, for the tests that check the verifier on real logs
// (test_event_checks, test_event_replay_rederive, test_exact_input_runs): the PSLG the engine
// meshed (its domain), the mesh, the log's text, and what run.json would say of the run.
// Test-only: these tests link the engines to make the logs; the verifier never does.
#pragma once

#include <sstream>
#include <string>

#include "engine/core/pslg.h"
#include "engine/engines/domain.h"
#include "engine/engines/engine.h"

namespace drlab::verify::testing {

struct EngineRunWithLog {
  Pslg meshed;         // the PSLG the engine meshed (engines::meshed_pslg of the input)
  TriMesh mesh;
  std::string events;  // the event log, as `drlab mesh --events` writes it
  std::string status;  // the run's status, as run.json says it
  double h = 0;        // chew: the h it used (engine_report.h)
};

inline EngineRunWithLog run_engine_with_log(const Pslg& input, engines::EngineOptions o) {
  std::ostringstream events;
  o.events = &events;
  EngineRunWithLog out;
  out.meshed = engines::meshed_pslg(input, o.domain).pslg;
  const engines::EngineRun run = engines::run_engine(input, o);
  out.mesh = run.mesh;
  out.status = std::string(to_string(run.status));
  if (run.report.contains("h") && run.report.at("h").is_number()) out.h = run.report.at("h").get<double>();
  out.events = events.str();
  return out;
}

}  // namespace drlab::verify::testing
