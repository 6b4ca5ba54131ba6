// drlab: one executable, one subcommand per stage of the pipeline.
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common.h"
#include "drlab/version.h"
#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// An unknown option (CLI11's ExtrasError, "The following argument was not expected: --x"):
// names the nearest option of the subcommand it was given to (or of drlab), when one is near.
void suggest_options(CLI::App& app, const std::string& message) {
  CLI::App* scope = &app;
  for (CLI::App* sub : app.get_subcommands()) scope = sub;
  std::vector<std::string> names;
  for (const CLI::Option* opt : scope->get_options()) {
    for (const std::string& n : opt->get_lnames()) names.push_back("--" + n);
  }
  if (scope == &app) {
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  }
  const auto colon = message.find(": ");
  std::istringstream extras(colon == std::string::npos ? std::string() : message.substr(colon + 2));
  for (std::string word; extras >> word;) {
    if (!word.starts_with("-") && scope != &app) continue;
    const std::string key = word.substr(0, word.find('='));
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const std::string& n : names) {
      const std::size_t d = edit_distance(key, n);
      if (d < best_d) best_d = d, best = n;
    }
    if (!best.empty() && best_d > 0 && best_d <= std::max<std::size_t>(2, key.size() / 3)) {
      std::cerr << key << ": did you mean " << best << "?\n";
    }
  }
}

// drlab verify on transparent huge pages (issue 25, requirement 3). On a 50,000-vertex coastline
// a quarter of the verifier's time was page faults: 13,400 first touches of its topology, index
// and exact-arithmetic arrays in a 41 MB process (perf: the kernel's fault path, not our code).
// glibc's malloc asks the kernel for 2 MB pages when its tunable glibc.malloc.hugetlb=1 is set
// (glibc >= 2.35); with the kernel's THP mode "madvise" (this machine's) nothing else gets them.
// A tunable is read only when a process starts, so verify re-executes itself once with it set:
// 3,500 faults instead of 13,400, 0.28 s of CPU instead of 0.37 s, for 5 MB more resident memory
// (docs/performance.md). Not drlab mesh, whose peak resident memory is measured against
// Triangle's (36 MB against 33 MB with it), not a small mesh (below), and not the sanitizer
// builds (their allocator is not glibc's: the exec would only repeat their slow start). Left alone: an environment that sets
// GLIBC_TUNABLES itself, DRLAB_NO_HUGE_PAGES=1, a kernel whose THP mode is not "madvise"
// ("always" gives them already, "never" not at all), and an exec that fails (verify goes on).
void verify_on_huge_pages(int argc, char** argv) {
#if defined(__SANITIZE_ADDRESS__)
  return;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return;
#endif
#endif
  if (argc < 2 || std::strcmp(argv[1], "verify") != 0) return;
  if (std::getenv("GLIBC_TUNABLES") != nullptr || std::getenv("DRLAB_NO_HUGE_PAGES") != nullptr) return;
  // Only for a large mesh (an argument MESH whose MESH.ele exceeds 1 MB, about 30,000
  // triangles): a small verify gains nothing from 2 MB pages and the exec costs it 5 ms, which
  // the suites' thousands of small cases would pay.
  bool large = false;
  for (int i = 2; i < argc && !large; ++i) {
    struct stat st {};
    large = ::stat((std::string(argv[i]) + ".ele").c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > (1 << 20);
  }
  if (!large) return;
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  if (!std::getline(thp, mode) || mode.find("[madvise]") == std::string::npos) return;
  // The executable's own path, not /proc/self/exe itself: the process keeps its name ("drlab"
  // in ps, perf and the kernel's messages, not "exe").
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof self - 1) return;
  self[n] = '\0';
  if (::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1) != 0) return;
  ::execv(self, argv);
  ::unsetenv("GLIBC_TUNABLES");  // the exec failed: go on as before
}

}  // namespace

int main(int argc, char** argv) {
  verify_on_huge_pages(argc, argv);
  drlab::cli::set_program_start();  // --time-limit counts from here (cli/common.h)
  // A write beyond RLIMIT_FSIZE then fails with EFBIG, which the atomic writer reports as
  // an unusable output (exit 2), instead of killing drlab with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"drlab: a research harness for 2D Delaunay refinement (S. Pav, Delaunay Refinement Algorithms)"};
  app.set_version_flag("--version", std::string(drlab::kVersion) + " (" + drlab::kGitRevision + ")");
  app.require_subcommand(1);
  app.footer("Exit status (each subcommand's --help has its own): 0 success; 1 a check failed (verify), a suite "
             "case failed or a search found a violation; 2 bad input, option or --out (file, line and problem; nothing written); 3 internal "
             "error; 130 interrupted by SIGINT or SIGTERM (mesh, suite, search). Start: README.md, Quick start.");
  std::map<std::string, drlab::cli::Runner> runners;
  drlab::cli::add_info_command(app, runners["info"]);
  drlab::cli::add_mesh_command(app, runners["mesh"]);
  drlab::cli::add_verify_command(app, runners["verify"]);
  drlab::cli::add_generate_command(app, runners["generate"]);
  drlab::cli::add_replay_command(app, runners["replay"]);
  drlab::cli::add_engines_command(app, runners["engines"]);
  drlab::cli::add_lfs_command(app, runners["lfs"]);
  drlab::cli::add_constants_command(app, runners["constants"]);
  drlab::cli::add_suite_command(app, runners["suite"]);
  drlab::cli::add_search_command(app, runners["search"]);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) suggest_options(app, e.what());
    return rc == 0 ? 0 : drlab::cli::kExitBadInput;
  }
  for (auto* sub : app.get_subcommands()) {
    auto it = runners.find(sub->get_name());
    if (it == runners.end() || !it->second) continue;
    try {
      return it->second();
    } catch (const drlab::InputError& e) {
      std::cerr << e.what() << '\n';
      return drlab::cli::kExitBadInput;
    } catch (const drlab::OutputError& e) {
      // An output that could not be written (a missing or read-only directory, a file where
      // a directory is wanted, a device, a full disk): a usage problem, exit 2; the message
      // names the path and the reason; nothing half-written is left behind.
      std::cerr << "drlab " << sub->get_name() << ": " << e.what() << '\n';
      return drlab::cli::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "drlab " << sub->get_name() << ": internal error: " << e.what() << '\n';
      return drlab::cli::kExitInternal;
    }
  }
  return drlab::cli::kExitInternal;
}
