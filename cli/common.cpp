#include "cli/common.h"

#include <sys/resource.h>

#include <filesystem>

#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "engine/kernel/validate.h"

namespace drlab::cli {

Pslg load_pslg(const std::string& path) {
  SourceMap where;
  Pslg g;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".node") {
    g = read_node(path, &where);
  } else {
    g = read_poly(path, &where);
  }
  Diagnostics problems = kernel::validate_pslg(g, where);
  if (!problems.empty()) throw InputError(std::move(problems));
  return g;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomically(path, j.dump(2) + "\n");
}

long long peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace drlab::cli
