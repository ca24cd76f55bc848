// Issue #18: the report answers first. The claims × engines matrix on the
// page and in the summary files, and each run's pictures.
#include <gtest/gtest.h>

#include "report_test_support.hpp"

using namespace report_test;

// Issue #18: the first screen is a claims × engines matrix, and the same
// verdicts are in the summary files. Three engines with known answers for
// Eq. 9: "good" obeys it with β = 1 (pass), "wrong" with β = 3 (fail: the
// accepted range is 1 ± 0.5), "sparse" has two runs where three are needed
// (inconclusive).
TEST(Report, MatrixAndSummaryHoldTheKnownVerdicts) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" /
                       ("report_matrix_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  dv::testing::PaperLaw sparse;
  sparse.densities = {2.0};
  sparse.pressures = {78.0};
  sparse.levels = 2;
  std::vector<std::vector<dv::Observables>> sets{
      dv::testing::paper_like_campaign("good", 1.0, false, 41),
      dv::testing::paper_like_campaign("wrong", 3.0, false, 42),
      dv::testing::paper_like_campaign("sparse", sparse, false, 43)};
  for (const auto& set : sets)
    for (const auto& o : set) dv::write_observables(dir / o.run.case_name / o.run.engine / "obs.json", o);
  const auto r = dv::write_report(options_for(dir, false));

  ASSERT_EQ(r.summary_json, dir / "report.summary.json");
  ASSERT_EQ(r.summary_markdown, dir / "report.summary.md");
  const auto j = nlohmann::json::parse(slurp(r.summary_json));
  EXPECT_EQ(j.at("schema"), "dembench-report-summary");
  EXPECT_EQ(j.at("engines"), (std::vector<std::string>{"good", "sparse", "wrong"}));
  const nlohmann::json* beta = nullptr;
  const nlohmann::json* linear = nullptr;
  for (const auto& c : j.at("claims")) {
    if (c.at("id") == "beta") beta = &c;
    if (c.at("id") == "density_linear") linear = &c;
  }
  ASSERT_NE(beta, nullptr);
  EXPECT_EQ(beta->at("reproduces"), "Eq. 9, Fig. 5b");
  EXPECT_EQ(beta->at("accepted"), "[0.5, 1.5]");
  const auto& cells = beta->at("cells");
  EXPECT_EQ(cells.at("good").at("status"), "pass");
  EXPECT_EQ(cells.at("wrong").at("status"), "fail");
  EXPECT_EQ(cells.at("sparse").at("status"), "inconclusive");
  EXPECT_NEAR(cells.at("good").at("value").get<double>(), 1.0, 0.1);
  EXPECT_NEAR(cells.at("wrong").at("value").get<double>(), 3.0, 0.3);
  const auto ci = cells.at("good").at("ci95");
  EXPECT_LT(ci.at(0).get<double>(), cells.at("good").at("value").get<double>());
  EXPECT_GT(ci.at(1).get<double>(), cells.at("good").at("value").get<double>());
  EXPECT_NE(cells.at("sparse").at("detail").get<std::string>().find("3 needed"), std::string::npos);
  // A claim checked at each I of the paper is one row: its scopes combined.
  ASSERT_NE(linear, nullptr);
  EXPECT_EQ(linear->at("cells").at("good").at("scopes").size(), 4U);
  EXPECT_EQ(linear->at("cells").at("good").at("status"), "pass");
  EXPECT_EQ(linear->at("cells").at("good").at("scopes_passed"), 4);
  EXPECT_EQ(j.at("totals").at("failed").get<std::size_t>(), r.failed);
  EXPECT_EQ(j.at("agreement").at("pairs").size(), 3U);

  const std::string md = slurp(r.summary_markdown);
  EXPECT_NE(md.find("| claim | reproduces | accepted | good | sparse | wrong |"), std::string::npos);
  EXPECT_NE(md.find("| Eq. 9 holds with β ≈ 1 | Eq. 9, Fig. 5b | [0.5, 1.5] | pass: "), std::string::npos) << md;
  const auto row = md.find("| Eq. 9 holds with β ≈ 1 |");
  const std::string beta_row = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(beta_row.find("| inconclusive: — |"), std::string::npos) << beta_row;
  EXPECT_NE(beta_row.find("| fail: "), std::string::npos) << beta_row;
  EXPECT_NE(md.find("## Cross-engine agreement"), std::string::npos);
  EXPECT_NE(r.markdown_text.find("| claim | reproduces | accepted | good | sparse | wrong |"),
            std::string::npos);

  // The page: the matrix first, with its verdict colours and the criterion
  // on hover; then the agreement, the figures and the collapsed details.
  const std::string html = slurp(r.html);
  const auto matrix = html.find("<table id=claims-matrix");
  ASSERT_NE(matrix, std::string::npos);
  EXPECT_EQ(html.find("<table", 0), matrix) << "the matrix is the page's first table";
  EXPECT_LT(matrix, html.find("id=agreement-matrix"));
  EXPECT_LT(html.find("id=agreement-matrix"), html.find("<h2 id=figures>"));
  EXPECT_LT(html.find("<h2 id=figures>"), html.find("<details class=engine"));
  EXPECT_EQ(html.find("<details class=engine id=\"engine-good\" open"), std::string::npos);
  const std::string beta_html = html.substr(html.find("<tr id=\"claim-beta\">"));
  EXPECT_NE(beta_html.find("<td class=pass data-engine=\"good\" title=\"criterion: 95 % interval of β"),
            std::string::npos);
  EXPECT_NE(beta_html.find("<td class=fail data-engine=\"wrong\""), std::string::npos);
  EXPECT_NE(beta_html.find("<td class=inconclusive data-engine=\"sparse\""), std::string::npos);
}

