// The report: checks, agreement and figures on one self-contained HTML page,
// plus a Markdown summary. This file finds the inputs and assembles the page;
// its parts live in report_*.cpp (see report_parts.hpp).
#include "dembench/validation/report.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/validation/criteria.hpp"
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
pre{background:#f6f6f6;padding:0.5em;font-size:0.8em;overflow:auto}
</style></head><body>
)";

// Self-check for headless browsers (tests/test_report.cpp): records each
// figure's decoded width and its fraction of non-white pixels on the img
// element, so `chromium --dump-dom` shows whether every figure rendered.
constexpr const char* kPageTail = R"(<script>
(function () {
  function check() {
    document.querySelectorAll('.fig img').forEach(function (img) {
      var c = document.createElement('canvas');
      c.width = img.naturalWidth; c.height = img.naturalHeight;
      var x = c.getContext('2d'); x.drawImage(img, 0, 0);
      var d = x.getImageData(0, 0, c.width || 1, c.height || 1).data, n = 0;
      for (var i = 0; i < d.length; i += 4) if (d[i] < 240 || d[i + 1] < 240 || d[i + 2] < 240) n++;
      img.setAttribute('data-width', img.naturalWidth);
      img.setAttribute('data-inked', (n / Math.max(1, d.length / 4)).toFixed(4));
    });
    document.body.setAttribute('data-figures-checked', 'yes');
  }
  if (document.readyState === 'complete') check(); else window.addEventListener('load', check);
})();
</script>
</body></html>
)";

// The totals, and how they were reached.
std::string summary_html(const ReportOutcome& res) {
  return fmt::format(
      "<p><b>{} passed, {} failed, {} inconclusive</b>; {} of {} run(s) excluded as unhealthy or "
      "not judged (<a href=\"#excluded-runs\">list</a>). {}</p>\n<p>{}</p>\n",
      res.passed, res.failed, res.inconclusive, res.excluded, res.runs,
      res.failed > 0 ? "Some of the paper's claims were not reproduced: see the failed rows (a "
                       "finding, not an error of the suite)."
                     : "",
      html_escape(kVerdictRule));
}

std::string checks_html(const SuiteResult& suite) {
  std::ostringstream h;
  h << "<h2>Checks of the paper's claims, per engine</h2>\n";
  for (const auto& ea : suite.engines) {
    h << fmt::format("<h3>{} ({} healthy run(s) used, {} excluded)</h3>\n", html_escape(ea.engine),
                     ea.runs.size(), ea.excluded.size());
    std::vector<const CheckResult*> cs;
    for (const auto& c : ea.checks) cs.push_back(&c);
    h << check_rows(cs, false);
  }
  return h.str();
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

std::vector<fs::path> find_bench_results(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() == "bench.json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

ReportOutcome write_report(const ReportOptions& opt) {
  ReportOutcome res;
  const auto files = find_observables(opt.dir);
  if (files.empty())
    throw Error(fmt::format("No observables under {} (looked for obs.json and *.obs.json, "
                            "recursively); run 'dembench extract' first.",
                            opt.dir.string()));
  std::vector<Observables> runs;
  for (const auto& f : files) {
    runs.push_back(read_observables(f));
    if (runs.back().run.source.empty()) runs.back().run.source = f.string();
  }
  res.runs = runs.size();
  const fs::path crit_path = opt.criteria.empty() ? default_criteria_path() : opt.criteria;
  const Criteria criteria = load_criteria(crit_path);
  const SuiteResult suite = run_checks(runs, criteria);
  // The per-κ verdicts are not counted: each claim is judged once per engine, on all its runs.
  const RigidityAnalysis rigidity = analyse_rigidity(runs, criteria);
  for (const auto* c : suite.all_checks()) {
    if (c->status == CheckStatus::pass) ++res.passed;
    else if (c->status == CheckStatus::fail) ++res.failed;
    else ++res.inconclusive;
  }
  res.excluded = suite.excluded().size();
  res.html = opt.html.empty() ? opt.dir / "report.html" : opt.html;
  res.markdown = opt.markdown.empty() ? fs::path(res.html).replace_extension(".md") : opt.markdown;
  // Checked before any figure is drawn, so nothing is lost and no time is spent.
  std::vector<fs::path> inputs = files;
  inputs.push_back(crit_path);
  check_output_path(res.html, inputs, "report -o");
  check_output_path(res.markdown, inputs, "report --markdown");
  if (fs::absolute(res.html).lexically_normal() == fs::absolute(res.markdown).lexically_normal())
    throw Error(fmt::format("report: the HTML page and the Markdown summary are both {}; name two files.",
                            res.html.string()));

  std::map<std::string, std::string> figures;
  std::string figure_note;
  if (opt.figures) figures = draw_figures(opt, series_json(runs, suite, rigidity));
  else figure_note = "Figures were not requested (--no-figures).";
  for (const auto& [k, v] : figures) res.figures.push_back(k);

  std::ostringstream h;
  h << kPageHead << "<h1>dembench report</h1>\n";
  h << fmt::format("<p>Generated {} from {} run(s) under <code>{}</code>; criteria from "
                   "<code>{}</code>.</p>\n",
                   utc_now(), runs.size(), html_escape(opt.dir.string()),
                   html_escape(crit_path.string()));
  h << summary_html(res) << checks_html(suite);
  h << excluded_html(suite);

  h << "<h2>Figures</h2>\n";
  if (!figure_note.empty()) h << "<p class=note>" << html_escape(figure_note) << "</p>\n";
  for (const auto& name : report_figures())
    if (const auto it = figures.find(name); it != figures.end()) h << figure_html(name, it->second);

  h << rigidity_html(rigidity, figures);
  h << agreement_section(suite, criteria);
  h << runs_table(runs);

  h << "<h2>Per-step cost</h2>\n";
  const auto bench = find_bench_results(opt.dir);
  if (bench.empty()) h << "<p class=note>No bench.json under the report folder.</p>\n";
  for (const auto& b : bench) h << bench_table(b);

  h << "<h2>Criteria</h2>\n<pre>" << html_escape(read_file(crit_path)) << "</pre>\n";
  h << kPageTail;
  write_text_file_atomically(res.html, h.str());

  // Markdown summary for CI logs.
  std::ostringstream md;
  md << "# dembench report\n\n"
     << fmt::format("{} run(s) from `{}`: **{} passed, {} failed, {} inconclusive**; {} run(s) "
                    "excluded. Full report: `{}`\n\n",
                    runs.size(), opt.dir.string(), res.passed, res.failed, res.inconclusive,
                    res.excluded, res.html.string())
     << kVerdictRule << "\n\n"
     << checks_markdown(suite) << excluded_markdown(suite) << rigidity_markdown(rigidity);
  res.markdown_text = md.str();
  write_text_file_atomically(res.markdown, res.markdown_text);
  return res;
}

}  // namespace dembench::validation
