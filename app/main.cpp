#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {
namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }
}  // namespace dembench::cli

int main(int argc, char** argv) {
  using namespace dembench::cli;
  CLI::App app{"dembench: one shear-cell case through several DEM engines, one trajectory "
               "format, one extractor, the paper's claims as checks."};
  app.require_subcommand(1);
  register_engines(app);
  register_check_case(app);
  register_prepare(app);
  register_run(app);
  register_extract(app);
  register_report(app);
  register_verify(app);
  register_bench(app);
  register_campaign(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const dembench::Error& e) {
    std::cerr << "dembench: " << e.what() << '\n';
    return kExitSuiteError;
  } catch (const std::exception& e) {
    std::cerr << "dembench: internal error: " << e.what() << '\n';
    return kExitSuiteError;
  }
  return exit_code();
}