// Issue #18: each run's pictures come from its trajectory; a run whose
// trajectory is missing or unreadable is named with the reason instead.
TEST(Report, DrawsEachRunsPicturesAndNamesThoseWithoutATrajectory) {
  if (!matplotlib_available()) GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" /
                       ("report_pictures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  add_trajectory_run(dir, "with-trajectory");
  add_trajectory_run(dir, "moved-away");
  fs::rename(dir / "moved-away" / "synthetic" / "traj.h5", dir / "moved-away" / "synthetic" / "elsewhere.h5");
  add_trajectory_run(dir, "corrupt");
  std::ofstream(dir / "corrupt" / "synthetic" / "traj.h5", std::ios::trunc) << "not HDF5";
  const auto r = dv::write_report(options_for(dir, true));
  EXPECT_EQ(r.pictures, 3U);
  const std::string html = slurp(r.html);
  EXPECT_EQ(count(html, "<img class=pic"), 3U);
  for (const char* kind : {"side", "heights", "profile"}) {
    const std::string key = std::string("alt=\"run-2-") + kind + "\"";  // sorted: corrupt, moved-away, with-trajectory
    const auto at = html.find(key);
    ASSERT_NE(at, std::string::npos) << kind;
    const auto src = html.find("base64,", at) + 7;
    const std::size_t bytes = (html.find('"', src) - src) * 3 / 4;
    EXPECT_GT(bytes, 2000U) << kind;
    EXPECT_LT(bytes, 60000U) << kind << " is not a small PNG";
  }
  EXPECT_NE(html.find("No pictures for 2 run(s)"), std::string::npos);
  EXPECT_NE(html.find("moved-away: no trajectory found (looked for "), std::string::npos);
  EXPECT_NE(html.find("could not be read for pictures"), std::string::npos);
}

// Issue #18: the summary files are outputs like the others, checked first.
TEST(Report, ASummaryThatIsAnInputIsRefusedAndTheInputKept) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "validation_test_tmp" /
                       ("report_summary_input_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const auto& o : dv::testing::paper_like_campaign("alpha", 1.0, false, 51))
    dv::write_observables(dir / o.run.case_name / "alpha" / "obs.json", o);
  const fs::path input = dir / "case0" / "alpha" / "obs.json";
  const std::string before = slurp(input);
  auto opt = options_for(dir, false);
  opt.summary_json = input;
  EXPECT_THROW(dv::write_report(opt), dembench::Error);
  EXPECT_EQ(slurp(input), before);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  opt.summary_json = dir / "report.md";  // the check table's default
  EXPECT_THROW(dv::write_report(opt), dembench::Error);
}
