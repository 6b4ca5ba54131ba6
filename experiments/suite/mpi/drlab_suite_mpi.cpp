// drlab-suite-mpi: a suite across MPI ranks (issue #13, requirement 2).
//
//   mpirun -n N build/drlab-suite-mpi CONFIG --out DIR [--jobs J] [--drlab PATH] [suite options]
//
// Rank r of N runs `drlab suite CONFIG --out DIR --shard r/N --quiet` as a child process (the
// shard partition of experiments/suite/suite.h: every case belongs to exactly one rank), all
// ranks meet at a barrier, and rank 0 runs `drlab suite CONFIG --out DIR --merge`, which
// writes DIR/summary.json. DIR must be on a file system every rank sees (one machine, or a
// cluster's shared one). The ranks exchange nothing but their exit statuses: the suite's
// state is its directory, which is also what makes a rerun resume.
//
// Each rank runs J cases at once; by default the node's cores divided among the ranks that
// share the node (MPI_COMM_TYPE_SHARED), at least one.
//
//   mpirun -n N build/drlab-suite-mpi --search CONFIG --out DIR [--jobs J] [--drlab PATH]
//
// runs a worst-case search (docs/search.md) instead: rank r runs `drlab search CONFIG --out DIR
// --shard r/N --quiet`; the ranks replay the same plan and each runs its part of every batch,
// waiting on the shared directory for the others' cases; rank 0 writes trace.jsonl, summary.json
// and best.poly, so there is no merge.
//
// Exit status: the largest of the ranks' suite statuses and the merge's (0 every case finished
// without a failure, 1 a case failed or the merge found one missing, 2 a usage problem).
#include <mpi.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

int run(const std::vector<std::string>& args) {
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (std::string& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, a[0].c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "drlab-suite-mpi: cannot start %s: %s\n", a[0].c_str(), std::strerror(errno));
    return 3;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 3;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 3;
}

void usage() {
  std::fprintf(stderr,
               "usage: mpirun -n N drlab-suite-mpi [--search] CONFIG --out DIR [--jobs J] [--drlab PATH] [--grace S]\n"
               "Rank r runs drlab suite CONFIG --out DIR --shard r/N; after a barrier rank 0 merges "
               "(drlab suite --merge) into DIR/summary.json. docs/suite.md.\n"
               "--search: rank r runs drlab search CONFIG --out DIR --shard r/N (no merge: rank 0 writes the "
               "results). docs/search.md.\n");
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  int local = 1;
  MPI_Comm_size(node, &local);
  MPI_Comm_free(&node);

  std::string config, out, jobs, grace;
  bool search = false;
  // drlab beside this executable unless given.
  std::string drlab = (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "drlab").string();
  int bad = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string& into) {
      if (i + 1 >= argc) {
        bad = 1;
        return;
      }
      into = argv[++i];
    };
    if (a == "--out") {
      value(out);
    } else if (a == "--jobs" || a == "-j") {
      value(jobs);
    } else if (a == "--drlab") {
      value(drlab);
    } else if (a == "--grace") {
      value(grace);
    } else if (a == "--search") {
      search = true;
    } else if (a == "--help" || a == "-h") {
      if (rank == 0) usage();
      MPI_Finalize();
      return 0;
    } else if (config.empty() && a.rfind("-", 0) != 0) {
      config = a;
    } else {
      bad = 1;
    }
  }
  if (bad || config.empty() || out.empty()) {
    if (rank == 0) usage();
    MPI_Finalize();
    return 2;
  }
  if (jobs.empty()) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    jobs = std::to_string(std::max(1u, cores / static_cast<unsigned>(local)));
  }
  std::vector<std::string> shard{drlab,   search ? "search" : "suite", config, "--out", out, "--shard",
                                 std::to_string(rank) + "/" + std::to_string(size), "--jobs", jobs, "--quiet"};
  if (!grace.empty()) {
    shard.push_back("--grace");
    shard.push_back(grace);
  }
  const int mine = run(shard);
  int worst = 0;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);  // also the barrier
  int result = worst;
  if (rank == 0) {
    // A usage problem (2) means nothing ran; otherwise merge what the ranks finished.
    if (worst != 2 && !search) result = std::max(worst, run({drlab, "suite", config, "--out", out, "--merge"}));
  }
  MPI_Bcast(&result, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return result;
}
