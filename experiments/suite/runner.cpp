// The suite runner: a small process scheduler. Each case is a chain of drlab's own subcommands
// (generate, mesh, verify), each step a child process in its own process group with its
// stdout and stderr in the case's directory, reaped with wait4 (its wall time and peak RSS
// recorded) and killed, group and all, when it outlives its bound. SIGCHLD, SIGINT and
// SIGTERM are blocked and taken with sigtimedwait, so the loop wakes the moment a step ends
// (the runner's own latency is part of the overhead it measures and reports) and an
// interrupt kills the running steps and leaves their cases unfinished, to be rerun on resume.
#include <fcntl.h>
#include <fnmatch.h>
#include <sys/file.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <cstring>
#include <thread>

#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "engine/core/interrupt.h"
#include "experiments/suite/suite_internal.h"

extern char** environ;

namespace drlab::suite {

using json = nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }


void write_json_atomically(const fs::path& p, const json& j) { write_file_atomically(p.string(), j.dump(1) + "\n"); }

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

// The outcomes of a case; the first group are the run's own statuses (engine/core/status.h).
bool is_failure(const std::string& outcome) {
  return outcome == "verify-failed" || outcome == "usage-error" || outcome == "generate-failed" ||
         outcome == "crashed" || outcome == "killed" || outcome == "internal-error" || outcome == "no-run-json" ||
         outcome == "no-verify-json" || outcome == "interrupted";
}
bool is_run_status(const std::string& outcome) {
  return outcome == "ok" || outcome == "budget-exhausted" || outcome == "precision-floor" || outcome == "peer-failed" ||
         outcome == "interrupted";
}

// A step that exited 2 because it could not write its output (OutputError's message, as
// cli/main.cpp prints it: "drlab STEP: cannot write ..."): a full disk or a permission taken
// away is the environment failing, not a result of the case (issue 26: a full disk was recorded
// for good as usage-error, and the resume kept it).
bool output_failure(const std::string& step, const fs::path& stderr_path) {
  std::ifstream is(stderr_path, std::ios::binary);
  std::string head(512, '\0');
  is.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(is.gcount()));
  return head.starts_with("drlab " + step + ": cannot write ");
}

struct Active {
  std::size_t case_slot = 0;
  std::string step;
  std::vector<std::string> argv;
  pid_t pid = -1;
  Clock::time_point start;
  double limit_s = 0;
  bool killed = false;
};

// One case in flight.
struct Flight {
  const Case* c = nullptr;
  fs::path dir;
  int stage = 0;  // 0 generate, 1 mesh, 2 verify, 3 finish
  std::string input_path;
  json steps = json::array();
  Clock::time_point t0;
  double child_s = 0;
  std::string outcome;  // decided early by a failing step; otherwise at the end
  bool verified = false;
};

class Scheduler {
 public:
  Scheduler(const Config& cfg, const RunOptions& opt, std::ostream& log) : cfg_(cfg), opt_(opt), log_(log) {}

  RunTally run(std::vector<const Case*> todo, std::size_t resumed, std::size_t total);
  std::vector<json> rows;       // summary rows of the cases this invocation ran
  double case_wall_s = 0, child_wall_s = 0;

 private:
  void start_next_step(std::size_t slot);
  void on_exit(Active a, int status, const rusage& ru);
  void finish(std::size_t slot);
  pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err);
  void progress(bool final_line = false);

  const Config& cfg_;
  const RunOptions& opt_;
  std::ostream& log_;
  std::vector<Flight> flights_;
  std::vector<bool> slot_busy_;
  std::vector<Active> active_;
  std::size_t done_ = 0, failed_ = 0, total_ = 0, resumed_ = 0;
  std::string environment_failure_;  // set: stop, end the running steps, throw OutputError
  Clock::time_point start_ = Clock::now(), last_progress_{};
};

pid_t Scheduler::spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  std::vector<std::string> full{opt_.drlab};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : full) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigset_t dflt;
  sigemptyset(&dflt);
  sigaddset(&dflt, SIGINT);
  sigaddset(&dflt, SIGTERM);
  sigaddset(&dflt, SIGCHLD);
  posix_spawnattr_setsigdefault(&attr, &dflt);
  posix_spawnattr_setpgroup(&attr, 0);  // its own process group: a kill takes its children too
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, opt_.drlab.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + opt_.drlab + ": " + std::strerror(rc));
  return pid;
}

