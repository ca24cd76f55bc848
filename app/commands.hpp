#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself here.
// A command's callback throws dembench::Error on failure; main() maps errors
// to exit codes (see README "Exit status").
#include <CLI/CLI.hpp>

namespace dembench::cli {

// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitSuiteError = 1;     // the suite itself failed (bad input, engine error)
inline constexpr int kExitUsage = 2;          // the command line is wrong (unknown command or option, bad value)
inline constexpr int kExitClaimsFailed = 3;   // checks ran; some paper claims not reproduced
inline constexpr int kExitJobsFailed = 4;     // a campaign finished, some of its jobs failed

// Commands that finish with a non-zero but non-error status set this.
void set_exit_code(int code);
int exit_code();

void register_engines(CLI::App& app);
void register_check_case(CLI::App& app);
void register_prepare(CLI::App& app);
void register_run(CLI::App& app);
void register_extract(CLI::App& app);
void register_report(CLI::App& app);
void register_verify(CLI::App& app);
void register_bench(CLI::App& app);
void register_campaign(CLI::App& app);
void register_early_stop(CLI::App& app);

}  // namespace dembench::cli
