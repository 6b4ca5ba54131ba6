#include "generators/output.h"

#include <algorithm>
#include <sstream>

#include "drlab/version.h"
#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "engine/core/io.h"

namespace drlab::generators {

std::string output_stem(const std::string& out_path) {
  const std::string suffix = ".poly";
  if (out_path.size() > suffix.size() && out_path.compare(out_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return out_path.substr(0, out_path.size() - suffix.size());
  return out_path;
}

std::string command_line(const Generated& g) {
  std::string cmd = "drlab generate " + g.family;
  for (const auto& [key, text] : g.param_texts) {
    const bool chosen = std::find(g.auto_params.begin(), g.auto_params.end(), key) != g.auto_params.end();
    cmd += " --set " + key + "=" + (chosen ? std::string("auto") : text);
  }
  cmd += " --seed " + std::to_string(g.seed);
  return cmd;
}

std::string header_comment(const Generated& g) {
  const FamilyInfo* info = find_family(g.family);
  std::ostringstream h;
  h << "drlab generate " << g.family << " (drlab " << kVersion << ")\n";
  if (info) h << g.family << ": " << info->description << '\n';
  if (!g.figure.empty()) h << "figure: " << g.figure << '\n';
  h << "params: " << g.params_text << '\n';
  if (!g.auto_params.empty()) {
    h << "chosen by the family (auto):";
    for (const auto& k : g.auto_params) h << ' ' << k;
    h << '\n';
  }
  h << "seed: " << g.seed << (info && !info->uses_seed ? " (not used by this family)" : "") << '\n';
  h << "points: " << g.pslg.points.size() << ", segments: " << g.pslg.segments.size()
    << ", holes: " << g.pslg.holes.size();
  if (g.mesh) h << ", triangles: " << g.mesh->triangles.size();
  h << '\n';
  const auto& ts = g.properties.at("theta_star_deg");
  h << "theta*: " << (ts.is_null() ? std::string("none (no two segments share an endpoint)")
                                     : shortest(ts.get<double>()) + " degrees")
    << '\n';
  h << "hull condition 2.2.1(d): " << (g.properties.at("hull_condition").get<bool>() ? "holds" : "does not hold")
    << '\n';
  h << "reproduce: " << command_line(g) << '\n';
  return h.str();
}

nlohmann::json sidecar(const Generated& g, const std::vector<std::string>& files) {
  const FamilyInfo* info = find_family(g.family);
  nlohmann::json j = envelope(kSidecarSchema);
  j["family"] = g.family;
  j["figure"] = g.figure;
  j["thesis_sentence"] = info ? info->thesis_sentence : "";
  j["params"] = g.params;
  j["auto_params"] = g.auto_params;
  j["seed"] = g.seed;
  j["uses_seed"] = info ? info->uses_seed : true;
  nlohmann::json counts = {{"points", g.pslg.points.size()},
                           {"segments", g.pslg.segments.size()},
                           {"holes", g.pslg.holes.size()}};
  if (g.mesh) counts["triangles"] = g.mesh->triangles.size();
  j["counts"] = counts;
  j["theta_star_deg"] = g.properties.at("theta_star_deg");
  j["properties"] = g.properties;
  j["outputs"] = files;
  j["command"] = command_line(g);
  return j;
}

std::vector<std::string> write_generated(const Generated& g, const std::string& stem) {
  const std::string header = header_comment(g);
  std::vector<std::string> suffixes;
  if (g.mesh) {
    write_mesh(stem, *g.mesh, header);  // STEM.node, STEM.ele, STEM.poly (edges)
    suffixes = {".poly", ".node", ".ele", ".json"};
  } else {
    write_poly(stem + ".poly", g.pslg, header);
    suffixes = {".poly", ".json"};
  }
  const std::string json_path = stem + ".json";
  write_file_atomically(json_path, sidecar(g, suffixes).dump(2) + "\n");
  std::vector<std::string> paths;
  for (const auto& s : suffixes) paths.push_back(stem + s);
  return paths;
}

std::string family_list_text() {
  std::ostringstream o;
  for (const FamilyInfo& f : families()) {
    o << f.name << (f.figure.empty() ? "" : "  [" + f.figure + "]") << '\n';
    o << "  " << f.description << '\n';
    o << "  thesis: " << f.thesis_sentence << '\n';
    o << "  seed: " << (f.uses_seed ? "used" : "not used (deterministic geometry)") << '\n';
    if (f.params.empty()) o << "  no parameters\n";
    std::size_t w = 0, dw = 0;
    for (const ParamSpec& s : f.params) w = std::max(w, s.name.size()), dw = std::max(dw, s.default_value.size());
    for (const ParamSpec& s : f.params) {
      const std::string def = s.default_value.empty() ? "\"\"" : s.default_value;
      o << "    " << s.name << std::string(w - s.name.size(), ' ') << " = " << def
        << std::string(std::max<std::size_t>(dw, 2) - def.size(), ' ') << "  " << s.range() << "; "
        << s.description << '\n';
    }
    o << '\n';
  }
  o << "corpus  (drlab generate corpus --count N --seed S --out DIR)\n"
       "  a mixed corpus of the random families (random-polygon, random-segments, small-angle-fan, lake), their\n"
       "  parameters drawn from the seed; writes DIR/NNNN-<family>.poly/.json and DIR/corpus.json\n";
  return o.str();
}

nlohmann::json family_list_json() {
  nlohmann::json j = envelope(kListSchema);
  nlohmann::json fams = nlohmann::json::array();
  for (const FamilyInfo& f : families()) {
    nlohmann::json params = nlohmann::json::array();
    for (const ParamSpec& s : f.params)
      params.push_back({{"name", s.name}, {"default", s.default_value}, {"range", s.range()},
                        {"description", s.description}});
    fams.push_back({{"name", f.name},
                    {"figure", f.figure},
                    {"description", f.description},
                    {"thesis_sentence", f.thesis_sentence},
                    {"uses_seed", f.uses_seed},
                    {"random_family", f.random_family},
                    {"params", params}});
  }
  j["families"] = fams;
  return j;
}

}  // namespace drlab::generators
