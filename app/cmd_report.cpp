// dembench report DIR [-o report.html]: checks, agreement, figures (design §8, §11).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "dembench/engine.hpp"
#include "engine_list.hpp"
#include "dembench/validation/report.hpp"

namespace dembench::cli {

namespace {
struct ReportArgs {
  std::string dir, html, markdown, criteria, plot_script;
  bool no_figures = false;
};
}  // namespace

void register_report(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report",
      "Check the paper's claims on every obs.json / *.obs.json under DIR (searched "
      "recursively; bench.json files add the cost tables) and write one self-contained HTML "
      "page plus a Markdown summary. Exit 0: all checks that could run passed; 3: some "
      "claims were not reproduced; 1: the suite failed.");
  cmd->add_option("dir", args->dir, "Folder with the runs' observables")
      ->required()
      ->check(existing_folder());
  cmd->add_option("-o,--output", args->html, "HTML report (default DIR/report.html)");
  cmd->add_option("--markdown", args->markdown, "Markdown summary (default: the HTML path, .md)");
  cmd->add_option("--criteria", args->criteria,
                  "Criteria file (default: validation/criteria.toml of this source tree)");
  cmd->add_option("--plot-script", args->plot_script,
                  "Plotting script (default: validation/plot_report.py)");
  cmd->add_flag("--no-figures", args->no_figures, "Skip the figures (no Python needed)");
  cmd->callback([args] {
    validation::ReportOptions opt;
    opt.dir = args->dir;
    opt.html = args->html;
    opt.markdown = args->markdown;
    opt.criteria = args->criteria;
    opt.plot_script = args->plot_script;
    opt.figures = !args->no_figures;
    opt.reference_engine = reference_engine_name();
    opt.own_laws = own_contact_laws();
    const validation::ReportOutcome r = validation::write_report(opt);
    std::cout << r.markdown_text << '\n'
              << fmt::format("wrote {} and {}\n", r.html.string(), r.markdown.string());
    if (r.claims_failed()) set_exit_code(kExitClaimsFailed);
  });
}

}  // namespace dembench::cli
