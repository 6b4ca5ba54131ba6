// Writing what a family generated: FILE.poly with a '#' header (family, figure, parameters,
// seed, drlab version -- never a timestamp, so the bytes depend only on the inputs), and
// FILE.json, the sidecar (schema "drlab.generate/2"). spiral-mesh also writes FILE.node and
// FILE.ele (its triangulation), and then FILE.poly is the mesh's edges with an empty vertex
// section referring to FILE.node, as Triangle's -p output does.
//
// Sidecar fields (consumers should ignore unknown fields):
//   "schema"        "drlab.generate/2" (version 2: "drlab_version" moved into "context")
//   "context"       engine/core/envelope.h: version, git revision, compiler, flags, host,
//                   date -- the one part that differs between two runs of one command
//   "family", "figure", "thesis_sentence"
//   "params"        every parameter, typed, "auto" replaced by the value the family chose
//   "auto_params"   names of the parameters whose value the family chose
//   "seed"          the seed (recorded also for families that ignore it; "uses_seed" says)
//   "counts"        {"points", "segments", "holes"[, "triangles"]}
//   "theta_star_deg" the smallest angle between two segments sharing an endpoint (null if none)
//   "properties"    the family's measured facts (encroachments, angles, hull condition, ...)
//   "files"         names (not paths) of the files written
//   "command"       the `drlab generate` command line that reproduces the files
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "generators/registry.h"

namespace drlab::generators {

// FILE for --out FILE.poly (the .poly suffix stripped if present).
std::string output_stem(const std::string& out_path);

// The '#' header (without the '#'), one item per line.
std::string header_comment(const Generated& g);
// The reproducing command line.
std::string command_line(const Generated& g);
nlohmann::json sidecar(const Generated& g, const std::vector<std::string>& files);

// Writes STEM.poly (+ STEM.node, STEM.ele for a mesh) and STEM.json; returns the paths written.
std::vector<std::string> write_generated(const Generated& g, const std::string& stem);

inline constexpr const char* kSidecarSchema = "drlab.generate/2";
inline constexpr const char* kListSchema = "drlab.generate-list/2";

// The text of `drlab generate --list`, and the same as JSON (schema "drlab.generate-list/2",
// in the envelope of engine/core/envelope.h).
std::string family_list_text();
nlohmann::json family_list_json();

}  // namespace drlab::generators
