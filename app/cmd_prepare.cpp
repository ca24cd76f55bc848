// dembench prepare CASE -o STATE.h5: the shared initial state (design §3).
#include <fmt/format.h>

#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "dembench/case.hpp"
#include "dembench/output_file.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/trajectory.hpp"
#include "progress_line.hpp"

namespace dembench::cli {

namespace {
struct PrepareArgs {
  std::string case_file;
  std::string output;
  int threads = 1;
};
}  // namespace

void register_prepare(CLI::App& app) {
  auto args = std::make_shared<PrepareArgs>();
  auto* cmd = app.add_subcommand(
      "prepare", "Build the shared initial state of a shear case: walls, loose packing, piston compaction.");
  cmd->add_option("case", args->case_file, "Shear case file (TOML)")->required()->check(existing_file());
  cmd->add_option("-o,--output", args->output, "State file to write (HDF5, one frame)")->required();
  cmd->add_option("--threads", args->threads, "OpenMP threads")->check(positive());
  cmd->callback([args] {
    check_output_path(args->output, {args->case_file}, "prepare -o");
    const Case c = load_case(args->case_file);
    ProgressLine line;
    const State s = prepare_shear_state(c, [&line](const Progress& p) { line(p); }, args->threads);
    line.finish();
    write_trajectory(args->output, s);
    std::size_t free = 0;
    for (auto k : s.particles.kind) free += (k == ParticleKind::bed || k == ParticleKind::intruder) ? 1 : 0;
    fmt::print("{}: {} particles ({} bed and intruders, {} wall), gap {:.4g} m to {:.4g} m, "
               "{} compaction steps in {:.2f} s\n",
               args->output, s.particles.size(), free, s.particles.size() - free, s.box.y_min,
               s.box.y_max, s.timing.steps, s.timing.loop_seconds);
  });
}

}  // namespace dembench::cli
