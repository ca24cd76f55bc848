// dembench campaign CAMPAIGN.toml --engines a,b,c [-j N] -o DIR (design §11).
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <memory>

#include "campaign_runner.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "engine_list.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {

namespace {
struct CampaignArgs {
  CampaignOptions options;
  std::string file, out, engines, emit;
  bool no_run = false, no_figures = false;
};

}  // namespace

void register_campaign(CLI::App& app) {
  auto a = std::make_shared<CampaignArgs>();
  auto* cmd = app.add_subcommand(
      "campaign",
      "Run a campaign's jobs on several engines (resumable; each job in its own folder and "
      "process), then extract, check and report. Exit 0: all jobs done and claims reproduced; "
      "3: claims not reproduced; 4: some jobs failed (listed); 1: the suite failed.");
  cmd->add_option("campaign", a->file, "Campaign file (TOML)")->required()->check(existing_file());
  cmd->add_option("--engines", a->engines, "Comma-separated engines, e.g. reference,liggghts,yade")->required();
  cmd->add_option("-j,--jobs", a->options.parallel_jobs, "Jobs run at once")->check(positive());
  cmd->add_option("-o,--output", a->out, "Campaign folder")->required()->check(output_folder());
  cmd->add_option("--timeout", a->options.timeout_seconds, "Per-job time limit in seconds")->check(positive());
  cmd->add_option("--threads", a->options.threads, "Threads per job")->check(positive());
  cmd->add_option("--ranks", a->options.ranks, "MPI ranks per LIGGGHTS job")->check(positive());
  cmd->add_flag("--no-run", a->no_run, "Run nothing: summarise and report what the folder holds");
  cmd->add_flag("--no-figures", a->no_figures, "Report without figures (no Python)");
  cmd->add_option("--emit", a->emit, "Write cluster scripts instead of running: 'slurm'")
      ->check(CLI::IsMember({"slurm"}));
  cmd->callback([a] {
    auto o = a->options;
    o.file = a->file;
    o.out = a->out;
    o.engines = split_engine_list(a->engines);
    o.run = !a->no_run;
    o.figures = !a->no_figures;
    o.executable = std::filesystem::read_symlink("/proc/self/exe");
    if (a->emit == "slurm") {
      const auto submit = emit_slurm(o);
      fmt::print("wrote the Slurm scripts; submit with: bash {}\n", submit.string());
      return;
    }
    const auto s = run_campaign(o);
    std::size_t done = 0;
    for (const auto& r : s.records) done += (r.status == "done" || r.status == "skipped") ? 1 : 0;
    fmt::print("campaign: {} of {} jobs complete, {} failed; summary {}\n", done, s.records.size(),
               s.failed, (o.out / "summary.md").string());
    for (const auto& r : s.records)
      if (r.status == "failed") fmt::print("  failed {}/{}: {}\n", r.job, r.engine, r.reason);
    if (!s.report.empty()) fmt::print("report: {}\n", s.report.string());
    if (s.failed > 0) set_exit_code(kExitJobsFailed);
    else if (s.claims_failed) set_exit_code(kExitClaimsFailed);
  });
}

}  // namespace dembench::cli
