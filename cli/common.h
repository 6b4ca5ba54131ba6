// Shared plumbing of the subcommands: loading a PSLG (read + exact validation, all
// problems reported, nothing half-loaded) and writing JSON atomically. The envelope every
// JSON output opens with is engine/core/envelope.h.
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

// Peak resident set size of this process in bytes (getrusage).
long long peak_rss_bytes();

}  // namespace drlab::cli
