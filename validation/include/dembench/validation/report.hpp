#pragma once
// `dembench report DIR`: every observables file under DIR, the checks, the
// cross-engine agreement, the paper's figures (matplotlib, via
// validation/plot_report.py), per-run pictures from the runs' trajectories,
// how the checks' numbers move with rigidity κ when the runs hold several
// (rigidity.hpp), and the bench tables, in one self-contained HTML page that
// opens on the claims × engines matrix, plus a Markdown check table and the
// matrix alone as Markdown and JSON (the summary files).
//
// Layout of DIR (searched recursively; anything else is ignored):
//   **/obs.json, **/*.obs.json   one run's observables (dembench extract -o)
//   **/bench.json                per-step cost results (dembench bench), optional
// The suggested campaign layout is DIR/<job>/<engine>/obs.json.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dembench/validation/checks.hpp"
#include "dembench/plotting.hpp"  // plot_python(), long declared here

namespace dembench::validation {

struct ReportOptions {
  std::filesystem::path dir;
  std::filesystem::path html;         // default DIR/report.html
  std::filesystem::path markdown;     // default: html with extension .md
  // The matrices alone. Default: beside the page, html with extension
  // .summary.md / .summary.json (report.summary.md): a campaign folder's
  // summary.md and summary.json are the campaign's job table.
  std::filesystem::path summary_markdown;
  std::filesystem::path summary_json;
  std::filesystem::path criteria;     // default default_criteria_path()
  std::filesystem::path plot_script;  // default default_plot_script()
  bool figures = true;                // false: no Python, a note instead of the figures
  // For the law / implementation decomposition (law_decomposition.hpp): the
  // reference engine and each engine's own contact law, from the registry
  // (the app fills them; empty: no decomposition).
  std::string reference_engine;
  std::map<std::string, std::string> own_laws;
};

struct ReportOutcome {
  std::size_t runs = 0;
  std::size_t excluded = 0;           // runs left out of every claim (unhealthy or not judged)
  std::size_t passed = 0, failed = 0, inconclusive = 0;
  std::vector<std::string> figures;   // names of the figures embedded (not the runs' pictures)
  std::size_t pictures = 0;           // per-run pictures embedded
  std::filesystem::path html, markdown, summary_markdown, summary_json;
  std::string markdown_text;
  // A claim failed; inconclusive checks are not failures.
  [[nodiscard]] bool claims_failed() const { return failed > 0; }
};

// The figures every report draws (the paper's).
inline const std::vector<std::string>& report_figures() {
  static const std::vector<std::string> names{"fig2a", "fig2b", "fig3", "fig4", "fig5a", "fig5b"};
  return names;
}
// Drawn in addition, in the "Rigidity series" section, when the runs hold two
// or more rigidities κ (rigidity.hpp).
inline constexpr const char* kRigidityFigure = "rigidity";

std::vector<std::filesystem::path> find_observables(const std::filesystem::path& dir);
std::vector<std::filesystem::path> find_bench_results(const std::filesystem::path& dir);
// Every regular file called `name` under `dir`, sorted.
std::vector<std::filesystem::path> find_files_named(const std::filesystem::path& dir, const std::string& name);
std::filesystem::path default_plot_script();

// Throws Error when the suite cannot do its job (no runs, unreadable files,
// the plotting script failing); failed claims are only counted.
ReportOutcome write_report(const ReportOptions& options);

std::string base64_encode(const std::string& bytes);
std::string html_escape(const std::string& s);

}  // namespace dembench::validation
