// The report: checks, agreement and figures on one self-contained HTML page,
// plus a Markdown summary. This file finds the inputs and assembles the page;
// its parts live in report_*.cpp (see report_parts.hpp).
#include "dembench/validation/report.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>
#include <unistd.h>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/validation/criteria.hpp"
#include "dembench/validation/law_decomposition.hpp"
#include "dembench/validation/rigidity.hpp"
#include "report_parts.hpp"

namespace dembench::validation {
namespace fs = std::filesystem;
using namespace report_detail;

namespace report_detail {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error(fmt::format("Cannot read {}.", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace report_detail

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The figures are drawn in a private temporary folder, removed afterwards
// whether drawing succeeded or not.
std::map<std::string, std::string> draw_figures(const ReportOptions& opt,
                                                const nlohmann::json& series) {
  const fs::path work = fs::temp_directory_path() /
                        fmt::format("dembench-report-{}-{}", ::getpid(),
                                    std::chrono::steady_clock::now().time_since_epoch().count());
  std::map<std::string, std::string> figures;
  try {
    figures = render_figures(opt, series, work);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(work, ec);
    throw;
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  return figures;
}

// Stated on the page and in the summary: how a verdict is reached.
constexpr const char* kVerdictRule =
    "Each check compares the 95 % interval of what it measures (value ± 1.96 standard errors, "
    "or the percentile bootstrap where the estimator is nonlinear) with its criterion's "
    "accepted range: pass when the whole interval lies inside, fail when it lies wholly "
    "outside, inconclusive otherwise or when the data are too few (the reason is given). Only "
    "healthy runs enter a claim. The criteria (criteria.toml, listed at the end) were fixed "
    "before any run and are never tuned to results.";

constexpr const char* kPageHead = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>dembench report</title>
<style>
body{font-family:sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em 0;font-size:0.85em}
th,td{border:1px solid #bbb;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee}
td.pass{background:#c8efc8}td.fail{background:#f4c0c0}td.inconclusive{background:#fbe7a6}
.fig{display:inline-block;margin:0.5em;max-width:660px;vertical-align:top}
.fig img{width:640px;border:1px solid #ccc}
.fig.wide{max-width:1320px}.fig.wide img{width:1300px}
.note{color:#666}.kv{font-size:0.85em}
table.matrix td{white-space:nowrap}table.matrix td small{color:#444}
details.engine{margin:0.3em 0}details.engine>summary{cursor:pointer;padding:2px 0}
.run{margin:0.4em 0 0.8em 0}.run img.pic{margin:2px;border:1px solid #ccc;vertical-align:top}
pre{background:#f6f6f6;padding:0.5em;font-size:0.8em;overflow:auto}
</style></head><body>
)";

// Self-check for headless browsers (tests/test_report.cpp): records every
// image's decoded width (and each figure's fraction of non-white pixels) on
// its img element, how many images decoded, and where the claims matrix
// starts, so `chromium --dump-dom` shows whether the page rendered.
constexpr const char* kPageTail = R"(<script>
(function () {
  function inked(img) {
    var c = document.createElement('canvas');
    c.width = img.naturalWidth; c.height = img.naturalHeight;
    var x = c.getContext('2d'); x.drawImage(img, 0, 0);
    var d = x.getImageData(0, 0, c.width || 1, c.height || 1).data, n = 0;
    for (var i = 0; i < d.length; i += 4) if (d[i] < 240 || d[i + 1] < 240 || d[i + 2] < 240) n++;
    return (n / Math.max(1, d.length / 4)).toFixed(4);
  }
  function check() {
    var all = document.querySelectorAll('img'), loaded = 0;
    all.forEach(function (img) {
      img.setAttribute('data-width', img.naturalWidth);
      if (img.complete && img.naturalWidth > 0) loaded++;
    });
    document.querySelectorAll('.fig img').forEach(function (img) {
      img.setAttribute('data-inked', inked(img));
    });
    var m = document.getElementById('claims-matrix');
    if (m) document.body.setAttribute('data-matrix-top',
                                      Math.round(m.getBoundingClientRect().top + window.scrollY));
    document.body.setAttribute('data-images', all.length);
    document.body.setAttribute('data-images-loaded', loaded);
    document.body.setAttribute('data-figures-checked', 'yes');
  }
  if (document.readyState === 'complete') check(); else window.addEventListener('load', check);
})();
</script>
</body></html>
)";

// The first screen: the totals in one line, the claims × engines matrix,
// then how a verdict is reached.
std::string first_screen_html(const ReportOutcome& res, const SuiteResult& suite) {
  std::ostringstream h;
  h << fmt::format(
      "<p><b>{} passed, {} failed, {} inconclusive</b> over {} run(s); {} excluded as unhealthy "
      "or not judged (<a href=\"#excluded-runs\">list</a>).{}</p>\n",
      res.passed, res.failed, res.inconclusive, res.runs, res.excluded,
      res.failed > 0 ? " Some of the paper's claims were not reproduced (a finding, not an "
                       "error of the suite)."
                     : "");
  h << "<h2 id=claims>Which claims hold on which engine</h2>\n" << matrix_html(claim_matrix(suite));
  h << "<p class=note>Green pass, red fail, amber inconclusive; each cell gives the value and "
       "its 95 % interval; hover a cell for the criterion and the reason (for a claim checked "
       "at each I of the paper: the first I with the cell's verdict, and how many pass). "
    << html_escape(kVerdictRule) << "</p>\n";
  return h.str();
}

// What the runs and the criteria are, found before any output is checked.
struct Inputs {
  std::vector<fs::path> files;  // one observables file per run
  std::vector<Observables> runs;
  fs::path criteria_path;
  Criteria criteria;
};

Inputs read_inputs(const ReportOptions& opt) {
  Inputs in;
  in.files = find_observables(opt.dir);
  if (in.files.empty())
    throw Error(fmt::format("No observables under {} (looked for obs.json and *.obs.json, "
                            "recursively); run 'dembench extract' first.",
                            opt.dir.string()));
  for (const auto& f : in.files) {
    in.runs.push_back(read_observables(f));
    if (in.runs.back().run.source.empty()) in.runs.back().run.source = f.string();
  }
  in.criteria_path = opt.criteria.empty() ? default_criteria_path() : opt.criteria;
  in.criteria = load_criteria(in.criteria_path);
  return in;
}

fs::path with_suffix(fs::path p, const std::string& suffix) {
  return p.replace_extension().concat(suffix);
}

// Checked before any figure is drawn, so nothing is lost and no time is
// spent: no output is an input (a trajectory the pictures read included),
// and no two outputs are one file.
void check_outputs(ReportOutcome& res, const ReportOptions& opt, const Inputs& in,
                   const std::vector<RunPicture>& pictures) {
  res.html = opt.html.empty() ? opt.dir / "report.html" : opt.html;
  res.markdown = opt.markdown.empty() ? fs::path(res.html).replace_extension(".md") : opt.markdown;
  res.summary_markdown = opt.summary_markdown.empty() ? with_suffix(res.html, ".summary.md")
                                                      : opt.summary_markdown;
  res.summary_json = opt.summary_json.empty() ? with_suffix(res.html, ".summary.json") : opt.summary_json;
  std::vector<fs::path> inputs = in.files;
  inputs.push_back(in.criteria_path);
  for (const auto& p : pictures)
    if (!p.trajectory.empty()) inputs.push_back(p.trajectory);
  const std::pair<const fs::path*, const char*> outs[] = {
      {&res.html, "report -o"}, {&res.markdown, "report --markdown"},
      {&res.summary_markdown, "the matrix summary (Markdown)"},
      {&res.summary_json, "the matrix summary (JSON)"}};
  for (std::size_t i = 0; i < std::size(outs); ++i) {
    check_output_path(*outs[i].first, inputs, outs[i].second);
    for (std::size_t k = 0; k < i; ++k)
      if (fs::absolute(*outs[i].first).lexically_normal() == fs::absolute(*outs[k].first).lexically_normal())
        throw Error(fmt::format("report: {} and {} are both {}; name two files.", outs[k].second,
                                outs[i].second, outs[i].first->string()));
  }
}

}  // namespace

std::vector<fs::path> find_observables(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir))
    throw Error(fmt::format("The report folder {} does not exist or is not a folder.", dir.string()));
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == "obs.json" || (name.size() > 9 && name.ends_with(".obs.json"))) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> find_files_named(const fs::path& dir, const std::string& name) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() == name) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> find_bench_results(const fs::path& dir) { return find_files_named(dir, "bench.json"); }

namespace {

// The agreement's observables split into law and implementation effects,
// where the runs hold reference_dem under another engine's law.
LawDecompositionSection decomposition(const ReportOptions& opt, const Inputs& in) {
  if (opt.reference_engine.empty()) return {};
  return law_decomposition_section(
      in.runs, {opt.reference_engine, opt.own_laws, in.criteria.at("agreement").string_list("observables")});
}

std::string page_html(const ReportOptions& opt, const Inputs& in, const ReportOutcome& res,
                      const SuiteResult& suite, const RigidityAnalysis& rigidity,
                      const std::vector<RunPicture>& pictures,
                      const std::map<std::string, std::string>& figures,
                      const std::string& figure_note, const std::string& decomposition_html) {
  std::ostringstream h;
  h << kPageHead << "<h1>dembench report</h1>\n" << first_screen_html(res, suite);
  h << agreement_section(suite, in.criteria) << decomposition_html;
  h << "<h2 id=figures>Figures</h2>\n";
  if (!figure_note.empty()) h << "<p class=note>" << html_escape(figure_note) << "</p>\n";
  for (const auto& name : report_figures())
    if (const auto it = figures.find(name); it != figures.end()) h << figure_html(name, it->second);
  h << rigidity_html(rigidity, figures);
  h << engine_details_html(suite, in.runs, pictures, figures, figure_note);
  h << excluded_html(suite) << runs_table(in.runs);
  h << "<h2>Per-step cost</h2>\n";
  const auto bench = find_bench_results(opt.dir);
  if (bench.empty()) h << "<p class=note>No bench.json under the report folder.</p>\n";
  for (const auto& b : bench) h << bench_table(b);
  h << fmt::format("<h2>Criteria</h2>\n<p class=note>Generated {} from {} run(s) under "
                   "<code>{}</code>; criteria from <code>{}</code>.</p>\n",
                   utc_now(), in.runs.size(), html_escape(opt.dir.string()),
                   html_escape(in.criteria_path.string()));
  h << "<pre>" << html_escape(read_file(in.criteria_path)) << "</pre>\n" << kPageTail;
  return h.str();
}

}  // namespace

ReportOutcome write_report(const ReportOptions& opt) {
  ReportOutcome res;
  const Inputs in = read_inputs(opt);
  res.runs = in.runs.size();
  // Located even without figures: an output must never be a trajectory either.
  std::vector<RunPicture> pictures = locate_trajectories(in.runs, in.files);
  check_outputs(res, opt, in, pictures);

  const SuiteResult suite = run_checks(in.runs, in.criteria);
  // The per-κ verdicts are not counted: each claim is judged once per engine, on all its runs.
  const RigidityAnalysis rigidity = analyse_rigidity(in.runs, in.criteria);
  for (const auto* c : suite.all_checks()) {
    if (c->status == CheckStatus::pass) ++res.passed;
    else if (c->status == CheckStatus::fail) ++res.failed;
    else ++res.inconclusive;
  }
  res.excluded = suite.excluded().size();

  std::map<std::string, std::string> figures;
  std::string figure_note;
  if (opt.figures) {
    read_run_pictures(in.runs, pictures);
    nlohmann::json series = series_json(in.runs, suite, rigidity);
    add_run_pictures(series, pictures);
    figures = draw_figures(opt, series);
  } else {
    figure_note = "Figures were not requested (--no-figures).";
  }
  for (const auto& [k, v] : figures) {
    if (k.starts_with("run-")) ++res.pictures;
    else res.figures.push_back(k);
  }
  const LawDecompositionSection split = decomposition(opt, in);
  write_text_file_atomically(res.html,
                             page_html(opt, in, res, suite, rigidity, pictures, figures, figure_note, split.html));

  const std::string generated = utc_now();
  const SummaryInput summary{res, suite, opt.dir, generated};
  write_text_file_atomically(res.summary_markdown, summary_markdown(summary));
  write_text_file_atomically(res.summary_json, summary_json(summary).dump(2) + "\n");

  // Markdown for CI logs: the matrix first, then every check.
  std::ostringstream md;
  md << "# dembench report\n\n"
     << fmt::format("{} run(s) from `{}`: **{} passed, {} failed, {} inconclusive**; {} run(s) "
                    "excluded. Full report: `{}`\n\n",
                    in.runs.size(), opt.dir.string(), res.passed, res.failed, res.inconclusive,
                    res.excluded, res.html.string())
     << matrix_markdown(claim_matrix(suite)) << '\n'
     << kVerdictRule << "\n\n"
     << checks_markdown(suite) << split.markdown << excluded_markdown(suite)
     << rigidity_markdown(rigidity);
  res.markdown_text = md.str();
  write_text_file_atomically(res.markdown, res.markdown_text);
  return res;
}

}  // namespace dembench::validation
