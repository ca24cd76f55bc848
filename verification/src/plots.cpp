// The sweep plots are drawn by a Python script: matplotlib is the one
// plotting library every target machine has (Debian python3-matplotlib).
// Launching it is common's job (run_plot_script, plotting.hpp), so the report and the
// verification plots find Python and report failures the same way.
#include <algorithm>

#include "dembench/plotting.hpp"
#include "dembench/verification/suite.hpp"

namespace fs = std::filesystem;

namespace dembench::verification {

std::vector<fs::path> make_plots(const fs::path& results_json, const fs::path& out_dir, const fs::path& project_root) {
  PlotScript plot;
  plot.script = project_root / "verification/plot_verification.py";
  plot.args = {results_json.string(), out_dir.string()};
  plot.work_dir = out_dir;
  plot.log = out_dir / "plot.log";
  plot.timeout = std::chrono::seconds(120);
  plot.purpose = "the verification plots";
  run_plot_script(plot);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(out_dir))
    if (entry.path().extension() == ".png") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace dembench::verification
