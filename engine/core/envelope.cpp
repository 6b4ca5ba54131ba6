// The context block of engine/core/envelope.h.
#include "engine/core/envelope.h"

#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <ctime>
#include <limits.h>
#include <string_view>
#include <thread>

#include "drlab/version.h"

namespace drlab {

namespace {

std::string host_name() {
  char buf[HOST_NAME_MAX + 1] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// SOURCE_DATE_EPOCH when it is set to a whole number of seconds, else the clock. A malformed
// value is ignored rather than fatal: a date is provenance, not a result.
std::pair<std::time_t, const char*> now() {
  if (const char* env = std::getenv("SOURCE_DATE_EPOCH"); env != nullptr && *env != '\0') {
    long long seconds = 0;
    const std::string_view text(env);
    const auto r = std::from_chars(text.data(), text.data() + text.size(), seconds);
    if (r.ec == std::errc() && r.ptr == text.data() + text.size() && seconds >= 0) {
      return {static_cast<std::time_t>(seconds), "SOURCE_DATE_EPOCH"};
    }
  }
  return {std::time(nullptr), "clock"};
}

std::string iso8601_utc(std::time_t t) {
  std::tm tm{};
  if (::gmtime_r(&t, &tm) == nullptr) return "unknown";
  char buf[32];
  const std::size_t n = std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return n == 0 ? std::string("unknown") : std::string(buf, n);
}

}  // namespace

nlohmann::json output_context() {
  const auto [t, source] = now();
  nlohmann::json c = nlohmann::json::object();
  c["drlab_version"] = kVersion;
  c["git_revision"] = kGitRevision;
  c["compiler"] = {{"id", kCompilerId}, {"version", kCompilerVersion}};
  c["build_type"] = kBuildType;
  c["cxx_flags"] = kCxxFlags;
  c["host_name"] = host_name();
  c["num_cpus"] = std::thread::hardware_concurrency();
  c["date"] = iso8601_utc(t);
  c["date_source"] = source;
  return c;
}

}  // namespace drlab
