// How a run ended. Every engine run ends with exactly one of these, and each is a claim
// (README, "A status is a claim"): `ok` — the engine's termination condition was reached
// (and `drlab verify` is expected to agree); `budget-exhausted` — --max-steiner or
// --time-limit stopped it first; `precision-floor` — the next point could not be resolved
// by double coordinates (it coincides with, or lies within a few ulps of, a committed
// point, or a split would fold the mesh); `peer-failed` — a reference peer run as a black
// box (the cgal engine, engine/engines/cgal/) crashed (a signal), threw, ran out of its
// memory limit or overran the time budget, and was stopped: there is no mesh, and
// engine_report says why (status_detail, peer); `interrupted` — SIGINT or SIGTERM asked the
// command to stop (engine/core/interrupt.h) and the run ended at the next step: the mesh is
// the state at that step, as for budget-exhausted.
#pragma once

#include <ostream>
#include <string_view>

#include "engine/core/enum_table.h"

namespace drlab {

enum class RunStatus { Ok, BudgetExhausted, PrecisionFloor, PeerFailed, Interrupted };

inline constexpr EnumName<RunStatus> kRunStatusNames[] = {
    {RunStatus::Ok, "ok"},
    {RunStatus::BudgetExhausted, "budget-exhausted"},
    {RunStatus::PrecisionFloor, "precision-floor"},
    {RunStatus::PeerFailed, "peer-failed"},
    {RunStatus::Interrupted, "interrupted"},
};

constexpr std::string_view to_string(RunStatus s) { return name_of(kRunStatusNames, s); }
inline std::ostream& operator<<(std::ostream& out, RunStatus s) { return out << to_string(s); }

}  // namespace drlab