void Scheduler::start_next_step(std::size_t slot) {
  Flight& f = flights_[slot];
  const Case& c = *f.c;
  Active a;
  a.case_slot = slot;
  if (f.stage == 0) {
    if (!c.input.contains("generator")) {
      const fs::path rel = c.input.value("path", c.input.at("file").get<std::string>());
      f.input_path = (rel.is_absolute() ? rel : fs::path(cfg_.path).parent_path() / rel).string();
      f.stage = 1;
      start_next_step(slot);
      return;
    }
    f.input_path = (f.dir / "input.poly").string();
    a.step = "generate";
    a.argv = generate_args(c, f.input_path);
    a.limit_s = 120;
  } else if (f.stage == 1) {
    a.step = "mesh";
    a.argv = mesh_args(c, f.input_path, (f.dir / "mesh").string());
    // The engine's own budget, then the grace (30 s) for writing; past that the step is killed.
    const double limit = c.options.contains("time_limit") ? c.options["time_limit"].get<double>() : 60.0;
    a.limit_s = limit + opt_.grace_s;
  } else if (f.stage == 2) {
    const json run = read_json_or_null(f.dir / "mesh" / "run.json");
    a.step = "verify";
    a.argv = verify_args(c, (f.dir / "mesh").string(), run, (f.dir / "verify.json").string());
    a.limit_s = c.checks.at("time_limit_s").get<double>();
  } else {
    finish(slot);
    return;
  }
  a.start = Clock::now();
  a.pid = spawn(a.argv, f.dir / (a.step + ".stdout"), f.dir / (a.step + ".stderr"));
  active_.push_back(std::move(a));
}

