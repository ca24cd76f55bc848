#include "commands.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {

void register_verify(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "Not available in this build yet.");
  cmd->allow_extras();
  cmd->callback([] {
    throw NotAvailableError("'dembench verify' is not available in this build yet.");
  });
}

}  // namespace dembench::cli
