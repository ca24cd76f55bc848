#include <gtest/gtest.h>

#include "report_test_support.hpp"

using namespace report_test;

namespace {

// DIR/<job>/alpha/obs.json for one engine at each of the given rigidities.
fs::path make_kappa_dir(const std::string& name, const std::vector<dv::testing::PaperLaw>& laws) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::uint64_t seed = 70;
  for (const auto& law : laws)
    for (const auto& o : dv::testing::paper_like_campaign("alpha", law, false, seed++))
      dv::write_observables(dir / o.run.case_name / "alpha" / "obs.json", o);
  return dir;
}

const dv::testing::PaperLaw kSoft{0.3, 1.0, 1840.0, 290.0};
const dv::testing::PaperLaw kStiff{0.6, 1.4, 8540.0, 29.0};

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
  EXPECT_EQ(dv::find_observables(dir).size(), 216U);
  const dv::ReportOptions opt = options_for(dir, false);
  const auto r = dv::write_report(opt);
  EXPECT_EQ(r.runs, 216U);
  EXPECT_EQ(r.excluded, 0U);
  EXPECT_TRUE(r.claims_failed());  // the shear-rate disagreement
  const std::string html = slurp(r.html);
  EXPECT_NE(html.find("<th>alpha vs beta</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>shear_rate</td><td class=fail"), std::string::npos);
  EXPECT_NE(html.find("<td>pressure</td><td class=pass"), std::string::npos);
  EXPECT_NE(html.find("particle_steps_per_s"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.markdown));
  EXPECT_NE(r.markdown_text.find("| fail |"), std::string::npos);
}

// The three verdicts, their intervals and reasons, and the excluded runs
// with their reasons, on the page and in the summary.
TEST(Report, ShowsIntervalsInconclusiveReasonsAndExcludedRuns) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" /
                       ("report_excluded_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  dv::testing::PaperLaw law;
  law.levels = 3;  // the breakpoint cannot be located: inconclusive
  auto runs = dv::testing::paper_like_campaign("alpha", law, false, 81);
  runs[4].values[dv::obs::segregation_velocity_dimless].value *= 40.0;
  dv::testing::mark_unhealthy(runs[4], "The top wall pressure 55 Pa is 29 % below the set 78 Pa.");
  for (const auto& o : runs) dv::write_observables(dir / o.run.case_name / "alpha" / "obs.json", o);
  const auto r = dv::write_report(options_for(dir, false));
  EXPECT_EQ(r.excluded, 1U);
  EXPECT_GT(r.inconclusive, 0U);
  const std::string html = slurp(r.html);
  EXPECT_NE(html.find("<h2 id=excluded-runs>Excluded runs</h2>"), std::string::npos);
  const std::string excluded = html.substr(html.find("id=excluded-runs"));
  EXPECT_NE(excluded.find(">" + runs[4].run.case_name + "</td><td>The top wall pressure 55 Pa"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=inconclusive>inconclusive</td>"), std::string::npos);
  EXPECT_NE(html.find("4 needed on each side"), std::string::npos);
  EXPECT_NE(html.find("<th>95 % interval</th>"), std::string::npos);
  EXPECT_NE(html.find("fixed before any run and are never tuned to results"), std::string::npos);
  EXPECT_NE(html.find("td.inconclusive{"), std::string::npos);
  EXPECT_NE(r.markdown_text.find("## Excluded runs"), std::string::npos);
  EXPECT_NE(r.markdown_text.find("| alpha | " + runs[4].run.case_name + " | The top wall"),
            std::string::npos);
  EXPECT_NE(r.markdown_text.find("| inconclusive |"), std::string::npos);
}

TEST(Report, EmptyFolderIsASuiteError) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" / ("empty_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const dv::ReportOptions opt = options_for(dir, true);
  EXPECT_THROW(dv::write_report(opt), dembench::Error);
}

TEST(Report, EmbedsEveryFigure) {
  if (!matplotlib_available()) GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path dir = make_campaign_dir("report_plot", false);
  const dv::ReportOptions opt = options_for(dir, true);
  const auto r = dv::write_report(opt);
  EXPECT_FALSE(r.claims_failed()) << r.markdown_text;
  EXPECT_EQ(r.figures.size(), dv::report_figures().size());
  const std::string html = slurp(r.html);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), dv::report_figures().size());
  for (const auto& name : dv::report_figures())
    EXPECT_NE(html.find("id=\"" + name + "\""), std::string::npos) << name;
}