std::string tail_of(const fs::path& p, std::size_t max = 600) {
  std::ifstream is(p, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  return s.size() > max ? "..." + s.substr(s.size() - max) : s;
}

void Scheduler::on_exit(Active a, int status, const rusage& ru) {
  Flight& f = flights_[a.case_slot];
  const double wall = seconds(Clock::now() - a.start);
  f.child_s += wall;
  json step{{"step", a.step},
            {"argv", a.argv},
            {"wall_s", wall},
            {"max_rss_bytes", static_cast<long long>(ru.ru_maxrss) * 1024},
            {"exit", WIFEXITED(status) ? json(WEXITSTATUS(status)) : json(nullptr)},
            {"signal", WIFSIGNALED(status) ? json(WTERMSIG(status)) : json(nullptr)},
            {"killed_after_s", a.killed ? json(a.limit_s) : json(nullptr)}};
  const bool ok_exit = WIFEXITED(status) && (WEXITSTATUS(status) == 0 || (a.step == "verify" && WEXITSTATUS(status) == 1));
  if (!ok_exit) step["stderr_tail"] = tail_of(f.dir / (a.step + ".stderr"));
  f.steps.push_back(step);
  if (a.killed) {
    f.outcome = "killed";
  } else if (WIFSIGNALED(status)) {
    f.outcome = "crashed";
  } else if (!ok_exit) {
    const int rc = WEXITSTATUS(status);
    if (rc == 2 && output_failure(a.step, f.dir / (a.step + ".stderr"))) {
      // Not an outcome: the case is left without case.json (rerun on resume) and the suite
      // stops, naming the cause, once the running steps are ended.
      environment_failure_ = "case " + f.c->id + ": drlab " + a.step + " could not write its output (" +
                             (f.dir / (a.step + ".stderr")).string() + "); the case is left unfinished: free the "
                             "space or restore the permissions and rerun the same command to resume";
      slot_busy_[a.case_slot] = false;
      return;
    }
    // 130: the step itself was sent SIGINT/SIGTERM (not by this runner, which kills with SIGKILL).
    f.outcome = a.step == "generate" ? "generate-failed"
                : rc == 2           ? "usage-error"
                : rc == 130         ? "interrupted"
                                    : "internal-error";
  }
  if (!f.outcome.empty()) {
    finish(a.case_slot);
    return;
  }
  if (a.step == "generate") {
    f.stage = 1;
  } else if (a.step == "mesh") {
    const json run = read_json_or_null(f.dir / "mesh" / "run.json");
    if (!run.is_object()) {
      f.outcome = "no-run-json";
      finish(a.case_slot);
      return;
    }
    // `ok` is a claim the verifier decides (README, "The contract"): only those runs are
    // verified; the other statuses are outcomes as they stand.
    f.stage = f.c->checks.at("verify").get<bool>() && run.value("status", "") == "ok" ? 2 : 3;
  } else {
    // Verified only when the report exists and says so, in agreement with the exit status
    // (issue 26: checks.verify_args ["--help"] exits 0 without a report and was "verified").
    const json v = read_json_or_null(f.dir / "verify.json");
    const bool reported = v.is_object() && v.contains("passed") && v["passed"].is_boolean() &&
                          v["passed"].get<bool>() == (WEXITSTATUS(status) == 0);
    if (!reported) {
      f.outcome = "no-verify-json";
    } else {
      f.verified = true;
      if (WEXITSTATUS(status) == 1) f.outcome = "verify-failed";
    }
    f.stage = 3;
  }
  start_next_step(a.case_slot);
}

void Scheduler::finish(std::size_t slot) {
  Flight& f = flights_[slot];
  const Case& c = *f.c;
  const json run = read_json_or_null(f.dir / "mesh" / "run.json");
  const std::string status = run.is_object() ? run.value("status", "") : "";
  if (f.outcome.empty()) f.outcome = status.empty() ? "no-run-json" : status;
  json metrics = case_metrics((f.dir / "mesh").string(), f.verified ? (f.dir / "verify.json").string() : "");
  json j = envelope(kCaseSchema);
  j["id"] = c.id;
  j["index"] = c.index;
  j["study"] = c.study;
  j["suite"] = cfg_.name;
  j["input"] = c.input;
  j["engine"] = c.engine;
  j["options"] = c.options;
  j["checks"] = c.checks;
  j["outcome"] = f.outcome;
  j["status"] = status.empty() ? json(nullptr) : json(status);
  j["verified"] = f.verified;
  j["steps"] = f.steps;
  j["metrics"] = metrics;
  const double wall = seconds(Clock::now() - f.t0);
  j["runner"] = {{"case_wall_s", wall}, {"steps_wall_s", f.child_s}, {"overhead_s", std::max(0.0, wall - f.child_s)}};
  j["complete"] = true;
  try {
    write_json_atomically(f.dir / "case.json", j);
  } catch (const OutputError& e) {
    // A full disk while recording: the case stays unfinished and the suite stops (above).
    environment_failure_ = e.what();
    slot_busy_[slot] = false;
    return;
  }
  // The overhead includes writing case.json: measured after it.
  const double wall_after = seconds(Clock::now() - f.t0);
  case_wall_s += wall_after;
  child_wall_s += f.child_s;
  ++done_;
  if (is_failure(f.outcome)) ++failed_;
  slot_busy_[slot] = false;
}

void Scheduler::progress(bool final_line) {
  if (!opt_.progress) return;
  const auto now = Clock::now();
  if (!final_line && seconds(now - last_progress_) < 0.5) return;
  last_progress_ = now;
  const double el = seconds(now - start_);
  const std::size_t todo = total_ - resumed_;
  const double eta = done_ > 0 ? el / static_cast<double>(done_) * static_cast<double>(todo - done_) : NAN;
  char buf[256];
  std::snprintf(buf, sizeof buf, "\r[suite %s] %zu/%zu done%s, %zu failed, %zu running, %s elapsed, ETA %s   ",
                cfg_.name.c_str(), done_ + resumed_, total_,
                resumed_ > 0 ? (" (" + std::to_string(resumed_) + " resumed)").c_str() : "", failed_, active_.size(),
                hms(el).c_str(), done_ > 0 ? hms(eta).c_str() : "?");
  std::fputs(buf, stderr);
  if (final_line) std::fputs("\n", stderr);
  std::fflush(stderr);
}

RunTally Scheduler::run(std::vector<const Case*> todo, std::size_t resumed, std::size_t total) {
  total_ = total;
  resumed_ = resumed;
  const unsigned jobs = opt_.jobs > 0 ? opt_.jobs : std::max(1u, std::thread::hardware_concurrency());
  flights_.assign(jobs, Flight{});
  slot_busy_.assign(jobs, false);
  sigset_t set, old;
  sigemptyset(&set);
  sigaddset(&set, SIGCHLD);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigprocmask(SIG_BLOCK, &set, &old);
  std::size_t next = 0;
  // A signal taken by the CLI's handler outside this loop (engine/core/interrupt.h) counts too.
  bool interrupted = interrupt_requested();
  while (!interrupted && environment_failure_.empty() && (next < todo.size() || !active_.empty())) {
    for (std::size_t s = 0; s < jobs && next < todo.size(); ++s) {
      if (slot_busy_[s]) continue;
      Flight& f = flights_[s];
      f = Flight{};
      f.c = todo[next++];
      f.dir = fs::path(opt_.out) / "cases" / f.c->id;
      std::error_code ec;
      fs::remove_all(f.dir, ec);  // what an interrupted earlier attempt left
      if (!ec) fs::create_directories(f.dir, ec);
      if (ec) {
        environment_failure_ = "cannot write " + f.dir.string() + ": " + ec.message();
        break;
      }
      f.t0 = Clock::now();
      slot_busy_[s] = true;
      start_next_step(s);
    }
    // Reap every step that ended.
    bool reaped = false;
    while (true) {
      int status = 0;
      rusage ru{};
      const pid_t pid = wait4(-1, &status, WNOHANG, &ru);
      if (pid <= 0) break;
      const auto it = std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.pid == pid; });
      if (it == active_.end()) continue;
      Active a = *it;
      active_.erase(it);
      reaped = true;
      on_exit(std::move(a), status, ru);
    }
    progress();
    if (reaped) continue;
    // Kill what outlived its bound; then sleep until a step ends, a signal, or the next deadline.
    double wait_s = 0.5;
    const auto now = Clock::now();
    for (Active& a : active_) {
      const double left = a.limit_s - seconds(now - a.start);
      if (left <= 0 && !a.killed) {
        a.killed = true;
        kill(-a.pid, SIGKILL);
      }
      wait_s = std::min(wait_s, std::max(0.001, left));
    }
    if (active_.empty() && next >= todo.size()) break;
    timespec ts{static_cast<time_t>(wait_s), static_cast<long>((wait_s - std::floor(wait_s)) * 1e9)};
    siginfo_t info;
    const int sig = sigtimedwait(&set, &info, &ts);
    if (sig == SIGINT || sig == SIGTERM) {
      interrupted = true;
      request_interrupt(sig);
    }
  }
  if (interrupted || !environment_failure_.empty()) {
    for (const Active& a : active_) kill(-a.pid, SIGKILL);
    for (const Active& a : active_) waitpid(a.pid, nullptr, 0);
    active_.clear();
  }
  sigprocmask(SIG_SETMASK, &old, nullptr);
  progress(true);
  RunTally t;
  t.total = total;
  t.ran = done_;
  t.resumed = resumed;
  t.failed = failed_;
  if (!environment_failure_.empty()) throw OutputError(environment_failure_);
  if (interrupted) {
    throw Interrupted("interrupted; rerun the same command to resume (" + std::to_string(done_) +
                      " cases finished this time and are kept)");
  }
  return t;
}

