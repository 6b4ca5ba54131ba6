// The random corpus: `drlab generate corpus --count N --seed S --out DIR` writes N inputs of the
// random families (random-polygon, random-segments, small-angle-fan, lake, in rotation), each
// with parameters drawn from (S, its index), for the engines' and experiments' tests.
//
//   DIR/NNNN-<family>.poly, DIR/NNNN-<family>.json   one generated input and its sidecar
//   DIR/corpus.json                                 the manifest (schema "drlab.corpus/2"):
//       {"schema", "context" (engine/core/envelope.h; version 2: it holds what version 1
//        called "drlab_version"), "count", "seed", "families",
//        "items": [{"index", "file", "family", "params", "seed", "counts", "theta_star_deg",
//                   "command"}]}
// Everything but each JSON's "context" is a function of (N, S) only. Parameter draws that a family refuses (e.g. a
// segment count that does not pack) are redrawn from the item's next sub-stream.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace drlab::generators {

inline constexpr const char* kCorpusSchema = "drlab.corpus/2";

struct CorpusItem {
  std::size_t index = 0;
  std::string family;
  std::map<std::string, std::string> settings;
  std::uint64_t seed = 0;
  std::string name;  // "NNNN-<family>" (the file stem)
};

// The families in the corpus, in rotation order.
const std::vector<std::string>& corpus_families();

// The parameters of item `index`, draw number `redraw` (0 first).
CorpusItem corpus_item(std::uint64_t seed, std::size_t index, int redraw = 0);

// The exact corpus (`drlab generate corpus --exact`, issue 22 requirement 2): every item a
// pythagorean-fans input (generators/pythagorean_fans.cpp), so Assumptions 2.2.1 (Omega = the
// hull) and 5.4.1 hold exactly on every item; its parameters are drawn from (seed, index):
// cols, rows in [2, 4], spokes_min in [2, 4], spokes_max in [spokes_min + 1, 10], angle_min
// in [2, 6] degrees (rounded to 0.01), tight_window 1, levels in [2, 5], boundary_fans in
// 3 of 4 items; every 4th item (index = 3 mod 4) is instead a Chapter III item, angle_min in
// [45, 50], spokes_max <= 6, on which Assumption 3.2.1 holds too. The manifest then has
// "kind": "exact" and "families": ["pythagorean-fans"].
CorpusItem exact_corpus_item(std::uint64_t seed, std::size_t index, int redraw = 0);

// Generates and writes the corpus (the thesis corpus above, or with `exact` the exact one) into
// `dir` (created if missing); returns the manifest, also written as DIR/corpus.json. Throws
// ParameterError if an item cannot be generated in 16 draws.
nlohmann::json write_corpus(const std::string& dir, std::size_t count, std::uint64_t seed, bool exact = false);

}  // namespace drlab::generators
