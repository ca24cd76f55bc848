#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "dembench/engine.hpp"

namespace dembench::cli {

void register_engines(CLI::App& app) {
  auto* cmd = app.add_subcommand("engines", "List the registered engines, whether each is found, and its version.");
  cmd->callback([] {
    fmt::print("{:<10} {:<7} {:<9} {:<24} {}\n", "engine", "found", "runnable", "version", "details");
    for (const auto& info : engine_registry()) {
      const auto engine = info.factory();
      const auto a = engine->probe();
      std::string details = a.found ? (a.executable.empty() ? info.description : a.executable.string())
                                    : a.reason;
      if (a.found && !a.runnable) details += " (running arrives with its adapter issue)";
      if (!a.build.empty()) details += "; " + a.build;
      fmt::print("{:<10} {:<7} {:<9} {:<24} {}\n", info.name, a.found ? "yes" : "no",
                 a.runnable ? "yes" : "no", a.version.empty() ? "-" : a.version, details);
    }
  });
}

}  // namespace dembench::cli