std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  std::string t = v.is_string() ? v.get<std::string>() : v.dump();
  if (t.find_first_of(",\"\n") == std::string::npos) return t;
  std::string q = "\"";
  for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void flatten(const json& v, const std::string& prefix, std::vector<std::pair<std::string, json>>& out) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [k, x] : v.items()) flatten(x, prefix.empty() ? k : prefix + "." + k, out);
  } else if (!v.is_object()) {
    out.emplace_back(prefix, v);
  }
}

// The summary row of a finished case: its parameters as fields, and the metrics most tables read.
json row_of(const json& k) {
  const json& m = k.value("metrics", json::object());
  json r{{"id", k.value("id", "")},       {"index", k.value("index", 0)},        {"study", k.value("study", "")},
         {"input", k.value("input", json(nullptr))}, {"engine", k.value("engine", "")},
         {"options", k.value("options", json(nullptr))}, {"outcome", k.value("outcome", "")},
         {"status", k.value("status", json(nullptr))}, {"verified", k.value("verified", false)}};
  r["vertices"] = m.contains("counts") && m["counts"].is_object() ? m["counts"].value("output_vertices", json(nullptr))
                                                                   : json(nullptr);
  r["triangles"] = m.contains("counts") && m["counts"].is_object() ? m["counts"].value("output_triangles", json(nullptr))
                                                                    : json(nullptr);
  // The same fields for every engine (docs/suite.md): every vertex kind, null where the engine
  // does not record it (cdt and cgal know input and steiner only), and `steiner`, every vertex
  // that is not an input point; the angle extremes of the written mesh, for every engine.
  json kinds = m.value("counts_by_kind", json(nullptr));
  if (kinds.is_object()) {
    json full = json::object();
    std::uint64_t non_input = 0;
    bool known = true;
    for (const char* k : {"input", "augment", "presplit", "midpoint", "segment-offcenter", "circumcenter"}) {
      full[k] = kinds.value(k, json(nullptr));
      if (std::string(k) != "input") {
        if (full[k].is_number()) non_input += full[k].get<std::uint64_t>();
        else known = false;
      }
    }
    full["steiner"] = kinds.contains("steiner") ? kinds["steiner"] : known ? json(non_input) : json(nullptr);
    kinds = full;
  }
  r["counts_by_kind"] = kinds;
  json angles = m.value("angles_deg", json(nullptr));
  if (!angles.is_object()) angles = m.value("mesh_angles_deg", json(nullptr));
  r["angles_deg"] = angles.is_object() ? json{{"min", angles.value("min", json(nullptr))}, {"max", angles.value("max", json(nullptr))}}
                                       : json{{"min", nullptr}, {"max", nullptr}};
  r["engine_s"] = m.contains("timings_s") && m["timings_s"].is_object() ? m["timings_s"].value("engine", json(nullptr))
                                                                         : json(nullptr);
  r["case_wall_s"] = k.contains("runner") ? k["runner"].value("case_wall_s", json(nullptr)) : json(nullptr);
  r["overhead_s"] = k.contains("runner") ? k["runner"].value("overhead_s", json(nullptr)) : json(nullptr);
  json worst = json::object();
  if (m.contains("checks")) {
    for (const auto& [name, c] : m["checks"].items()) {
      if (c.contains("ratio") && c["ratio"].is_number()) worst[name] = c["ratio"];
    }
  }
  r["worst_ratios"] = worst;
  return r;
}

