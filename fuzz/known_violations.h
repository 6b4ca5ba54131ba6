// Contract violations of the mesh target that are known, reproduced by a committed seed
// (fuzz/seeds/fuzz_mesh/) and listed in README's "Fuzzing", and whose fix belongs to code
// this harness does not own (the triangulation, the refinement engines, the cgal peer).
// Each is matched narrowly — by what went wrong and by a property of the input or the output
// that characterises it — so that it cannot hide a different violation that looks alike.
//
// By default a known violation is counted and reported once per process on stderr, and
// fuzzing goes on past it (otherwise every run stops at the same input and finds nothing
// else); DRLAB_FUZZ_STRICT=1 makes it a crash like any other. When a fix lands, its entry
// goes, and the committed seed keeps the fix from regressing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>

#include "engine/core/pslg.h"
#include "engine/kernel/predicates.h"
#include "fuzz/fuzz_support.h"

namespace drlab::fuzz {

// What a run of one engine on one valid input did wrong.
struct Outcome {
  std::string_view engine;
  const Pslg& input;
  std::string_view exception;     // what() of an exception the engine threw, else empty
  const TriMesh* mesh = nullptr;  // the `ok` mesh that did not verify, else null
  std::string_view failed_checks; // the verifier's failed checks, with their summaries
};

inline bool all_points_collinear(const Pslg& g) {
  for (std::size_t i = 2; i < g.points.size(); ++i) {
    if (kernel::orient2d(g.points[0], g.points[1], g.points[i]) != kernel::Sign::Zero) return false;
  }
  return true;
}

struct KnownViolation {
  const char* name;   // as in README's "Fuzzing"
  const char* what;
  bool (*matches)(const Outcome&);
};

inline const KnownViolation kKnownViolations[] = {
    {"collinear-input",
     "every input point on one line, with segments: the triangulation throws 'insert_constraint: endpoint is not "
     "a triangulated vertex' (drlab mesh exits 3), for every engine",
     [](const Outcome& o) {
       return o.exception.find("insert_constraint: endpoint is not a triangulated vertex") != std::string_view::npos &&
              all_points_collinear(o.input);
     }},
    {"hole-empties-the-domain",
     "a hole seed whose region is the whole domain: the run ends ok with no triangle, and the verifier's domain "
     "has non-zero area",
     [](const Outcome& o) { return o.mesh != nullptr && o.mesh->triangles.empty() && !o.input.holes.empty(); }},
    {"segments-bounding-no-domain",
     "segments with the domain on neither side (enclosing nothing, or between two removed regions): the engine "
     "leaves them out and ends ok, the verifier's domain has the mesh's area but it wants every segment as a "
     "chain of mesh edges, so conformality fails (and the complex check cannot orient their sides)",
     [](const Outcome& o) {
       const std::string_view f = o.failed_checks;
       const auto has = [&](std::string_view t) { return f.find(t) != std::string_view::npos; };
       // The complex check fails only in its domain sides, undetermined (so its area part passes,
       // within the tolerance for rounded Steiner points); conformality only for missing chains.
       return o.mesh != nullptr && f.starts_with(" complex (defects: domain_sides 0 (+undetermined); area difference ") &&
              has(") conformality (") && has(" segment(s) without chain, 0 beyond tolerance") && !has(" delaunay (") &&
              !has(" angles (") && !has(" holes (");
     }},
};

inline bool strict_mode() {
  static const bool strict = [] {
    const char* s = std::getenv("DRLAB_FUZZ_STRICT");
    return s != nullptr && std::string_view(s) == "1";
  }();
  return strict;
}

inline void report_known_once(const char* name, const char* what, const std::string& detail) {
  static std::set<std::string> reported;
  if (reported.insert(name).second) {
    std::fprintf(stderr, "\n=== drlab fuzz: known violation '%s' (%s), reported once, not fatal without "
                         "DRLAB_FUZZ_STRICT=1\n%s\n", name, what, detail.c_str());
  }
}

// Returns when `o` is a known violation (after reporting it, once per name), else traps.
inline void known_or_violated(const Outcome& o, const std::string& contract, const std::string& detail) {
  if (!strict_mode()) {
    for (const KnownViolation& k : kKnownViolations) {
      if (!k.matches(o)) continue;
      report_known_once(k.name, k.what, contract + "\n" + detail);
      return;
    }
  }
  violated(contract, detail);
}

}  // namespace drlab::fuzz
