// Subcommands of the single `drlab` executable. Each lives in its own cli/cmd_*.cpp and
// registers itself on the CLI11 app; main.cpp only wires them and maps exceptions to exit
// statuses: 0 success, 1 a check failed (verify), 2 bad input or usage (with file, line
// and problem printed; an option out of its range; an --out that cannot be written, the
// message naming the path; nothing half-written is left, engine/core/atomic_file.h),
// 3 an internal error. README, "The contract".
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace drlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;
// SIGINT or SIGTERM stopped the command (128 + SIGINT, as a shell reports it).
inline constexpr int kExitInterrupted = 130;

// Each add_* registers a subcommand; the returned callback (set through the reference)
// runs it and returns the process exit status.
using Runner = std::function<int()>;
void add_info_command(CLI::App& app, Runner& run);
void add_mesh_command(CLI::App& app, Runner& run);
void add_verify_command(CLI::App& app, Runner& run);
void add_generate_command(CLI::App& app, Runner& run);
void add_replay_command(CLI::App& app, Runner& run);
void add_engines_command(CLI::App& app, Runner& run);
void add_lfs_command(CLI::App& app, Runner& run);
void add_constants_command(CLI::App& app, Runner& run);
void add_suite_command(CLI::App& app, Runner& run);
void add_search_command(CLI::App& app, Runner& run);

}  // namespace drlab::cli
