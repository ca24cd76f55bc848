#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "dembench/error.hpp"
#include "dembench/version.hpp"
#include "wait_policy.hpp"

namespace dembench::cli {
namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }
}  // namespace dembench::cli

namespace {
// CLI11 reads an unknown first word as a missing subcommand ("A subcommand is
// required"); name it instead, with the commands there are.
std::string unknown_command(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  std::string names;
  for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) return {};
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return fmt::format("'{}' is not a dembench command; the commands are {}.", argv[1], names);
}

// Help and version go to stdout with status 0; every other parse error is a
// usage error, one line naming the option, and status 2 (README, "Exit status").
int usage_error(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
  std::cerr << "dembench: " << e.what() << "\nRun 'dembench --help' or 'dembench COMMAND --help' for the options.\n";
  return dembench::cli::kExitUsage;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace dembench::cli;
  choose_wait_policy(argc, argv);
  CLI::App app{"dembench: one shear-cell case through several DEM engines, one trajectory "
               "format, one extractor, the paper's claims as checks."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("dembench ") + dembench::kVersion);
  // `--help` lists the commands in this order: the order a new user needs
  // them (app/tests/test_cli_messages.cpp).
  register_engines(app);
  register_check_case(app);
  register_prepare(app);
  register_run(app);
  register_extract(app);
  register_early_stop(app);
  register_report(app);
  register_campaign(app);
  register_verify(app);
  register_bench(app);
  if (const auto msg = unknown_command(app, argc, argv); !msg.empty()) {
    std::cerr << "dembench: " << msg << '\n';
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return usage_error(app, e);
  } catch (const dembench::Error& e) {
    std::cerr << "dembench: " << e.what() << '\n';
    return kExitSuiteError;
  } catch (const std::exception& e) {
    std::cerr << "dembench: internal error: " << e.what() << '\n';
    return kExitSuiteError;
  }
  return exit_code();
}
