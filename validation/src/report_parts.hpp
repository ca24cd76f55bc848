#pragma once
// The report's parts, one idea per file, put together by write_report
// (report.cpp): report_series.cpp (the numbers handed to the plotting
// script), report_figures.cpp (drawing and embedding the figures),
// report_tables.cpp (the check, agreement, run and bench tables),
// report_rigidity.cpp (the rigidity-series tables). Private to validation.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dembench/validation/checks.hpp"
#include "dembench/validation/report.hpp"
#include "dembench/validation/rigidity.hpp"

namespace dembench::validation::report_detail {

// JSON has no NaN: numbers that could not be measured go out as null.
nlohmann::json num(double v);
std::string read_file(const std::filesystem::path& p);  // report.cpp

// report_series.cpp: every run's dimensionless observables and every fit,
// per engine, plus the rigidity groups when present; "figures" lists the
// figures to draw.
nlohmann::json series_json(const std::vector<Observables>& runs, const SuiteResult& suite,
                           const RigidityAnalysis& rigidity);

// report_figures.cpp: runs the plotting script in work and returns each
// figure of series["figures"] as base64 PNG, by name.
std::map<std::string, std::string> render_figures(const ReportOptions& opt,
                                                  const nlohmann::json& series,
                                                  const std::filesystem::path& work);
const std::string& figure_caption(const std::string& name);
// One figure as an HTML block (the page's self-check finds it by .fig img).
std::string figure_html(const std::string& name, const std::string& base64_png);

// report_tables.cpp
std::string fmt_value(double v, double u);  // "v ± u", "—" when not finite
const char* status_class(CheckStatus s);
std::string md_cell(const std::string& s);
std::string interval_text(const CheckResult& c);  // "[lo, hi]", "—" when none
std::string accepted_text(const CheckResult& c);
std::string check_rows(const std::vector<const CheckResult*>& checks, bool show_engine);
std::string checks_markdown(const SuiteResult& suite);
// The runs left out of every claim (engine, case, reasons); a note when none.
std::string excluded_html(const SuiteResult& suite);
std::string excluded_markdown(const SuiteResult& suite);
std::string agreement_section(const SuiteResult& suite, const Criteria& criteria);
std::string runs_table(const std::vector<Observables>& runs);
std::string bench_table(const std::filesystem::path& file);

// report_rigidity.cpp: empty strings when !rigidity.present(); the HTML
// embeds the "rigidity" figure when figures holds it.
std::string rigidity_html(const RigidityAnalysis& rigidity,
                          const std::map<std::string, std::string>& figures);
std::string rigidity_markdown(const RigidityAnalysis& rigidity);

}  // namespace dembench::validation::report_detail
