// What the end-to-end tests of tests/cli share: running a command line and reading its output
// and files. Header-only, one copy for test_cli.cpp, test_suite.cpp, test_first_hour.cpp,
// test_reliability_26.cpp and test_verify_verdicts.cpp.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace drlab::cli_tests {

struct Result {
  int status = -1;   // the exit status; -1 when the command did not exit (a signal)
  std::string out;   // what it printed (stderr too when the line redirects it)
};

// Runs a shell command line as written.
inline Result run_command(const std::string& cmd) {
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.out += buf.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}
// The same with stderr in the output.
inline Result sh(const std::string& cmd) { return run_command(cmd + " 2>&1"); }

// A path quoted for the shell (the tests' paths hold no quote).
inline std::string q(const std::filesystem::path& p) {
  std::string s(1, '\'');
  s.append(p.string()).append(1, '\'');  // appended: GCC 12's -Wrestrict misfires on operator+ here
  return s;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(slurp(p)); }

}  // namespace drlab::cli_tests