// The report renders in a real browser: headless Chromium loads the page;
// the page's self-check records in the DOM where the claims matrix starts,
// every image's decoded width and each figure's inked fraction; every image
// (the figures and one run's pictures) must load, the matrix must be on the
// first screen, and a screenshot of that screen must show its colours.
TEST(Report, RendersInHeadlessChromium) {
  const auto chromium = dembench::find_executable("chromium");
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (Debian package chromium)";
  if (!matplotlib_available()) GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path dir = make_campaign_dir("report_render", false);
  add_trajectory_run(dir, "with-trajectory");
  const dv::ReportOptions opt = options_for(dir, true);
  const auto r = dv::write_report(opt);
  ASSERT_EQ(r.pictures, 3U);
  const std::vector<std::string> flags{"--headless",        "--no-sandbox",
                                       "--disable-gpu",     "--disable-background-networking",
                                       "--no-first-run",    "--hide-scrollbars",
                                       "--virtual-time-budget=10000",
                                       "--user-data-dir=" + (dir / "chromium-profile").string()};
  const std::string url = "file://" + fs::absolute(r.html).string();

  dembench::ProcessSpec dom;
  dom.argv = {chromium.string()};
  dom.argv.insert(dom.argv.end(), flags.begin(), flags.end());
  dom.argv.push_back("--window-size=1400,900");
  dom.argv.push_back("--dump-dom");
  dom.argv.push_back(url);
  dom.work_dir = dir;
  dom.log = dir / "dom.log";
  dom.timeout = std::chrono::seconds(120);
  const auto dr = dembench::run_process(dom);
  ASSERT_EQ(dr.exit_code, 0) << dembench::tail_lines(dom.log, 20);
  const std::string html = slurp(dom.log);
  ASSERT_NE(html.find("data-figures-checked=\"yes\""), std::string::npos)
      << "the page's self-check did not run";
  // The matrix is on the first screen (900 px high), its top well inside it.
  const auto top = html.find("data-matrix-top=\"");
  ASSERT_NE(top, std::string::npos) << "no claims matrix on the page";
  EXPECT_LT(std::stoi(html.substr(top + 17)), 300);
  // Every image decoded: the figures and the run's three pictures.
  const auto images = img_tags(html);
  EXPECT_EQ(images.size(), dv::report_figures().size() + 3);
  const auto n = html.find("data-images=\""), loaded = html.find("data-images-loaded=\"");
  ASSERT_NE(n, std::string::npos);
  ASSERT_NE(loaded, std::string::npos);
  EXPECT_EQ(std::stoul(html.substr(n + 13)), images.size());
  EXPECT_EQ(std::stoul(html.substr(loaded + 20)), images.size());
  for (const auto& tag : images) {
    const auto w = tag.find("data-width=\"");
    ASSERT_NE(w, std::string::npos) << tag.substr(0, 80);
    EXPECT_GT(std::stoi(tag.substr(w + 12)), 100) << tag.substr(0, 80) << " did not decode";
  }
  for (const auto& name : dv::report_figures()) {
    const auto at = html.find("id=\"" + name + "\"");
    ASSERT_NE(at, std::string::npos) << name;
    const auto tag_end = html.find('>', html.find("<img", at));
    const std::string tag = html.substr(at, tag_end - at);
    const auto k = tag.find("data-inked=\"");
    ASSERT_NE(k, std::string::npos) << name;
    const double inked = std::stod(tag.substr(k + 12));
    EXPECT_GT(inked, 0.02) << name << " is blank";
    EXPECT_LT(inked, 0.9) << name << " is a solid block";
  }

  // The first screen as a reader sees it: not blank, and the matrix's
  // verdict colours on it.
  dembench::ProcessSpec shot = dom;
  shot.argv = {chromium.string()};
  shot.argv.insert(shot.argv.end(), flags.begin(), flags.end());
  shot.argv.push_back("--window-size=1400,900");
  shot.argv.push_back("--screenshot=" + (dir / "screenshot.png").string());
  shot.argv.push_back(url);
  shot.log = dir / "screenshot.log";
  ASSERT_EQ(dembench::run_process(shot).exit_code, 0) << dembench::tail_lines(shot.log, 20);
  ASSERT_TRUE(fs::exists(dir / "screenshot.png"));
  const auto verdict = dembench::capture_output(
      {dembench::plot_python().string(),
       (fs::path(DEMBENCH_SOURCE_DIR) / "validation" / "tests" / "check_screenshot.py").string(),
       (dir / "screenshot.png").string(), "--verdict-colours"});
  ASSERT_TRUE(verdict.has_value());
  EXPECT_NE(verdict->find("not-blank"), std::string::npos) << *verdict;
  EXPECT_NE(verdict->find("verdict-colours"), std::string::npos) << *verdict;
  EXPECT_EQ(verdict->find("Traceback"), std::string::npos) << *verdict;
}

