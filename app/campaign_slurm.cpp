// --emit slurm: the same jobs and folder layout as a local campaign, as Slurm
// job arrays (states, then runs, then one extract-and-report step), so a
// cluster can run the paper matrix.
#include <fmt/format.h>

#include "campaign_layout.hpp"
#include "dembench/adapter_support.hpp"
#include "campaign_runner.hpp"
#include "dembench/campaign.hpp"
#include "dembench/engine.hpp"

namespace dembench::cli {

namespace fs = std::filesystem;

fs::path emit_slurm(const CampaignOptions& o) {
  const Campaign camp = load_campaign(o.file);
  const CampaignLayout layout{fs::absolute(o.out)};
  const std::string exe = fs::absolute(o.executable).string();
  write_text_file_atomically(layout.root / "campaign.toml", read_file(o.file));
  std::map<std::string, std::string> states;
  std::string state_lines, run_lines;
  for (const auto& job : camp.jobs) {
    write_text_file_atomically(layout.job_case(job.name), job.spec.source_text);
    const std::string text = state_case_text(job);
    const std::string key = state_key(text);
    if (states.emplace(key, text).second) {
      const fs::path dir = layout.state_dir(key);
      write_text_file_atomically(dir / "case.toml", text);
      state_lines += fmt::format("{} prepare {} -o {}\n", exe, (dir / "case.toml").string(),
                                 (dir / "state.h5").string());
    }
    for (const auto& engine : o.engines) {
      if (!job.runs_on(engine)) continue;
      const JobPaths p = layout.job(job.name, engine);
      std::string ranks;
      const int engine_ranks = engine_capabilities(engine).ranks_for(o.ranks);
      if (engine_ranks > 1) ranks = fmt::format(" --ranks {}", engine_ranks);
      run_lines += fmt::format(
          "{exe} run {case} --engine {e} --state {state} -o {traj} --work-dir {work} --threads {t}{ranks} "
          "> {log} 2>&1 && {exe} extract {traj} -o {obs} >> {log} 2>&1\n",
          fmt::arg("exe", exe), fmt::arg("case", layout.job_case(job.name).string()), fmt::arg("e", engine),
          fmt::arg("state", (layout.state_dir(key) / "state.h5").string()),
          fmt::arg("traj", p.trajectory.string()), fmt::arg("work", p.work.string()),
          fmt::arg("t", o.threads), fmt::arg("ranks", ranks), fmt::arg("log", p.log.string()),
          fmt::arg("obs", p.observables.string()));
    }
  }
  const fs::path dir = layout.root / "slurm";
  write_text_file_atomically(dir / "states.txt", state_lines);
  write_text_file_atomically(dir / "runs.txt", run_lines);
  auto array_script = [&](const char* name, const char* list, std::size_t count, int cpus) {
    return fmt::format(
        "#!/bin/bash\n#SBATCH --job-name=dembench-{name}\n#SBATCH --array=1-{n}\n"
        "#SBATCH --cpus-per-task={cpus}\n#SBATCH --time={hours}:00:00\n"
        "#SBATCH --output={dir}/{name}-%a.out\nset -euo pipefail\n"
        "line=$(sed -n \"${{SLURM_ARRAY_TASK_ID}}p\" {dir}/{list})\nbash -c \"$line\"\n",
        fmt::arg("name", name), fmt::arg("n", count), fmt::arg("cpus", cpus),
        fmt::arg("hours", std::max(1, o.timeout_seconds / 3600)), fmt::arg("dir", dir.string()),
        fmt::arg("list", list));
  };
  const auto count_lines = [](const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); };
  write_text_file_atomically(dir / "states.sbatch", array_script("states", "states.txt", count_lines(state_lines), o.threads));
  write_text_file_atomically(dir / "runs.sbatch", array_script("runs", "runs.txt", count_lines(run_lines), std::max(o.threads, o.ranks)));
  std::string engines;
  for (const auto& e : o.engines) engines += (engines.empty() ? "" : ",") + e;
  write_text_file_atomically(dir / "report.sbatch",
                        fmt::format("#!/bin/bash\n#SBATCH --job-name=dembench-report\n#SBATCH --output={}/report.out\n"
                                    "{} campaign {} --engines {} -o {} --no-run\n",
                                    dir.string(), exe, (layout.root / "campaign.toml").string(), engines,
                                    layout.root.string()));
  write_text_file_atomically(dir / "submit.sh",
                        fmt::format("#!/bin/bash\n# Submits the three stages with dependencies.\nset -euo pipefail\ncd {}\n"
                                    "s=$(sbatch --parsable states.sbatch)\n"
                                    "r=$(sbatch --parsable --dependency=afterok:$s runs.sbatch)\n"
                                    "sbatch --dependency=afterany:$r report.sbatch\n",
                                    dir.string()));
  fs::permissions(dir / "submit.sh", fs::perms::owner_exec, fs::perm_options::add);
  return dir / "submit.sh";
}

}  // namespace dembench::cli
