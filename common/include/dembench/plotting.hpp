#pragma once
// The one way the suite runs a matplotlib script (the report's figures, the
// verification plots): the same interpreter choice, the Agg backend, a log
// and a timeout, and the same full-sentence errors when any of them fails.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace dembench {

// $DEMBENCH_PYTHON, else /usr/bin/python3 (Debian's, with python3-matplotlib), else PATH.
std::filesystem::path plot_python();

struct PlotScript {
  std::filesystem::path script;
  std::vector<std::string> args;        // after the script's path
  std::filesystem::path work_dir;       // created when missing; the script runs here
  std::filesystem::path log;            // default work_dir/plot.log; truncated first
  std::filesystem::path mpl_config_dir; // MPLCONFIGDIR when set (matplotlib's cache)
  std::chrono::seconds timeout{300};
  std::string purpose = "the plots";    // ends "install ... to draw <purpose>."
  std::string alternative;              // optional sentence after that, e.g. a flag to skip
};

// Throws Error when no python3 is found, the script does not exist, or it
// fails or times out (the message then carries the log's last lines).
void run_plot_script(const PlotScript& plot);

}  // namespace dembench