json summary_of(const Config& cfg, const std::vector<json>& cases, const std::optional<Shard>& shard,
                const json& runner) {
  json s = envelope(kSummarySchema);
  s["suite"] = {{"name", cfg.name},
                {"description", cfg.description},
                {"config", cfg.path},
                {"config_hash", cfg.hash},
                {"quick", cfg.quick}};
  s["shard"] = shard ? json{{"index", shard->index}, {"count", shard->count}} : json(nullptr);
  std::map<std::string, std::size_t> outcomes;
  std::vector<json> rows;
  for (const json& k : cases) {
    rows.push_back(row_of(k));
    ++outcomes[k.value("outcome", "")];
  }
  std::sort(rows.begin(), rows.end(), [](const json& a, const json& b) { return a["index"] < b["index"]; });
  s["cases_total"] = rows.size();
  s["outcomes"] = outcomes;
  s["runner"] = runner;
  s["cases"] = rows;
  return s;
}

// Whether a case.json found on resume may stand for its case (issue 26: resume trusted any
// case.json with its id and "complete": true; a mistyped one was exit 3, an unknown outcome or
// one flipped from precision-floor to ok was accepted). Anything that fails is rerun, not an
// error: the fields the summary reads must have their types, the outcome must be one this
// runner records, and it must agree with the case's own step outputs -- a run status with
// run.json's status, "verified" with verify.json's verdict -- and with the steps it lists.
bool trusted_case(const json& k, const Case& c, const fs::path& dir) {
  if (!k.is_object() || k.value("schema", json()) != kCaseSchema || k.value("id", json()) != c.id ||
      k.value("complete", json()) != true) {
    return false;
  }
  const auto has = [&](const char* key, json::value_t t) { return k.contains(key) && k[key].type() == t; };
  if (!has("outcome", json::value_t::string) || !has("verified", json::value_t::boolean) ||
      !has("steps", json::value_t::array) || !k.contains("status") ||
      !(k["status"].is_null() || k["status"].is_string()) || !k.contains("index") || !k["index"].is_number_unsigned() ||
      k["index"].get<std::size_t>() != c.index || (k.contains("metrics") && !k["metrics"].is_object()) ||
      (k.contains("runner") && !k["runner"].is_object())) {
    return false;
  }
  for (const json& st : k["steps"]) {
    if (!st.is_object() || !st.contains("step") || !st["step"].is_string()) return false;
  }
  const std::string outcome = k["outcome"].get<std::string>();
  if (!is_run_status(outcome) && !is_failure(outcome)) return false;
  const json run = read_json_or_null(dir / "mesh" / "run.json");
  const std::string run_status = run.is_object() && run.contains("status") && run["status"].is_string()
                                     ? run["status"].get<std::string>()
                                     : std::string();
  // The recorded status is run.json's, whatever the outcome.
  if (k["status"].is_string() ? k["status"].get<std::string>() != run_status : !run_status.empty()) return false;
  const bool verified = k["verified"].get<bool>();
  if (verified) {
    const json v = read_json_or_null(dir / "verify.json");
    if (!v.is_object() || !v.contains("passed") || !v["passed"].is_boolean()) return false;
    // A report fails when a check FAILS (its verdicts count, issue #21); an older report by `passed`.
    const auto counts = v.find("verdicts");
    const bool fails = counts != v.end() && counts->is_object() && counts->contains("FAILS") &&
                               (*counts)["FAILS"].is_number_integer()
                           ? (*counts)["FAILS"].get<long long>() > 0
                           : !v["passed"].get<bool>();
    if (fails != (outcome == "verify-failed")) return false;
  }
  if (is_run_status(outcome)) {
    if (outcome != run_status) return false;
    // An ok run of a case that verifies is only ok once the verifier said so.
    if (outcome == "ok" && c.checks.value("verify", true) && !verified) return false;
  }
  if (outcome == "verify-failed" && (!verified || run_status != "ok")) return false;
  if (outcome == "usage-error") {
    // An output failure is never a recorded result (written by an older runner): rerun it.
    for (const json& st : k["steps"]) {
      if (output_failure(st["step"].get<std::string>(), dir / (st["step"].get<std::string>() + ".stderr"))) return false;
    }
  }
  return true;
}

}  // namespace

