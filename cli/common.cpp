#include "cli/common.h"

#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "drlab/version.h"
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
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << j.dump(2) << '\n';
    if (!out.flush()) throw std::runtime_error("cannot write " + path);
  }
  std::filesystem::rename(tmp, path);
}

nlohmann::json provenance() {
  return {{"drlab_version", kVersion}, {"git_revision", kGitRevision}};
}

long long peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace drlab::cli
