// The registry of input generator families: every input family of the thesis, each a small,
// documented, deterministic function of its parameters and seed whose defaults reproduce the
// thesis figure it names (see generators/README.md for the table).
//
//   const auto& all = drlab::generators::families();            // what `generate --list` prints
//   Generated g = drlab::generators::generate("spiral", {{"k", "8"}}, 42);
//   // g.pslg is valid (checked by kernel::validate_pslg); g.params the resolved parameters.
//
// generate() throws ParameterError (message naming family, key and constraint) for an unknown
// family or key, a malformed or out-of-range value, a parameter set the family refuses, and a
// result that fails validation.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"
#include "generators/params.h"

namespace drlab::generators {

// What one family function builds.
struct Built {
  Pslg pslg;
  std::optional<TriMesh> mesh;  // spiral-mesh: the triangulation itself
  // Values the family chose for "auto" parameters (key -> value), merged into Generated::params.
  nlohmann::json chosen = nlohmann::json::object();
  // Family-specific facts about this output (the property the thesis states, where it can be
  // measured), recorded in the sidecar under "properties".
  nlohmann::json properties = nlohmann::json::object();
};

using FamilyFn = Built (*)(const Params&, std::uint64_t seed);

struct FamilyInfo {
  std::string name;             // e.g. "ping-pong"
  std::string figure;           // e.g. "Figure 5 (section 2.4)"; "" for families without a figure
  std::string description;      // one line
  std::string thesis_sentence;  // the sentence of the thesis it implements, or the choice made
  std::vector<ParamSpec> params;
  bool uses_seed = false;       // false: the output does not depend on the seed
  bool random_family = false;   // part of the random corpus
  FamilyFn make = nullptr;
};

// Every family, in the order of generators/README.md's table.
const std::vector<FamilyInfo>& families();
// nullptr when there is no such family.
const FamilyInfo* find_family(const std::string& name);

struct Generated {
  std::string family;
  std::string figure;
  Pslg pslg;
  std::optional<TriMesh> mesh;
  nlohmann::json params;      // resolved parameters, typed ("auto" replaced by the value chosen)
  std::string params_text;    // "key=value ..." in specification order (auto values as chosen)
  std::vector<std::pair<std::string, std::string>> param_texts;  // (key, text) pairs of params_text
  std::vector<std::string> auto_params;  // parameters whose value the family chose
  std::uint64_t seed = 0;
  nlohmann::json properties;  // counts, theta*, hull condition, family facts
};

// Resolves `settings` against the family's specifications, builds, validates (exact checks of
// kernel::validate_pslg) and measures. Throws ParameterError.
Generated generate(const std::string& name, const std::map<std::string, std::string>& settings,
                   std::uint64_t seed = 0);

// The same for "key=value" strings (as given to --set); a key given twice is refused.
std::map<std::string, std::string> parse_settings(const std::string& family, const std::vector<std::string>& sets);

}  // namespace drlab::generators
