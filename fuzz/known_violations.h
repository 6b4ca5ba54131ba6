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
#include <array>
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

struct KnownViolation {
  const char* name;   // as in README's "Fuzzing"
  const char* what;
  bool (*matches)(const Outcome&);
};

// Empty: the last entries (collinear-input, hole-empties-the-domain,
// segments-bounding-no-domain) were fixed by the domain check of engine/engines/domain.h
// (an empty domain is an input error, exit 2) and by leaving segments with the domain on
// neither side out of the output and out of the verifier's conformality; their seeds stay in
// fuzz/seeds/fuzz_mesh/ as regression inputs. An entry needs a committed seed and a README line.
inline constexpr std::array<KnownViolation, 0> kKnownViolations{};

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
