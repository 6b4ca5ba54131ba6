#include "engine/engines/replay.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/diagnostics.h"
#include "engine/engines/refinement.h"
#include "engine/refine/events.h"

namespace drlab::engines {

ReplayResult replay_events(const Pslg& input, const std::string& path, bool whole_hull) {
  std::ifstream in(path);
  if (!in) {
    Diagnostics d;
    d.add(path, 0, "cannot open events file");
    throw InputError(std::move(d));
  }
  RefinementSetup s = setup_refinement(input);
  ReplayResult out;
  std::string line;
  int lineno = 0;
  auto fail = [&](const std::string& msg) {
    Diagnostics d;
    d.add(path, lineno, msg);
    throw InputError(std::move(d));
  };
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    nlohmann::json e;
    try {
      e = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& ex) {
      fail(std::string("not a JSON object: ") + ex.what());
    }
    if (e.is_object() && e.contains("truncated")) {
      // The marker line of the event log's size budget (docs/events.md).
      fail("the log was cut by its size budget (drlab mesh --max-events-bytes) after " +
           std::to_string(lineno - 1) + " events: a truncated log cannot rebuild the mesh");
    }
    if (!e.is_object() || !e.contains("kind")) fail("event without a kind");
    const std::string kind = e["kind"].get<std::string>();
    if (kind == "input" || kind == "rejected") {
      out.rejected += kind == "rejected";
      continue;
    }
    if (!e.contains("x") || !e.contains("y") || !e.contains("id")) fail("committed event without id, x, y");
    const Point2 p{e["x"].get<double>(), e["y"].get<double>()};
    const auto id = e["id"].get<Index>();
    mesh::InsertResult r;
    const auto k = parse_name(refine::kEventKindNames, kind);
    if (k && refine::is_split(*k)) {
      if (!e.contains("subsegment")) fail("split event without subsegment");
      const auto a = e["subsegment"][0].get<Index>(), b = e["subsegment"][1].get<Index>();
      r = s.tri.split_edge(a, b, p);
      if (!r.inserted) fail("subsegment " + std::to_string(a) + "-" + std::to_string(b) + " cannot be split here");
    } else if (k == refine::EventKind::Circumcenter) {
      r = s.tri.insert(p);
      if (!r.inserted) fail("circumcenter coincides with vertex " + std::to_string(r.vertex));
    } else {
      fail("unknown event kind '" + kind + "'");
    }
    if (r.vertex != id) {
      fail("logged id " + std::to_string(id) + " but replay assigned " + std::to_string(r.vertex));
    }
    ++out.committed;
  }
  out.mesh = s.tri.to_mesh(whole_hull);
  out.mesh.has_segment_markers = true;
  out.mesh.first_index = input.first_index;
  return out;
}

}  // namespace drlab::engines
