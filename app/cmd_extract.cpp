// dembench extract TRAJ.h5 [-o OBS.json]: the observables of one run (design §7).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "dembench/output_file.hpp"
#include "dembench/validation/extract_stream.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::cli {

namespace {
struct ExtractArgs {
  std::string trajectory;
  std::string output;
  double t_start = 0.0;
  double t_end = 0.0;
  CLI::Option* t_start_given = nullptr;  // any value given is used, and checked
  CLI::Option* t_end_given = nullptr;
  bool no_stationarity = false;
  bool quiet = false;
  validation::ExtractOptions options;
};
}  // namespace

void register_extract(CLI::App& app) {
  auto args = std::make_shared<ExtractArgs>();
  auto* cmd = app.add_subcommand(
      "extract", "Measure one run's observables, each with its uncertainty, from a common "
                 "trajectory; writes OBS.json (default: TRAJ with extension .obs.json).");
  cmd->add_option("trajectory", args->trajectory, "Trajectory file (HDF5, design §6)")
      ->required()
      ->check(existing_file());
  cmd->add_option("-o,--output", args->output, "Observables JSON to write");
  cmd->add_option("--wall-exclusion", args->options.wall_exclusion_d,
                  "Diameters excluded next to each wall")
      ->capture_default_str();
  cmd->add_option("--bin-width", args->options.bin_width_d,
                  "Velocity-profile bin width, in diameters")
      ->capture_default_str();
  args->t_start_given = cmd->add_option(
      "--t-start", args->t_start, "Start of the window in s (default: end of the pre-shear stage)");
  args->t_end_given =
      cmd->add_option("--t-end", args->t_end, "End of the window in s (default: end of the run)");
  cmd->add_flag("--no-stationarity", args->no_stationarity,
                "Keep the whole production stage (no stationarity test)");
  cmd->add_flag("-q,--quiet", args->quiet, "Do not print the table");
  cmd->callback([args] {
    validation::ExtractOptions opt = args->options;
    if (*args->t_start_given) opt.t_start = args->t_start;
    if (*args->t_end_given) opt.t_end = args->t_end;
    opt.stationarity_test = !args->no_stationarity;
    validation::validate_options(opt);  // before reading what may be a large file
    const std::filesystem::path in = args->trajectory;
    std::filesystem::path out = args->output;
    if (out.empty() && !in.empty()) out = std::filesystem::path(in).replace_extension(".obs.json");
    check_output_path(out, {in}, "extract -o");
    // Streamed: memory stays a few frames whatever the run's length.
    const validation::Observables o = validation::extract_file(in, opt);
    validation::write_observables(out, o);
    if (!args->quiet) std::cout << validation::format_table(o);
    std::cout << fmt::format("wrote {}\n", out.string());
  });
}

}  // namespace dembench::cli
