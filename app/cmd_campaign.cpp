#include "commands.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {

void register_campaign(CLI::App& app) {
  auto* cmd = app.add_subcommand("campaign", "Not available in this build yet.");
  cmd->allow_extras();
  cmd->callback([] {
    throw NotAvailableError("'dembench campaign' is not available in this build yet.");
  });
}

}  // namespace dembench::cli