// Two rigidities: the section, one row per κ with the group's own I_c and β,
// in the HTML and in the Markdown summary; the per-κ verdicts stay out of
// the totals.
TEST(Report, ShowsRigiditySeriesForSeveralKappas) {
  const fs::path dir = make_kappa_dir("report_kappa", {kStiff, kSoft});
  const dv::ReportOptions opt = options_for(dir, false);
  const auto r = dv::write_report(opt);
  EXPECT_EQ(r.runs, 216U);
  const std::string html = slurp(r.html);
  ASSERT_EQ(count(html, "<h2 id=rigidity-series>Rigidity series</h2>"), 1U);
  const std::string section = html.substr(html.find("id=rigidity-series"));
  EXPECT_NE(section.find("<tr><td>1840</td><td>290</td><td>108</td>"), std::string::npos);
  EXPECT_NE(section.find("<tr><td>8540</td><td>29</td><td>108</td>"), std::string::npos);
  EXPECT_NE(section.find("<th>I_c (z breakpoint)</th>"), std::string::npos);
  EXPECT_NE(section.find("<th>β (Eq. 9)</th>"), std::string::npos);
  EXPECT_EQ(html.find("id=\"rigidity\""), std::string::npos);  // no figures requested
  EXPECT_NE(r.markdown_text.find("## Rigidity series"), std::string::npos);
  EXPECT_NE(r.markdown_text.find("| 1840 | 290 | 108 |"), std::string::npos);
  EXPECT_NE(r.markdown_text.find("| 8540 | 29 | 108 |"), std::string::npos);
  // Totals count each claim once per engine: one engine, as many rows as the
  // check table (the rows before the rigidity section).
  const std::string checks_md = r.markdown_text.substr(0, r.markdown_text.find("## Rigidity series"));
  EXPECT_EQ(count(checks_md, "\n| alpha |"), r.passed + r.failed + r.inconclusive);
}

TEST(Report, OneKappaHasNoRigiditySection) {
  const fs::path dir = make_kappa_dir("report_one_kappa", {kSoft});
  const dv::ReportOptions opt = options_for(dir, false);
  const auto r = dv::write_report(opt);
  const std::string html = slurp(r.html);
  EXPECT_EQ(html.find("Rigidity series"), std::string::npos);
  EXPECT_EQ(r.markdown_text.find("Rigidity series"), std::string::npos);
  EXPECT_NE(html.find("<td>1840</td>"), std::string::npos);  // κ still in the runs table
}

TEST(Report, EmbedsTheRigidityFigure) {
  if (!matplotlib_available()) GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path dir = make_kappa_dir("report_kappa_plot", {kStiff, kSoft});
  const dv::ReportOptions opt = options_for(dir, true);
  const auto r = dv::write_report(opt);
  EXPECT_EQ(r.figures.size(), dv::report_figures().size() + 1);
  const std::string html = slurp(r.html);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), dv::report_figures().size() + 1);
  const auto section = html.find("id=rigidity-series");
  const auto figure = html.find("id=\"rigidity\"");
  ASSERT_NE(section, std::string::npos);
  ASSERT_NE(figure, std::string::npos);
  EXPECT_GT(figure, section);  // drawn in its section, after the tables
}

// Issue #17 item 3: `report D -o D/x.obs.json` overwrote one of its inputs.
TEST(Report, AnOutputThatIsOneOfItsInputsIsRefusedAndTheInputKept) {
  const fs::path dir = make_campaign_dir("self_output", false);
  fs::path input;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename() == "beta.obs.json") input = e.path();
  ASSERT_FALSE(input.empty());
  const std::string before = slurp(input);
  auto opt = options_for(dir, false);
  opt.html = input;
  try {
    dv::write_report(opt);
    ADD_FAILURE() << "the report was written over " << input;
  } catch (const dembench::Error& e) {
    EXPECT_NE(std::string(e.what()).find("is also an input"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(input), before);
  opt.html = dir / "page.html";
  opt.markdown = input;
  EXPECT_THROW(dv::write_report(opt), dembench::Error);
  EXPECT_EQ(slurp(input), before);
}
