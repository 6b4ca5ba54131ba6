// Shared plumbing of the subcommands: loading a PSLG (read + exact validation, all
// problems reported, nothing half-loaded), writing JSON atomically, and the provenance
// block every JSON output carries.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/pslg.h"

namespace drlab::cli {

// Reads a .poly (or .node) file and validates it; throws InputError listing every problem.
Pslg load_pslg(const std::string& path);

// Writes `j` (pretty, 2-space indent, trailing newline) through AtomicFile
// (engine/core/atomic_file.h). Throws OutputError.
void write_json(const std::string& path, const nlohmann::json& j);

// {"drlab_version", "git_revision"}: which code produced a result.
nlohmann::json provenance();

// Peak resident set size of this process in bytes (getrusage).
long long peak_rss_bytes();

}  // namespace drlab::cli
