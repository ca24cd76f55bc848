// dembench bench [--engines ...] [--sizes ...] [-o bench.json] [--check BASELINE.json]
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench_runner.hpp"
#include "campaign_layout.hpp"
#include "dembench/validation/observables.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "engine_list.hpp"
#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/plotting.hpp"

namespace dembench::cli {

namespace {
struct BenchArgs {
  BenchOptions options;
  std::string engines;  // empty: every installed engine
  std::string output = "bench.json";
  std::string check, from, plot;
};

void plot(const std::filesystem::path& json, const std::filesystem::path& png) {
  PlotScript p;
  p.script = std::filesystem::path(DEMBENCH_SOURCE_DIR) / "bench/plot_bench.py";
  p.args = {json.string(), png.string()};
  p.work_dir = png.has_parent_path() ? png.parent_path() : std::filesystem::path(".");
  p.log = png.string() + ".log";
  p.timeout = std::chrono::seconds(120);
  p.purpose = "the bench plot";
  run_plot_script(p);
  std::filesystem::remove(p.log);
}
}  // namespace

void register_bench(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench", "Per-step cost of each engine on the same replicated state (design §10): particle-steps/s, "
               "ratios to reference_dem, and the exponent of cost per step against N.");
  cmd->add_option("--engines", a->engines,
                  "Comma-separated engines (default: every installed one); ENGINE:LAW runs one under a contact "
                  "law, e.g. reference:yade (docs/contact_laws.md)");
  cmd->add_option("--sizes", a->options.sizes, "Target particle counts")->delimiter(',')->check(integer_in(1, 100'000'000));
  cmd->add_option("--steps", a->options.steps, "Time steps per run")->check(positive());
  cmd->add_option("--repeats", a->options.repeats, "Repeats per point (median reported)")->check(positive());
  cmd->add_option("--threads", a->options.threads,
                  "Comma-separated thread counts; each engine runs at every count it can use "
                  "(rows ENGINE@Nt, whose 'vs ref' is the speed-up over one thread)")
      ->delimiter(',')->check(positive());
  cmd->add_option("--ranks", a->options.ranks, "MPI ranks for LIGGGHTS")->check(positive());
  a->options.case_file = std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml";
  cmd->add_option("--state", a->options.state_file,
                  "The tile case's prepared state (dembench prepare CASE -o STATE.h5); default: prepare it")
      ->check(existing_file());
  cmd->add_option("--case", a->options.case_file, "Tile case (its state is replicated in x and z)")
      ->check(existing_file());
  cmd->add_option("-o,--output", a->output, "Results JSON (schema in bench/README.md)");
  cmd->add_option("--plot", a->plot, "PNG plot of cost per step against N (default: OUTPUT with .png)");
  cmd->add_option("--from", a->from, "Re-use a results JSON instead of measuring (for --check)")
      ->check(existing_file());
  cmd->add_flag("-v,--verbose", a->options.verbose, "Also print each run's engine output (kept in its log otherwise)");
  cmd->add_option("--check", a->check, "Baseline JSON: fail when the scaling or the reference/LIGGGHTS "
                                       "ratio misses it")->check(existing_file());
  cmd->callback([a] {
    BenchResult r;
    if (!a->from.empty()) {
      r = bench_from_json(read_json_file(a->from), a->from);
    } else {
      const std::vector<std::filesystem::path> inputs{a->options.state_file, a->options.case_file, a->check};
      check_output_path(a->output, inputs, "bench -o");
      if (!a->plot.empty()) check_output_path(a->plot, inputs, "bench --plot");
      auto o = a->options;
      o.engines = a->engines.empty() ? installed_engines("bench") : split_engine_list(a->engines);
      o.work_dir = std::filesystem::path(a->output).parent_path() / "bench.work";
      if (o.work_dir.is_relative()) o.work_dir = std::filesystem::absolute(o.work_dir);
      r = run_bench(o);
      write_text_file_atomically(a->output, to_json(r).dump(2) + "\n");
      const std::filesystem::path png = a->plot.empty() ? std::filesystem::path(a->output).replace_extension(".png")
                                                         : std::filesystem::path(a->plot);
      plot(a->output, png);
      fmt::print("wrote {} and {}\n", a->output, png.string());
    }
    fmt::print("{}", format_bench_table(r));
    fmt::print("(two cores, the second contended: thread and rank speed-ups here are noisy)\n");
    if (!a->check.empty()) {
      const auto failures = check_against_baseline(r, read_json_file(a->check), a->check);
      for (const auto& f : failures) fmt::print("bench check FAILED: {}\n", f);
      if (!failures.empty()) set_exit_code(kExitClaimsFailed);
      else fmt::print("bench check passed against {}\n", a->check);
    }
  });
}

}  // namespace dembench::cli
