// The report: checks, agreement and figures on one self-contained HTML page.
#include "dembench/validation/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"
#include "dembench/validation/criteria.hpp"

namespace dembench::validation {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error(fmt::format("Cannot read {}.", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fmt_value(double v, double u) {
  if (!std::isfinite(v)) return "—";
  if (!std::isfinite(u)) return fmt::format("{:.4g}", v);
  return fmt::format("{:.4g} ± {:.2g}", v, u);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

json series_json(const std::vector<Observables>& runs, const SuiteResult& suite) {
  json engines = json::array();
  for (const auto& ea : suite.engines) {
    json e;
    e["name"] = ea.engine;
    json rs = json::array();
    for (auto i : ea.runs) {
      const Observables& o = runs[i];
      const auto val = [&](const char* n) { return num(o.value(n)); };
      const auto err = [&](const char* n) {
        const auto it = o.values.find(n);
        return it == o.values.end() ? json(nullptr) : num(it->second.uncertainty);
      };
      rs.push_back({{"case", o.run.case_name},
                    {"rho", val(obs::density_ratio)},
                    {"I", val(obs::inertia_number)},
                    {"I_err", err(obs::inertia_number)},
                    {"gbar", val(obs::shear_rate_dimless)},
                    {"vs", val(obs::segregation_velocity_dimless)},
                    {"vs_err", err(obs::segregation_velocity_dimless)},
                    {"z", val(obs::coordination_number)},
                    {"z_err", err(obs::coordination_number)},
                    {"mu", val(obs::mu_eff)},
                    {"mu_err", err(obs::mu_eff)},
                    {"phi", val(obs::packing_fraction)},
                    {"phi_err", err(obs::packing_fraction)},
                    {"constant_volume", o.run.constant_volume},
                    {"full_gravity", o.run.full_gravity}});
    }
    e["runs"] = rs;
    const auto& z = ea.z_fit;
    e["transition"] = {{"ok", z.ok}, {"i_c", num(z.i_c)}, {"a_lo", num(z.a_lo)},
                       {"a_hi", num(z.a_hi)}, {"z_c", num(z.z_c)}};
    const auto& m = ea.mu_fit;
    e["mu_fit"] = {{"ok", m.ok}, {"i_sat", num(m.ok ? std::exp(m.u_c) : NAN)},
                   {"level", num(m.level)}, {"slope_lo", num(m.slope_lo)},
                   {"slope_hi", num(m.slope_hi)}};
    e["beta"] = {{"ok", ea.beta.ok}, {"beta", num(ea.beta.beta)}, {"beta_err", num(ea.beta.beta_err)}};
    json fixed = json::array();
    for (const auto& f : ea.fixed) {
      json jf = {{"I", f.inertia}, {"rho", f.rho}, {"x", f.x}, {"y", f.y}, {"y_err", f.y_err},
                 {"ok", f.rho.size() >= 2}, {"slope", num(f.line.slope)},
                 {"trad_ok", f.traditional.ok}, {"trad_n", num(f.traditional.exponent)},
                 {"trad_c", num(f.traditional.prefactor)}};
      fixed.push_back(jf);
    }
    e["fixed"] = fixed;
    engines.push_back(e);
  }
  return {{"engines", engines}, {"figures", report_figures()}};
}

const char* status_class(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::skipped: return "skip";
  }
  return "skip";
}

// A generic table of whatever flat records a bench.json holds: the bench
// command's format may grow, and the report should show it rather than guess.
std::string bench_table(const fs::path& file) {
  json j;
  try {
    j = json::parse(read_file(file));
  } catch (const json::exception& e) {
    return fmt::format("<p class=note>{} is not valid JSON: {}</p>", html_escape(file.string()),
                       html_escape(e.what()));
  }
  const json* rows = nullptr;
  if (j.is_array()) rows = &j;
  else if (j.is_object())
    for (const char* key : {"results", "runs", "benchmarks", "rows"})
      if (j.contains(key) && j[key].is_array()) {
        rows = &j[key];
        break;
      }
  std::ostringstream h;
  h << "<h3>" << html_escape(file.string()) << "</h3>\n";
  if (j.is_object())
    for (const auto& [k, v] : j.items())
      if (!v.is_array() && !v.is_object())
        h << "<div class=kv><b>" << html_escape(k) << "</b>: " << html_escape(v.dump()) << "</div>\n";
  if (rows == nullptr) {
    h << "<pre>" << html_escape(j.dump(2)) << "</pre>\n";
    return h.str();
  }
  std::vector<std::string> cols;
  for (const auto& r : *rows)
    if (r.is_object())
      for (const auto& [k, v] : r.items())
        if (!v.is_object() && !v.is_array() && std::find(cols.begin(), cols.end(), k) == cols.end())
          cols.push_back(k);
  h << "<table><tr>";
  for (const auto& c : cols) h << "<th>" << html_escape(c) << "</th>";
  h << "</tr>\n";
  for (const auto& r : *rows) {
    if (!r.is_object()) continue;
    h << "<tr>";
    for (const auto& c : cols) {
      std::string cell;
      if (r.contains(c)) {
        const auto& v = r[c];
        cell = v.is_string() ? v.get<std::string>()
               : v.is_number_float() ? fmt::format("{:.4g}", v.get<double>())
                                     : v.dump();
      }
      h << "<td>" << html_escape(cell) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

std::map<std::string, std::string> render_figures(const ReportOptions& opt, const json& series,
                                                  const fs::path& work) {
  const fs::path python = plot_python();
  if (python.empty())
    throw Error("python3 not found: install the Debian packages python3 and python3-matplotlib, "
                "or run 'dembench report --no-figures'.");
  const fs::path script = opt.plot_script.empty() ? default_plot_script() : opt.plot_script;
  if (!fs::exists(script))
    throw Error(fmt::format("The plotting script {} does not exist.", script.string()));
  fs::create_directories(work);
  const fs::path in = work / "series.json";
  {
    std::ofstream out(in);
    out << series.dump();
  }
  ProcessSpec spec;
  spec.argv = {python.string(), script.string(), in.string(), work.string()};
  spec.work_dir = work;
  spec.log = work / "plot.log";
  spec.timeout = std::chrono::seconds(300);
  spec.env["MPLBACKEND"] = "Agg";
  spec.env["MPLCONFIGDIR"] = (work / "mpl").string();
  const ProcessResult r = run_process(spec);
  if (r.timed_out || r.signalled || r.exit_code != 0)
    throw Error(fmt::format("The plotting script {} failed ({}). Its output:\n{}", script.string(),
                            r.timed_out ? "timed out" : fmt::format("exit {}", r.exit_code),
                            tail_lines(spec.log, 15)));
  std::map<std::string, std::string> out;
  for (const auto& name : report_figures()) {
    const fs::path png = work / (name + ".png");
    if (!fs::exists(png))
      throw Error(fmt::format("The plotting script did not write {}.", png.string()));
    out[name] = base64_encode(read_file(png));
  }
  return out;
}

const std::map<std::string, std::string>& figure_captions() {
  static const std::map<std::string, std::string> c{
      {"fig2a", "Fig. 2a — v̄_s against γ̄ = γ̇ sqrt(d/g); inset: φ against I."},
      {"fig2b", "Fig. 2b — v̄_s against I."},
      {"fig3", "Fig. 3 — v̄_s at fixed I against (ρ̄−1)/sqrt(ρ̄), lines through the origin; "
               "inset: the traditional scaling against ρ̄−1 (log–log) with its power-law fits."},
      {"fig4", "Fig. 4 — traditionally scaled v̄_s/(ρ̄−1) against γ̄."},
      {"fig5a", "Fig. 5a — μ_eff against I with the two-segment fit; inset: z against I with "
                "the two-power-law fit."},
      {"fig5b", "Fig. 5b — v̄_s sqrt(ρ̄)/(ρ̄−1) against I with Eq. 9 (β = 1, solid; fitted β, "
                "dashed); inset: φ against I."}};
  return c;
}

// Markdown table cells: a '|' inside (as in |a - b|) would end the cell.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string check_rows(const std::vector<const CheckResult*>& checks, bool show_engine) {
  std::ostringstream h;
  h << "<table><tr>" << (show_engine ? "<th>engine</th>" : "")
    << "<th>claim</th><th>reproduces</th><th>scope</th><th>value</th><th>criterion</th>"
       "<th>result</th><th>detail</th></tr>\n";
  for (const auto* c : checks) {
    h << "<tr>";
    if (show_engine) h << "<td>" << html_escape(c->engine) << "</td>";
    h << "<td>" << html_escape(c->title) << "</td><td>" << html_escape(c->reproduces)
      << "</td><td>" << html_escape(c->scope) << "</td><td>"
      << html_escape(fmt_value(c->value, c->uncertainty)) << "</td><td>"
      << html_escape(c->criterion) << "</td><td class=" << status_class(c->status) << ">"
      << to_string(c->status) << "</td><td>" << html_escape(c->detail) << "</td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64_encode(const std::string& bytes) {
  static constexpr char k[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto b = [&](std::size_t j) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[j])); };
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8) | b(i + 2);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = b(i) << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

fs::path plot_python() {
  if (const char* env = std::getenv("DEMBENCH_PYTHON"); env != nullptr && *env != '\0')
    return env;
  // Debian's interpreter first: that is where python3-matplotlib lives, and a
  // python3 earlier on PATH (pyenv, a venv) often lacks it.
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return find_executable("python3");
}

fs::path default_plot_script() { return fs::path(DEMBENCH_VALIDATION_DIR) / "plot_report.py"; }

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
  for (const auto* c : suite.all_checks()) {
    if (c->status == CheckStatus::pass) ++res.passed;
    else if (c->status == CheckStatus::fail) ++res.failed;
    else ++res.skipped;
  }
  res.html = opt.html.empty() ? opt.dir / "report.html" : opt.html;
  res.markdown = opt.markdown.empty() ? fs::path(res.html).replace_extension(".md") : opt.markdown;

  std::map<std::string, std::string> figures;
  std::string figure_note;
  if (opt.figures) {
    const fs::path work = fs::temp_directory_path() /
                          fmt::format("dembench-report-{}-{}", ::getpid(),
                                      std::chrono::steady_clock::now().time_since_epoch().count());
    try {
      figures = render_figures(opt, series_json(runs, suite), work);
    } catch (...) {
      std::error_code ec;
      fs::remove_all(work, ec);
      throw;
    }
    std::error_code ec;
    fs::remove_all(work, ec);
  } else {
    figure_note = "Figures were not requested (--no-figures).";
  }
  for (const auto& [k, v] : figures) res.figures.push_back(k);

  std::ostringstream h;
  h << R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>dembench report</title>
<style>
body{font-family:sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em 0;font-size:0.85em}
th,td{border:1px solid #bbb;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee}
td.pass{background:#c8efc8}td.fail{background:#f4c0c0}td.skip{background:#eee;color:#666}
.fig{display:inline-block;margin:0.5em;max-width:660px;vertical-align:top}
.fig img{width:640px;border:1px solid #ccc}
.note{color:#666}.kv{font-size:0.85em}
pre{background:#f6f6f6;padding:0.5em;font-size:0.8em;overflow:auto}
</style></head><body>
)";
  h << "<h1>dembench report</h1>\n";
  h << fmt::format("<p>Generated {} from {} run(s) under <code>{}</code>; criteria from "
                   "<code>{}</code>.</p>\n",
                   utc_now(), runs.size(), html_escape(opt.dir.string()),
                   html_escape(crit_path.string()));
  h << fmt::format("<p><b>{} passed, {} failed, {} skipped.</b> {}</p>\n", res.passed, res.failed,
                   res.skipped,
                   res.failed > 0 ? "Some of the paper's claims were not reproduced: see the "
                                    "failed rows (a finding, not an error of the suite)."
                                  : "");

  h << "<h2>Checks of the paper's claims, per engine</h2>\n";
  for (const auto& ea : suite.engines) {
    h << "<h3>" << html_escape(ea.engine) << " (" << ea.runs.size() << " runs)</h3>\n";
    std::vector<const CheckResult*> cs;
    for (const auto& c : ea.checks) cs.push_back(&c);
    h << check_rows(cs, false);
  }

  h << "<h2>Figures</h2>\n";
  if (!figure_note.empty()) h << "<p class=note>" << html_escape(figure_note) << "</p>\n";
  for (const auto& name : report_figures()) {
    const auto it = figures.find(name);
    if (it == figures.end()) continue;
    h << "<div class=fig id=\"" << name << "\"><img alt=\"" << name
      << "\" src=\"data:image/png;base64," << it->second << "\"><br><small>"
      << html_escape(figure_captions().at(name)) << "</small></div>\n";
  }

  h << "<h2>Cross-engine agreement</h2>\n";
  if (suite.agreement_checks.empty()) {
    h << "<p class=note>Only one engine: nothing to compare.</p>\n";
  } else {
    // Matrix: observables by engine pair, cells "agreeing / shared cases".
    std::vector<std::string> pairs, observables;
    std::map<std::pair<std::string, std::string>, const CheckResult*> cell;
    for (const auto& c : suite.agreement_checks) {
      const auto colon = c.scope.find(": ");
      const std::string o = c.scope.substr(0, colon), p = c.scope.substr(colon + 2);
      if (std::find(observables.begin(), observables.end(), o) == observables.end()) observables.push_back(o);
      if (std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
      cell[{o, p}] = &c;
    }
    h << "<table><tr><th>observable</th>";
    for (const auto& p : pairs) h << "<th>" << html_escape(p) << "</th>";
    h << "</tr>\n";
    for (const auto& o : observables) {
      h << "<tr><td>" << html_escape(o) << "</td>";
      for (const auto& p : pairs) {
        const auto it = cell.find({o, p});
        if (it == cell.end()) {
          h << "<td></td>";
          continue;
        }
        h << "<td class=" << status_class(it->second->status) << " title=\""
          << html_escape(it->second->detail) << "\">" << html_escape(it->second->detail) << "</td>";
      }
      h << "</tr>\n";
    }
    h << "</table>\n<p>" << html_escape(criteria.at("agreement").measure) << "</p>\n";
    h << "<details><summary>Every comparison</summary><table><tr><th>case</th><th>observable</th>"
         "<th>engine a</th><th>value a</th><th>engine b</th><th>value b</th><th>|a-b|/σ</th>"
         "<th>relative</th><th>agree</th></tr>\n";
    for (const auto& e : suite.agreement)
      h << "<tr><td>" << html_escape(e.case_name) << "</td><td>" << html_escape(e.observable)
        << "</td><td>" << html_escape(e.engine_a) << "</td><td>" << fmt_value(e.a, e.ua)
        << "</td><td>" << html_escape(e.engine_b) << "</td><td>" << fmt_value(e.b, e.ub)
        << "</td><td>" << fmt::format("{:.3g}", e.normalised) << "</td><td>"
        << fmt::format("{:.3g}", e.relative) << "</td><td class=" << (e.agree ? "pass" : "fail")
        << ">" << (e.agree ? "yes" : "no") << "</td></tr>\n";
    h << "</table></details>\n";
  }

  h << "<h2>Runs: case parameters and main observables</h2>\n<table><tr><th>engine</th>"
       "<th>version</th><th>case</th><th>ρ̄</th><th>boundary</th><th>gravity</th><th>P set "
       "(Pa)</th><th>U (m/s)</th><th>d (m)</th><th>stiffness scale</th><th>κ</th><th>dt "
       "(s)</th><th>N</th><th>window (s)</th><th>I</th><th>v̄_s</th><th>z</th><th>μ_eff</th>"
       "<th>φ</th></tr>\n";
  for (const auto& o : runs) {
    const auto mv = [&](const char* n) {
      const auto it = o.values.find(n);
      return it == o.values.end() ? std::string("—") : fmt_value(it->second.value, it->second.uncertainty);
    };
    h << "<tr><td>" << html_escape(o.run.engine) << "</td><td>" << html_escape(o.run.engine_version)
      << "</td><td title=\"" << html_escape(o.run.case_sha256) << "\">"
      << html_escape(o.run.case_name) << "</td><td>" << fmt::format("{:.3g}", o.value(obs::density_ratio))
      << "</td><td>" << (o.run.constant_volume ? "constant volume" : "constant pressure")
      << "</td><td>" << (o.run.full_gravity ? "full" : "modified") << "</td><td>"
      << fmt::format("{:.4g}", o.run.pressure_setpoint) << "</td><td>"
      << fmt::format("{:.3g}", o.run.top_velocity) << "</td><td>"
      << fmt::format("{:.3g}", o.run.diameter) << "</td><td>"
      << fmt::format("{:.3g}", o.run.stiffness_scale) << "</td><td>"
      << fmt::format("{:.4g}", o.run.rigidity_kappa) << "</td><td>"
      << fmt::format("{:.3g}", o.run.dt) << "</td><td>" << o.run.n_total << "</td><td>"
      << fmt::format("{:.4g}–{:.4g}", o.window.t_start, o.window.t_end) << "</td><td>"
      << mv(obs::inertia_number) << "</td><td>" << mv(obs::segregation_velocity_dimless)
      << "</td><td>" << mv(obs::coordination_number) << "</td><td>" << mv(obs::mu_eff)
      << "</td><td>" << mv(obs::packing_fraction) << "</td></tr>\n";
  }
  h << "</table>\n";

  h << "<h2>Per-step cost</h2>\n";
  const auto bench = find_bench_results(opt.dir);
  if (bench.empty()) h << "<p class=note>No bench.json under the report folder.</p>\n";
  for (const auto& b : bench) h << bench_table(b);

  h << "<h2>Criteria</h2>\n<pre>" << html_escape(read_file(crit_path)) << "</pre>\n";
  // Self-check for headless browsers (tests/test_report.cpp): records each
  // figure's decoded width and its fraction of non-white pixels on the img
  // element, so `chromium --dump-dom` shows whether every figure rendered.
  h << R"(<script>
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
)";
  h << "</body></html>\n";
  write_text_atomically(res.html, h.str());

  // Markdown summary for CI logs.
  std::ostringstream md;
  md << "# dembench report\n\n"
     << fmt::format("{} run(s) from `{}`: **{} passed, {} failed, {} skipped**. Full report: `{}`\n\n",
                    runs.size(), opt.dir.string(), res.passed, res.failed, res.skipped,
                    res.html.string())
     << "| engine | claim | reproduces | scope | value | criterion | result |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const auto* c : suite.all_checks())
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n",
                      md_cell(c->engine.empty() ? "all" : c->engine), md_cell(c->title),
                      md_cell(c->reproduces), md_cell(c->scope),
                      md_cell(fmt_value(c->value, c->uncertainty)), md_cell(c->criterion),
                      to_string(c->status));
  res.markdown_text = md.str();
  write_text_atomically(res.markdown, res.markdown_text);
  return res;
}

}  // namespace dembench::validation
