// --emit slurm: the same jobs and folder layout as a local campaign, as Slurm
// job arrays (states, then runs, then one extract-and-report step), so a
// cluster can run the paper matrix. Every path and value in a script or in
// a line of states.txt/runs.txt (each run by `bash -c`) is shell-quoted:
// the output folder and the executable's path are the user's and may hold
// any character.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "campaign_layout.hpp"
#include "dembench/adapter_support.hpp"
#include "campaign_runner.hpp"
#include "dembench/campaign.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"

namespace dembench::cli {

namespace fs = std::filesystem;

namespace {

// One shell word: bare when it holds only characters no shell treats
// specially, else in single quotes with each ' written as '\''.
std::string shell_quote(const std::string& s) {
  const bool bare = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                      "0123456789_./,:=+@%-") == std::string::npos;
  if (bare) return s;
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string q(const fs::path& p) { return shell_quote(p.string()); }

// The lists hold one command a line and sbatch reads its directives line by
// line, so no path may hold a line break (or any other control character).
void require_one_line(const std::string& what, const fs::path& p) {
  for (char ch : p.string())
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      throw Error(fmt::format("{} '{}' holds a control character, which a Slurm script cannot carry; "
                              "choose a path without one.", what, printable(p.string())));
}

std::string run_line(const CampaignOptions& o, const CampaignLayout& layout, const CampaignJob& job,
                     const std::string& engine, const fs::path& state, const std::string& exe) {
  const JobPaths p = layout.job(job.name, engine);
  std::string ranks;
  const int engine_ranks = engine_capabilities(engine).ranks_for(o.ranks);
  if (engine_ranks > 1) ranks = fmt::format(" --ranks {}", engine_ranks);
  return fmt::format(
      "{exe} run {case} --engine {e} --state {state} -o {traj} --work-dir {work} --threads {t}{ranks} "
      "> {log} 2>&1 && {exe} extract {traj} -o {obs} >> {log} 2>&1\n",
      fmt::arg("exe", exe), fmt::arg("case", q(layout.job_case(job.name))), fmt::arg("e", shell_quote(engine)),
      fmt::arg("state", q(state)), fmt::arg("traj", q(p.trajectory)), fmt::arg("work", q(p.work)),
      fmt::arg("t", o.threads), fmt::arg("ranks", ranks), fmt::arg("log", q(p.log)),
      fmt::arg("obs", q(p.observables)));
}

// An array job running line $SLURM_ARRAY_TASK_ID of `list`. Its log folder
// is given on the sbatch command line (submit.sh), where it can be quoted.
std::string array_script(const CampaignOptions& o, const fs::path& dir, const char* name, const char* list,
                         std::size_t count, int cpus) {
  return fmt::format(
      "#!/bin/bash\n#SBATCH --job-name=dembench-{name}\n#SBATCH --array=1-{n}\n"
      "#SBATCH --cpus-per-task={cpus}\n#SBATCH --time={hours}:00:00\n"
      "set -euo pipefail\n"
      "line=$(sed -n \"${{SLURM_ARRAY_TASK_ID}}p\" {list})\nbash -c \"$line\"\n",
      fmt::arg("name", name), fmt::arg("n", count), fmt::arg("cpus", cpus),
      fmt::arg("hours", std::max(1, o.timeout_seconds / 3600)), fmt::arg("list", q(dir / list)));
}

void write_scripts(const CampaignOptions& o, const CampaignLayout& layout, const fs::path& dir,
                   const std::string& exe, std::size_t n_states, std::size_t n_runs) {
  write_text_file_atomically(dir / "states.sbatch", array_script(o, dir, "states", "states.txt", n_states, o.threads));
  write_text_file_atomically(dir / "runs.sbatch",
                             array_script(o, dir, "runs", "runs.txt", n_runs, std::max(o.threads, o.ranks)));
  std::string engines;
  for (const auto& e : o.engines) engines += (engines.empty() ? "" : ",") + e;
  write_text_file_atomically(dir / "report.sbatch",
                             fmt::format("#!/bin/bash\n#SBATCH --job-name=dembench-report\n"
                                         "{} campaign {} --engines {} -o {} --no-run\n",
                                         exe, q(layout.root / "campaign.toml"), shell_quote(engines),
                                         q(layout.root)));
  const auto output = [&](const std::string& file) { return shell_quote("--output=" + (dir / file).string()); };
  write_text_file_atomically(
      dir / "submit.sh",
      fmt::format("#!/bin/bash\n# Submits the three stages with dependencies.\nset -euo pipefail\ncd {}\n"
                  "s=$(sbatch --parsable {} states.sbatch)\n"
                  "r=$(sbatch --parsable {} --dependency=afterok:$s runs.sbatch)\n"
                  "sbatch {} --dependency=afterany:$r report.sbatch\n",
                  q(dir), output("states-%a.out"), output("runs-%a.out"), output("report.out")));
  fs::permissions(dir / "submit.sh", fs::perms::owner_exec, fs::perm_options::add);
}

}  // namespace

fs::path emit_slurm(const CampaignOptions& o) {
  const Campaign camp = load_campaign(o.file);
  const CampaignLayout layout{fs::absolute(o.out)};
  require_one_line("The output folder", layout.root);
  require_one_line("The dembench executable", fs::absolute(o.executable));
  const std::string exe = q(fs::absolute(o.executable));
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
      state_lines += fmt::format("{} prepare {} -o {}\n", exe, q(dir / "case.toml"), q(dir / "state.h5"));
    }
    for (const auto& engine : o.engines)
      if (job.runs_on(engine)) {
        // The line's first act is to redirect into the job's folder.
        fs::create_directories(layout.job(job.name, engine).dir);
        run_lines += run_line(o, layout, job, engine, layout.state_dir(key) / "state.h5", exe);
      }
  }
  const fs::path dir = layout.root / "slurm";
  write_text_file_atomically(dir / "states.txt", state_lines);
  write_text_file_atomically(dir / "runs.txt", run_lines);
  const auto count_lines = [](const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); };
  write_scripts(o, layout, dir, exe, count_lines(state_lines), count_lines(run_lines));
  return dir / "submit.sh";
}

}  // namespace dembench::cli
