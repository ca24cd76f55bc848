// The sweep plots are drawn by a Python script: matplotlib is the one
// plotting library every target machine has (Debian python3-matplotlib).
#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"
#include "dembench/verification/suite.hpp"

namespace fs = std::filesystem;

namespace dembench::verification {

std::vector<fs::path> make_plots(const fs::path& results_json, const fs::path& out_dir, const fs::path& project_root) {
  const fs::path script = project_root / "adapters/verification/plot_verification.py";
  // Debian's interpreter first: python3-matplotlib installs into it, while a
  // python3 earlier on PATH (pyenv, venv) may lack matplotlib.
  const fs::path python = fs::exists("/usr/bin/python3") ? fs::path("/usr/bin/python3") : find_executable("python3");
  if (python.empty()) throw Error("python3 not found: install the Debian packages python3 and python3-matplotlib to draw the verification plots.");
  ProcessSpec spec;
  spec.argv = {python.string(), script.string(), results_json.string(), out_dir.string()};
  spec.work_dir = out_dir;
  spec.log = out_dir / "plot.log";
  spec.timeout = std::chrono::seconds(120);
  spec.env["MPLBACKEND"] = "Agg";
  fs::create_directories(out_dir);
  fs::remove(spec.log);
  const auto r = run_process(spec);
  if (r.timed_out || r.signalled || r.exit_code != 0)
    throw Error(fmt::format("The verification plots could not be drawn ({} failed); see {}:\n{}", script.string(),
                            spec.log.string(), tail_lines(spec.log, 10)));
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(out_dir))
    if (entry.path().extension() == ".png") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace dembench::verification
