#include <fmt/format.h>

#include <iostream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "dembench/campaign.hpp"
#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {

namespace {

struct CheckCaseArgs {
  std::vector<std::string> files;
  bool quiet = false;
};

// Returns true when the file is valid; prints its derived quantities or all
// of its errors.
bool check_one(const std::string& file, bool quiet) {
  try {
    if (is_campaign_file(file)) {
      const auto c = load_campaign(file);
      fmt::print("{}: campaign '{}' is valid: {} jobs from base {}\n", file, c.name, c.jobs.size(),
                 c.base_case.string());
      if (!quiet)
        for (const auto& j : c.jobs) {
          std::string ov;
          for (const auto& [k, v] : j.overrides) ov += fmt::format(" {}={}", k, v);
          fmt::print("  {:<24}{}\n", j.name, ov);
        }
    } else {
      const auto c = load_case(file);
      fmt::print("{}: valid\n", file);
      if (!quiet) fmt::print("{}", describe(c, derive(c)));
    }
    return true;
  } catch (const CaseError& e) {
    std::cerr << e.what() << '\n';
    return false;
  }
}

}  // namespace

void register_check_case(CLI::App& app) {
  auto args = std::make_shared<CheckCaseArgs>();
  auto* cmd = app.add_subcommand(
      "check-case", "Validate case or campaign files; print derived quantities, or every error with file, line and key.");
  cmd->add_option("files", args->files, "Case or campaign TOML files")->required()->check(existing_file());
  cmd->add_flag("-q,--quiet", args->quiet, "Print only the verdict per file");
  cmd->callback([args] {
    int bad = 0;
    for (const auto& f : args->files) bad += check_one(f, args->quiet) ? 0 : 1;
    if (bad > 0) {
      throw CaseError({{fmt::format("{} of {} files", bad, args->files.size()), 0, "",
                        "did not pass check-case (errors above)."}});
    }
  });
}

}  // namespace dembench::cli
