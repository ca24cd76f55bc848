#pragma once
// What the report's tests share (test_report.cpp, test_report_matrix.cpp):
// campaign folders of synthetic observables, a run with a real trajectory,
// quick criteria and small readers of the written page.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/report.hpp"
#include "synthetic.hpp"
#include "synthetic_campaign.hpp"

namespace report_test {

namespace dv = dembench::validation;
namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

// DIR/<job>/<engine>/obs.json for two engines, one of them off on shear rate.
inline fs::path make_campaign_dir(const std::string& name, bool shifted) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto a = dv::testing::paper_like_campaign("alpha", 1.0, false, 21);
  auto b = dv::testing::paper_like_campaign("beta", 1.0, false, 22);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (shifted) b[i].values[dv::obs::shear_rate].value *= 1.3;
    dv::write_observables(dir / a[i].run.case_name / "alpha" / "obs.json", a[i]);
    dv::write_observables(dir / b[i].run.case_name / ("beta.obs.json"), b[i]);
  }
  std::ofstream(dir / "bench.json")
      << R"({"machine": "test", "results": [{"engine": "alpha", "n": 1000, "particle_steps_per_s": 1.5e6}]})";
  return dir;
}

// One synthetic shear run with its trajectory beside its observables, as
// the campaign lays them out (DIR/<job>/<engine>/{traj.h5,obs.json}).
inline void add_trajectory_run(const fs::path& dir, const std::string& job) {
  dv::testing::SyntheticShear s;
  s.frames = 80;
  s.t0 = 0.1;  // the pre-shear ends at the first frame
  const fs::path traj = dir / job / "synthetic" / "traj.h5";
  fs::create_directories(traj.parent_path());
  const dembench::Trajectory t = dv::testing::make_shear_trajectory(s);
  dembench::write_trajectory(traj, t);
  dv::RunInfo info = dv::testing::info_for(s);
  info.case_name = job;
  info.source = traj.string();
  info.top_velocity = s.shear_rate * s.bed_height_d * s.d;
  dv::write_observables(traj.parent_path() / "obs.json", dv::extract(t, info, {}));
}

// The images of a page: every <img ...> tag.
inline std::vector<std::string> img_tags(const std::string& html) {
  std::vector<std::string> out;
  for (auto at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1))
    out.push_back(html.substr(at, html.find('>', at) - at));
  return out;
}

// The project's criteria with fewer bootstrap resamples (quick in Debug).
inline fs::path quick_criteria(const fs::path& dir) {
  std::ifstream in(fs::path(DEMBENCH_SOURCE_DIR) / "validation" / "criteria.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  for (const char* from : {"bootstrap = 1000", "bootstrap = 200"}) {
    const auto at = text.find(from);
    if (at != std::string::npos) text.replace(at, std::string(from).size(), "bootstrap = 40");
  }
  for (auto at = text.find("bootstrap = 200"); at != std::string::npos; at = text.find("bootstrap = 200"))
    text.replace(at, 15, "bootstrap = 40");
  const fs::path out = dir.parent_path() / (dir.filename().string() + "-criteria.toml");
  std::ofstream(out) << text;
  return out;
}

// The options every test starts from: the campaign folder and its criteria.
inline dv::ReportOptions options_for(const fs::path& dir, bool figures) {
  dv::ReportOptions opt;
  opt.dir = dir;
  opt.criteria = quick_criteria(dir);
  opt.figures = figures;
  return opt;
}

inline bool matplotlib_available() {
  const auto py = dembench::plot_python();
  if (py.empty()) return false;
  const auto out = dembench::capture_output({py.string(), "-c", "import matplotlib; print('mpl-ok')"});
  return out && out->find("mpl-ok") != std::string::npos;
}

}  // namespace report_test
