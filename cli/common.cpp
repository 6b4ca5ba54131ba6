#include "cli/common.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "engine/kernel/validate.h"

namespace drlab::cli {

namespace fs = std::filesystem;

Pslg load_pslg(const std::string& path, const Deadline& deadline, SourceMap* where_out) {
  SourceMap where;
  Pslg g;
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".node") {
    g = read_node(path, &where);
  } else {
    g = read_poly(path, &where);
  }
  if (deadline.expired()) throw TimeBudgetExceeded("load", deadline.elapsed_s());
  Diagnostics problems = kernel::validate_pslg(g, where, deadline);
  if (!problems.empty()) throw InputError(std::move(problems));
  if (where_out != nullptr) *where_out = std::move(where);
  return g;
}

std::optional<nlohmann::json> json_within(double seconds, const std::function<nlohmann::json()>& f) {
  if (!(seconds > 0)) return std::nullopt;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::nullopt;
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(fds[0]);
    std::string text;
    try {
      text = f().dump();
    } catch (...) {
      ::_exit(1);
    }
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
      const ssize_t n = ::write(fds[1], p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ::_exit(1);
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    ::_exit(0);  // no destructors, no atexit handlers: they belong to the parent
  }
  ::close(fds[1]);
  const auto t0 = std::chrono::steady_clock::now();
  std::string received;
  bool overrun = false;
  std::vector<char> buf(1 << 16);
  for (;;) {
    const double left = seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      overrun = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min(left * 1000.0 + 1.0, 1000.0)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    received.append(buf.data(), static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (overrun) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (overrun || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(received, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomically(path, j.dump(2) + "\n");
}

long long peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

namespace {
std::chrono::steady_clock::time_point& start_slot() {
  static std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  return start;
}

// Shortest text that reads back as the same double ("60", "1e-300").
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A number as CLI11 would read it (leading '+' allowed); false when it is not one.
bool parse_real(std::string s, double& v) {
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range && r.ptr == s.data() + s.size()) {
    v = std::nan("");  // beyond what a double holds: outside every range
    return true;
  }
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}
}  // namespace

std::chrono::steady_clock::time_point program_start() { return start_slot(); }
void set_program_start() { start_slot() = std::chrono::steady_clock::now(); }

CLI::Validator real_in(double lo, double hi) {
  const std::string range = "[" + shortest(lo) + ", " + shortest(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        double v = 0;
        if (!parse_real(s, v)) return "'" + s + "' is not a number (expected a finite number in " + range + ")";
        if (!std::isfinite(v) || v < lo || v > hi) return s + " is not in " + range;
        return {};
      },
      "FLOAT in " + range);
}

CLI::Validator count_in(std::uint64_t hi, std::uint64_t lo) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [hi, lo, range](std::string& s) -> std::string {
        const std::string bad = s + " is not an integer in " + range;
        std::uint64_t n = 0;
        const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        if (digits) {
          const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
          if (r.ec != std::errc() || n > hi || n < lo) return bad;
        } else {
          double v = 0;
          // An integer written as a number ("1e9"): exact when below 2^53, and hi is below that.
          if (!parse_real(s, v) || !std::isfinite(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi) ||
              v != std::floor(v)) {
            return bad;
          }
          n = static_cast<std::uint64_t>(v);
        }
        s = std::to_string(n);
        return {};
      },
      "INT in " + range);
}

CLI::Validator uint64_digits() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        const bool ok = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos &&
                        r.ec == std::errc() && r.ptr == s.data() + s.size();
        return ok ? std::string() : "'" + s + "' is not an integer in [0, 18446744073709551615]";
      },
      "INT in [0, 2^64-1]");
}

// ---------------------------------------------------------------------------------------
// Output paths
// ---------------------------------------------------------------------------------------

