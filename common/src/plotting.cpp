// Running a matplotlib script: kept apart from the report so that every plot
// the suite draws (report, verification) finds Python the same way.
#include "dembench/plotting.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"

namespace dembench {
namespace fs = std::filesystem;

fs::path plot_python() {
  if (const char* env = std::getenv("DEMBENCH_PYTHON"); env != nullptr && *env != '\0')
    return env;
  // Debian's interpreter first: that is where python3-matplotlib lives, and a
  // python3 earlier on PATH (pyenv, a venv) often lacks it.
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return find_executable("python3");
}

void run_plot_script(const PlotScript& plot) {
  const fs::path python = plot_python();
  if (python.empty())
    throw Error(fmt::format("python3 not found: install the Debian packages python3 and "
                            "python3-matplotlib to draw {}.{}",
                            plot.purpose, plot.alternative.empty() ? "" : " " + plot.alternative));
  if (!fs::exists(plot.script))
    throw Error(fmt::format("The plotting script {} does not exist.", plot.script.string()));
  ProcessSpec spec;
  spec.argv = {python.string(), plot.script.string()};
  spec.argv.insert(spec.argv.end(), plot.args.begin(), plot.args.end());
  spec.work_dir = plot.work_dir;
  spec.log = plot.log.empty() ? plot.work_dir / "plot.log" : plot.log;
  spec.timeout = plot.timeout;
  spec.env["MPLBACKEND"] = "Agg";
  if (!plot.mpl_config_dir.empty()) spec.env["MPLCONFIGDIR"] = plot.mpl_config_dir.string();
  fs::create_directories(plot.work_dir);
  // run_process appends to the log: a previous run's lines would confuse the tail below.
  std::error_code ec;
  fs::remove(spec.log, ec);
  const ProcessResult r = run_process(spec);
  if (r.timed_out || r.signalled || r.exit_code != 0)
    throw Error(fmt::format("The plotting script {} failed to draw {} ({}); see {}. Its last lines:\n{}",
                            plot.script.string(), plot.purpose,
                            r.timed_out   ? fmt::format("timed out after {} s", plot.timeout.count())
                            : r.signalled ? fmt::format("killed by signal {}", r.signal)
                                          : fmt::format("exit {}", r.exit_code),
                            spec.log.string(), tail_lines(spec.log, 15)));
}

}  // namespace dembench
