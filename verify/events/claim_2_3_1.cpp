#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "verify/events/support.h"
#include "verify/hypotheses/constants.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify::per_event {

// ---- Claim 2.3.1 ---------------------------------------------------------------------------

CheckResult claim_2_3_1(const EventCheckInput& in, Check& check) {
  // The mesh covers exactly the domain (complex + holes): a vertex lies in the closed domain
  // when a mesh triangle uses it, and a committed point no triangle uses is outside it (the
  // engines keep every committed point as a vertex: the final_set part of the replay).
  std::vector<std::uint8_t> used(in.mesh.points.size(), 0);
  for (const TriMesh::Triangle& t : in.mesh.triangles) {
    for (Index v : t.v) {
      if (v < used.size()) used[v] = 1;
    }
  }
  Part part{"in_domain", "each committed circumcenter is a vertex of a triangle of the mesh, which covers exactly the "
                         "domain"};
  std::size_t items = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (e.kind != LoggedKind::Circumcenter) continue;
    ++items;
    if (e.id >= used.size() || used[e.id] == 0) {
      part.add([&] { return Json{{"step", e.step}, {"line", e.line}, {"id", e.id}, {"x", e.p.x}, {"y", e.p.y}}; });
    }
  }
  CheckResult r = check.result();
  set_decided(r, part.count, part.undecidable ? 1 : 0);
  check.details["applicable"] = true;
  check.details["events_checked"] = items;
  check.details["parts"] = Json::array({part.to_json()});
  r.details = std::move(check.details);
  r.worst = Json{{"outside", part.count}};
  if (!part.witnesses.empty()) r.witness = part.witnesses[0];
  r.summary = std::string(r.passed ? "holds" : "FAILS") + ": " + std::to_string(part.count) + " of " +
              std::to_string(items) + " committed circumcenters outside the domain";
  return r;
}

}  // namespace drlab::verify::per_event
