#include "engine/engines/replay.h"

#include <nlohmann/json.hpp>

#include "engine/core/diagnostics.h"
#include "engine/core/event_log_reader.h"
#include "engine/engines/refinement.h"
#include "engine/refine/events.h"

namespace drlab::engines {

ReplayResult replay_events(const Pslg& input, const std::string& path, bool whole_hull) {
  // The shared bounded, typed reader (engine/core/event_log_reader.h): the file's limits and
  // every field's type are checked there, with file:line, as verify's reader does (issue 26:
  // a type-confused field was a nlohmann type_error, exit 3).
  JsonLinesReader log(path);
  RefinementSetup s = setup_refinement(input);
  ReplayResult out;
  nlohmann::json e;
  while (log.next(e)) {
    if (e.contains("truncated")) {
      // The marker line of the event log's size budget (docs/events.md).
      log.fail("the log was cut by its size budget (drlab mesh --max-events-bytes) after " +
               std::to_string(log.line() - 1) + " events: a truncated log cannot rebuild the mesh");
    }
    const std::string kind = log.string_field(e, "kind");
    if (kind == "input" || kind == "rejected") {
      out.rejected += kind == "rejected";
      continue;
    }
    const Point2 p{log.number_field(e, "x"), log.number_field(e, "y")};
    const Index id = log.index_field(e, "id");
    mesh::InsertResult r;
    const auto k = parse_name(refine::kEventKindNames, kind);
    if (k && refine::is_split(*k)) {
      const auto [a, b] = log.index_pair_field(e, "subsegment");
      if (a >= s.tri.vertex_count() || b >= s.tri.vertex_count()) {
        log.fail("subsegment " + std::to_string(a) + "-" + std::to_string(b) + " names a vertex not yet committed");
      }
      r = s.tri.split_edge(a, b, p);
      if (!r.inserted) log.fail("subsegment " + std::to_string(a) + "-" + std::to_string(b) + " cannot be split here");
    } else if (k == refine::EventKind::Circumcenter || k == refine::EventKind::OffCenter) {
      r = s.tri.insert(p);
      if (!r.inserted) log.fail(std::string(refine::to_string(*k)) + " coincides with vertex " + std::to_string(r.vertex));
    } else {
      log.fail("unknown event kind '" + kind + "'");
    }
    if (r.vertex != id) {
      log.fail("logged id " + std::to_string(id) + " but replay assigned " + std::to_string(r.vertex));
    }
    ++out.committed;
  }
  out.mesh = s.tri.to_mesh(whole_hull);
  out.mesh.has_segment_markers = true;
  out.mesh.first_index = input.first_index;
  return out;
}

}  // namespace drlab::engines