// The suite directory is one runner's at a time per shard (issue 26: two suites on one --out
// ended by exit 3 and recorded a false no-run-json): an exclusive flock on DIR/.lock-I-of-N,
// which the kernel releases when the process ends however it ends. Disjoint shards of one
// sharding take different locks and run side by side. The holder's pid is written in the file
// so that the refusal can name it.
SuiteLock::SuiteLock(const fs::path& dir, const Shard& shard, const std::string& what) {
  path_ = dir / (".lock-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count));
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot write --out " + dir.string() + ": " + path_.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    const std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "?";
    throw OutputError("cannot use --out " + dir.string() + ": another drlab " + what + " (pid " + holder +
                      ") is running shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                      " there (it holds " + path_.string() + "); wait for it to end, or use another --out");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw OutputError("cannot write --out " + dir.string() + ": " + path_.string() + ": " + why);
  }
}

SuiteLock::~SuiteLock() { ::close(fd_); }

std::string summary_csv(const json& summary) {
  std::vector<std::string> columns;
  std::map<std::string, std::size_t> seen;
  std::vector<std::map<std::string, json>> rows;
  for (const json& row : summary.value("cases", json::array())) {
    std::vector<std::pair<std::string, json>> cells;
    flatten(row, "", cells);
    std::map<std::string, json> r;
    for (auto& [k, v] : cells) {
      if (seen.emplace(k, columns.size()).second) columns.push_back(k);
      r[k] = std::move(v);
    }
    rows.push_back(std::move(r));
  }
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_cell(json(columns[i]));
  }
  out += '\n';
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i > 0) out += ',';
      const auto it = r.find(columns[i]);
      if (it != r.end()) out += csv_cell(it->second);
    }
    out += '\n';
  }
  return out;
}

