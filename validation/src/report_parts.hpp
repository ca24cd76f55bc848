#pragma once
// The report's parts, one idea per file, put together by write_report
// (report.cpp): report_matrix.cpp (the claims × engines matrix, the first
// screen), report_agreement.cpp (the cross-engine agreement matrix),
// report_summary.cpp (summary.md and summary.json), report_series.cpp (the
// numbers handed to the plotting script), report_runs.cpp (the per-run
// pictures' numbers, from the trajectories), report_figures.cpp (drawing and
// embedding the figures), report_details.cpp (the collapsed per-engine
// details), report_tables.cpp (the check, run and bench tables),
// report_rigidity.cpp (the rigidity-series tables). Private to validation.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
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

// report_runs.cpp: one entry per run, in the order of the runs.
struct RunPicture {
  std::size_t run = 0;               // index into the runs
  std::string name;                  // stem of its PNGs: NAME-side, NAME-heights, NAME-profile
  std::filesystem::path trajectory;  // the file read; empty when none was found
  std::string missing;               // why the run has no pictures; empty when it has
  nlohmann::json data;               // what plot_report_runs.py draws
};
inline constexpr const char* kRunPictureKinds[] = {"side", "heights", "profile"};
// Finds each run's trajectory (its recorded source, else X.h5 beside
// X.obs.json, else traj.h5 beside the observables); reads nothing.
std::vector<RunPicture> locate_trajectories(const std::vector<Observables>& runs,
                                            const std::vector<std::filesystem::path>& obs_files);
// Reads a bounded number of frames of each located trajectory into `data`;
// an unreadable one sets `missing` instead.
void read_run_pictures(const std::vector<Observables>& runs, std::vector<RunPicture>& pictures);
// Adds the pictures that have data to series["run_pictures"] (report_series.cpp).
void add_run_pictures(nlohmann::json& series, const std::vector<RunPicture>& pictures);

// report_figures.cpp: runs the plotting script in work and returns each
// figure of series["figures"] as base64 PNG, by name, and each picture of
// series["run_pictures"] (as NAME-KIND) that the script drew.
std::map<std::string, std::string> render_figures(const ReportOptions& opt,
                                                  const nlohmann::json& series,
                                                  const std::filesystem::path& work);
const std::string& figure_caption(const std::string& name);
// One figure as an HTML block (the page's self-check finds it by .fig img).
std::string figure_html(const std::string& name, const std::string& base64_png);

// report_matrix.cpp: the claims × engines matrix. A claim is a criterion
// id; a claim judged at several scopes (each I of the paper) takes the
// combined verdict and shows the first scope with that verdict.
struct MatrixCell {
  bool present = false;                   // the engine has a check of this id
  CheckStatus status = CheckStatus::inconclusive;
  const CheckResult* shown = nullptr;     // whose value and interval the cell shows
  std::vector<const CheckResult*> scopes; // every check of this id and engine
};
struct ClaimRow {
  std::string id, title, reproduces;
  std::string accepted;                   // the accepted range, "—" when none
  std::vector<MatrixCell> cells;          // one per ClaimMatrix::engines
};
struct ClaimMatrix {
  std::vector<std::string> engines;
  std::vector<ClaimRow> rows;             // in the order the checks run
};
ClaimMatrix claim_matrix(const SuiteResult& suite);
std::string matrix_cell_text(const MatrixCell& cell);  // "pass: 0.98 [0.91, 1.05]"
std::string matrix_html(const ClaimMatrix& m);         // table#claims-matrix
std::string matrix_markdown(const ClaimMatrix& m);
nlohmann::json matrix_json(const ClaimMatrix& m);

// report_agreement.cpp: observables × engine pairs.
struct AgreementCell {
  const CheckResult* check = nullptr;     // the pair check (verdict, criterion, detail)
  std::size_t agreeing = 0, shared = 0;   // cases
};
struct AgreementMatrix {
  std::vector<std::string> observables, pairs;  // pairs as "a vs b"
  std::map<std::pair<std::string, std::string>, AgreementCell> cells;  // by (observable, pair)
};
AgreementMatrix agreement_matrix(const SuiteResult& suite);
std::string agreement_section(const SuiteResult& suite, const Criteria& criteria);
std::string agreement_markdown(const SuiteResult& suite);
nlohmann::json agreement_json(const SuiteResult& suite);

// report_summary.cpp: summary.md (the matrices as text) and summary.json.
struct SummaryInput {
  const ReportOutcome& outcome;
  const SuiteResult& suite;
  const std::filesystem::path& dir;
  const std::string& generated_utc;
};
std::string summary_markdown(const SummaryInput& in);
nlohmann::json summary_json(const SummaryInput& in);

// report_details.cpp: per engine, a <details> with its check table and its
// runs' pictures (or why a run has none: figures_note when figures were not
// drawn, else the picture's `missing`).
std::string engine_details_html(const SuiteResult& suite, const std::vector<Observables>& runs,
                                const std::vector<RunPicture>& pictures,
                                const std::map<std::string, std::string>& figures,
                                const std::string& figures_note);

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
std::string runs_table(const std::vector<Observables>& runs);
std::string bench_table(const std::filesystem::path& file);

// report_rigidity.cpp: empty strings when !rigidity.present(); the HTML
// embeds the "rigidity" figure when figures holds it.
std::string rigidity_html(const RigidityAnalysis& rigidity,
                          const std::map<std::string, std::string>& figures);
std::string rigidity_markdown(const RigidityAnalysis& rigidity);

}  // namespace dembench::validation::report_detail