namespace {
[[noreturn]] void unusable(const std::string& path, const std::string& why) {
  throw OutputError("cannot write '" + path + "': " + why);
}

// Creating and removing a temporary beside `file` (AtomicFile's own first step) is the
// only faithful test that the directory takes new files: access(2) says yes to root on a
// read-only file system.
void probe(const std::string& file) { AtomicFile probe_file(file); }

void check_not_special(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    unusable(path, S_ISDIR(st.st_mode) ? "it is a directory" : "it is not a regular file");
  }
}
}  // namespace

void check_output_file(const std::string& path, bool create_parent) {
  if (path.empty()) unusable(path, "the path is empty");
  check_not_special(path);
  const fs::path parent = fs::path(path).parent_path();
  if (create_parent && !parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) unusable(path, "cannot create the directory " + parent.string() + ": " + ec.message());
  }
  try {
    probe(path);
  } catch (const OutputError& e) {
    std::string reason = e.what();
    const std::string said = "cannot write " + path + ": ";  // AtomicFile's own prefix
    if (reason.starts_with(said)) reason.erase(0, said.size());
    unusable(path, reason);
  }
}

void check_output_directory(const std::string& path) {
  if (path.empty()) unusable(path, "the path is empty");
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) unusable(path, "cannot create the directory: " + ec.message());
  if (!fs::is_directory(path, ec)) unusable(path, "it is not a directory");
  const std::string file = (fs::path(path) / "run.json").string();
  try {
    probe(file);
  } catch (const OutputError& e) {
    std::string reason = e.what();
    const std::string said = "cannot write " + file + ": ";
    if (reason.starts_with(said)) reason.erase(0, said.size());
    unusable(path, file + ": " + reason);
  }
}

StagedOutput::StagedOutput(const std::string& dir, std::vector<std::string> owned) : dir_(dir), owned_(std::move(owned)) {
  check_output_directory(dir);
  staging_ = (fs::path(dir) / (".drlab-staging-" + std::to_string(::getpid()))).string();
  std::error_code ec;
  if (!owned_.empty()) {
    // Every entry of DIR must be one of the command's own files (or a staging directory of
    // a run in progress or killed): anything else means DIR is not this command's.
    std::vector<std::string> foreign;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.starts_with(".drlab-staging-")) continue;
      if (std::find(owned_.begin(), owned_.end(), name) == owned_.end() || !e.is_regular_file()) foreign.push_back(name);
    }
    if (ec) unusable(dir, "cannot list it: " + ec.message());
    if (!foreign.empty()) {
      std::sort(foreign.begin(), foreign.end());
      std::string list;
      for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
      if (foreign.size() > 5) list += ", ... (" + std::to_string(foreign.size()) + " in all)";
      unusable(dir, "it holds files that are not this command's outputs (" + list +
                        "); a run's directory holds that run's files only: choose a new or empty --out, or remove them");
    }
  }
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    unusable(dir, "cannot create the staging directory " + staging_ + ": " + ec.message());
  }
}

StagedOutput::~StagedOutput() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedOutput::staged(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void StagedOutput::commit(const std::vector<std::string>& names) {
  // Every target is checked before the first rename, so a directory in the way of run.json
  // leaves the mesh files of this run out of DIR too.
  for (const std::string& name : names) check_not_special((fs::path(dir_) / name).string());
  // An earlier run's files that this run does not write go first, and the earlier run.json
  // before them (a run.json in DIR always lists the files beside it).
  std::vector<std::string> stale;
  for (const std::string& name : owned_) {
    if (std::find(names.begin(), names.end(), name) == names.end()) stale.push_back(name);
  }
  if (!stale.empty()) {
    std::error_code ec;
    fs::remove(fs::path(dir_) / "run.json", ec);
    for (const std::string& name : stale) {
      fs::remove(fs::path(dir_) / name, ec);
      if (ec) unusable((fs::path(dir_) / name).string(), "cannot remove this earlier run's file: " + ec.message());
    }
  }
  for (const std::string& name : names) {
    const std::string target = (fs::path(dir_) / name).string();
    if (std::rename(staged(name).c_str(), target.c_str()) != 0) {
      unusable(target, std::string("cannot rename it into place: ") + std::strerror(errno));
    }
  }
  committed_ = true;
}

}  // namespace drlab::cli