void select_studies(Config& config, const std::vector<std::string>& studies) {
  if (studies.empty()) return;
  std::vector<std::string> names;
  const auto note = [&](const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const Case& c : config.cases) note(c.study);
  for (const Bisection& b : config.bisections) note(b.study);
  for (const json& k : config.skipped) note(k.value("study", ""));
  // A name or a shell pattern ("figure-30-*").
  const auto matches = [](const std::string& pattern, const std::string& n) {
    return fnmatch(pattern.c_str(), n.c_str(), 0) == 0;
  };
  for (const std::string& s : studies) {
    if (std::any_of(names.begin(), names.end(), [&](const std::string& n) { return matches(s, n); })) continue;
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--study " + s + ": no such study in " + config.path + " (its studies: " + list + ")");
  }
  const auto wanted = [&](const std::string& n) {
    return std::any_of(studies.begin(), studies.end(), [&](const std::string& s) { return matches(s, n); });
  };
  std::erase_if(config.cases, [&](const Case& c) { return !wanted(c.study); });
  std::erase_if(config.bisections, [&](const Bisection& b) { return !wanted(b.study); });
  std::erase_if(config.skipped, [&](const json& k) { return !wanted(k.value("study", "")); });
  // A shard takes every N-th bisection by its index: renumber the ones left.
  for (std::size_t i = 0; i < config.bisections.size(); ++i) config.bisections[i].index = i;
}

json finished_case(const std::string& out, const Case& c) {
  const fs::path dir = fs::path(out) / "cases" / c.id;
  const json k = read_json_or_null(dir / "case.json");
  return trusted_case(k, c, dir) ? k : json(nullptr);
}

std::vector<json> run_cases(const Config& config, const std::vector<Case>& cases, const RunOptions& options,
                            std::ostream& log) {
  RunOptions opt = options;
  if (opt.drlab.empty()) opt.drlab = fs::read_symlink("/proc/self/exe").string();
  const fs::path out(opt.out);
  std::error_code ec;
  fs::create_directories(out / "cases", ec);
  if (ec) throw OutputError("cannot write --out " + out.string() + ": " + ec.message());
  const auto finished = [&](const Case& c) {
    const fs::path dir = out / "cases" / c.id;
    const json k = read_json_or_null(dir / "case.json");
    return trusted_case(k, c, dir) ? k : json(nullptr);
  };
  std::vector<const Case*> todo;
  for (const Case& c : cases) {
    if (std::any_of(todo.begin(), todo.end(), [&](const Case* t) { return t->id == c.id; })) {
      throw std::logic_error("run_cases: case " + c.id + " is listed twice");
    }
    if (finished(c).is_null()) todo.push_back(&c);
  }
  if (!todo.empty()) {
    Scheduler sched(config, opt, log);
    sched.run(todo, cases.size() - todo.size(), cases.size());
  }
  std::vector<json> got;
  for (const Case& c : cases) got.push_back(finished(c));
  return got;
}

