#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"
#include "dembench/validation/report.hpp"
#include "synthetic.hpp"

namespace dv = dembench::validation;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

// DIR/<job>/<engine>/obs.json for two engines, one of them off on shear rate.
fs::path make_campaign_dir(const std::string& name, bool shifted) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" / name;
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

bool matplotlib_available() {
  const auto py = dv::plot_python();
  if (py.empty()) return false;
  const auto out = dembench::capture_output({py.string(), "-c", "import matplotlib; print('mpl-ok')"});
  return out && out->find("mpl-ok") != std::string::npos;
}

}  // namespace

TEST(Report, Base64MatchesKnownEncodings) {
  EXPECT_EQ(dv::base64_encode(""), "");
  EXPECT_EQ(dv::base64_encode("f"), "Zg==");
  EXPECT_EQ(dv::base64_encode("fo"), "Zm8=");
  EXPECT_EQ(dv::base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(dv::html_escape("<a&\"b\">"), "&lt;a&amp;&quot;b&quot;&gt;");
}

TEST(Report, FindsEveryObservablesFileAndFlagsDisagreement) {
  const fs::path dir = make_campaign_dir("report_noplot", true);
  EXPECT_EQ(dv::find_observables(dir).size(), 144U);
  dv::ReportOptions opt;
  opt.dir = dir;
  opt.figures = false;
  const auto r = dv::write_report(opt);
  EXPECT_EQ(r.runs, 144U);
  EXPECT_TRUE(r.claims_failed());  // the shear-rate disagreement
  const std::string html = slurp(r.html);
  EXPECT_NE(html.find("<th>alpha vs beta</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>shear_rate</td><td class=fail"), std::string::npos);
  EXPECT_NE(html.find("<td>pressure</td><td class=pass"), std::string::npos);
  EXPECT_NE(html.find("particle_steps_per_s"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.markdown));
  EXPECT_NE(r.markdown_text.find("| fail |"), std::string::npos);
}

TEST(Report, EmptyFolderIsASuiteError) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" / "empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  dv::ReportOptions opt;
  opt.dir = dir;
  EXPECT_THROW(dv::write_report(opt), dembench::Error);
}

TEST(Report, EmbedsEveryFigure) {
  if (!matplotlib_available()) GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path dir = make_campaign_dir("report_plot", false);
  dv::ReportOptions opt;
  opt.dir = dir;
  const auto r = dv::write_report(opt);
  EXPECT_FALSE(r.claims_failed()) << r.markdown_text;
  EXPECT_EQ(r.figures.size(), dv::report_figures().size());
  const std::string html = slurp(r.html);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), dv::report_figures().size());
  for (const auto& name : dv::report_figures())
    EXPECT_NE(html.find("id=\"" + name + "\""), std::string::npos) << name;
}
