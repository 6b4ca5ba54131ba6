// The registry of engines: every engine `drlab mesh --engine NAME` runs is one row — its
// name, the thesis section it implements, its policies, whether it writes an event log, what
// --min-angle means for it, what kind of triangulation it outputs (and so how `drlab verify`
// checks it) and the output-angle theorem that applies (engine/core/guarantees.h). The CLI's
// choices and help, `drlab engines`, the main job, the tests and the README's engine table
// all iterate it, as the generators' registry (generators/registry.h) does for inputs.
//
// Adding a refinement engine is one row in registry.cpp — run_refined<Split, Quality,
// Steiner, Encroach> over existing policies — plus one header for each new policy
// (docs/adding-an-engine.md walks through an example).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/enum_table.h"
#include "engine/core/guarantees.h"
#include "engine/engines/engine.h"

namespace drlab::engines {


// What --min-angle sets for an engine.
enum class MinAngleMeaning { Kappa, KappaHat, CgalShapeBound, Unused };
inline constexpr EnumName<MinAngleMeaning> kMinAngleMeaningNames[] = {
    {MinAngleMeaning::Kappa, "kappa"},
    {MinAngleMeaning::KappaHat, "kappa-hat"},
    {MinAngleMeaning::CgalShapeBound, "cgal-shape-bound"},
    {MinAngleMeaning::Unused, "unused"},
};

// The triangulation an engine outputs, which decides how `drlab verify` checks it.
enum class OutputKind { ConformingDelaunay, ConstrainedDelaunay };
inline constexpr EnumName<OutputKind> kOutputKindNames[] = {
    {OutputKind::ConformingDelaunay, "conforming-delaunay"},
    {OutputKind::ConstrainedDelaunay, "constrained-delaunay"},
};

struct PolicyNames {
  std::string_view split, quality, steiner, encroachment;  // "" for engines without the loop
};

struct EngineRow {
  EngineId id;
  std::string_view name;         // what --engine takes
  std::string_view section;      // the thesis section it implements
  std::string_view description;  // one line, for --help and the README
  EngineRun (*run)(const Pslg&, const EngineOptions&);
  PolicyNames policies;
  bool event_log;                // writes DIR/events.jsonl with --events
  MinAngleMeaning min_angle;
  double natural_min_angle_deg;  // the value its theorem is stated for (main job, tests)
  OutputKind output;
  AngleGuarantee guarantee;
};

// Every engine, in the README's order.
const std::vector<EngineRow>& engine_registry();
// nullptr when there is no such engine.
const EngineRow* find_engine(std::string_view name);
const EngineRow& engine_row(EngineId id);
// The id of the engine named `name`; throws std::invalid_argument naming the known engines.
EngineId engine_id(std::string_view name);
// "cdt, ruppert, …"
std::string engine_names();

// `drlab engines --json`: the registry as data.
nlohmann::json engine_registry_json();
// The README's engine table (Markdown), generated from the rows.
std::string engine_table_markdown();

}  // namespace drlab::engines