RunTally run_suite(const Config& config, const RunOptions& options, std::ostream& log) {
  RunOptions opt = options;
  if (opt.drlab.empty()) opt.drlab = fs::read_symlink("/proc/self/exe").string();
  const fs::path out(opt.out);
  std::error_code ec;
  fs::create_directories(out / "cases", ec);
  if (ec) throw OutputError("cannot write --out " + out.string() + ": " + ec.message());
  // --merge only reads the cases; a run holds its shard's lock until it returns.
  std::optional<SuiteLock> lock;
  if (!opt.merge_only) lock.emplace(out, opt.shard, "suite");
  std::vector<const Case*> mine;
  for (const Case& c : config.cases) {
    if (c.index % opt.shard.count == opt.shard.index) mine.push_back(&c);
  }
  const auto finished = [&](const Case& c) {
    const fs::path dir = out / "cases" / c.id;
    const json k = read_json_or_null(dir / "case.json");
    return trusted_case(k, c, dir) ? k : json(nullptr);
  };
  // A bisection's probes follow the grid's cases in index order; a shard takes every N-th
  // bisection, whole (its probes depend on each other), and --merge replays them all.
  const auto first_probe = [&](const Bisection& b) { return config.cases.size() + b.index * kMaxProbes; };
  std::vector<const Bisection*> my_bisections;
  for (const Bisection& b : config.bisections) {
    if (opt.merge_only || b.index % opt.shard.count == opt.shard.index) my_bisections.push_back(&b);
  }
  RunTally tally;
  tally.total = mine.size();
  json runner = nullptr;
  if (!opt.merge_only) {
    std::vector<const Case*> todo;
    for (const Case* c : mine) {
      if (finished(*c).is_null()) todo.push_back(c);
    }
    Scheduler sched(config, opt, log);
    const auto t0 = Clock::now();
    tally = sched.run(todo, mine.size() - todo.size(), mine.size());
    // Then the bisections, a round at a time: every search's next probe(s) at once, in
    // parallel across searches, until none needs another.
    std::deque<Case> probes;  // the scheduler holds pointers: a deque keeps them valid
    for (;;) {
      std::vector<const Case*> round;
      for (const Bisection* b : my_bisections) {
        for (Case& c : replay_bisection(*b, first_probe(*b), finished).needed) {
          probes.push_back(std::move(c));
          round.push_back(&probes.back());
        }
      }
      if (round.empty()) break;
      const std::size_t before = tally.ran;
      tally = sched.run(round, tally.resumed, tally.ran + round.size());
      if (tally.ran == before) break;  // nothing finished (cannot happen: a step's failure is an outcome)
    }
    tally.total = mine.size() + probes.size();
    const double wall = seconds(Clock::now() - t0);
    // The runner's own cost per case: its wall time minus the time inside its steps' processes.
    runner = {{"jobs", opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency())},
              {"ran", tally.ran},
              {"resumed", tally.resumed},
              {"wall_s", wall},
              {"cases_wall_s", sched.case_wall_s},
              {"steps_wall_s", sched.child_wall_s},
              {"overhead_fraction",
               sched.case_wall_s > 0 ? json((sched.case_wall_s - sched.child_wall_s) / sched.case_wall_s) : json(nullptr)}};
  }
  std::vector<json> cases;
  std::vector<std::string> missing;
  for (const Case* c : mine) {
    json k = finished(*c);
    if (k.is_null()) {
      missing.push_back(c->id);
      continue;
    }
    if (opt.merge_only && is_failure(k.value("outcome", ""))) ++tally.failed;
    cases.push_back(std::move(k));
  }
  json bisections = json::array();
  for (const Bisection* b : my_bisections) {
    BisectionState st = replay_bisection(*b, first_probe(*b), finished);
    for (json& k : st.ran) cases.push_back(std::move(k));
    for (const Case& c : st.needed) missing.push_back(c.id);
    bisections.push_back(std::move(st.record));
  }
  tally.missing = missing.size();
  if (!missing.empty()) {
    log << "drlab suite: " << missing.size() << " of " << mine.size() << " cases have no finished case.json (first: "
        << (out / "cases" / missing.front()).string() << "); no summary written\n";
    return tally;
  }
  const bool sharded = opt.shard.count > 1 && !opt.merge_only;
  fs::path path = out / "summary.json";
  if (sharded) {
    fs::create_directories(out / "shards", ec);
    if (ec) throw OutputError("cannot write " + (out / "shards").string() + ": " + ec.message());
    path = out / "shards" / (std::to_string(opt.shard.index) + "-of-" + std::to_string(opt.shard.count) + ".json");
  }
  json summary = summary_of(config, cases, sharded ? std::optional<Shard>(opt.shard) : std::nullopt, runner);
  summary["bisections"] = bisections;
  summary["skipped_studies"] = config.skipped;
  write_json_atomically(path, summary);
  fs::path csv = path;
  csv.replace_extension(".csv");
  write_file_atomically(csv.string(), summary_csv(summary));
  tally.summary_path = path.string();
  return tally;
}

}  // namespace drlab::suite
