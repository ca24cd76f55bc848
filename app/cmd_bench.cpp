#include "commands.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {

void register_bench(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Not available in this build yet.");
  cmd->allow_extras();
  cmd->callback([] {
    throw NotAvailableError("'dembench bench' is not available in this build yet.");
  });
}

}  // namespace dembench::cli
