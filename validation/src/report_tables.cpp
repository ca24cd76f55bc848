// The report's tables (HTML, and the Markdown summary's check table): only
// markup here; every number comes from the checks and the observables.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "report_parts.hpp"

namespace dembench::validation {
namespace fs = std::filesystem;
using nlohmann::json;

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

namespace report_detail {

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string fmt_value(double v, double u) {
  if (!std::isfinite(v)) return "—";
  if (!std::isfinite(u)) return fmt::format("{:.4g}", v);
  return fmt::format("{:.4g} ± {:.2g}", v, u);
}

const char* status_class(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::inconclusive: return "inconclusive";
  }
  return "inconclusive";
}

std::string interval_text(const CheckResult& c) {
  if (std::isnan(c.ci_lo) || std::isnan(c.ci_hi)) return "—";
  return format_range({c.ci_lo, c.ci_hi});
}

std::string accepted_text(const CheckResult& c) {
  if (std::isnan(c.accept_lo) || std::isnan(c.accept_hi)) return "—";
  return format_range({c.accept_lo, c.accept_hi});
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
    << "<th>claim</th><th>reproduces</th><th>scope</th><th>value ± 1 s.e.</th><th>95 % "
       "interval</th><th>accepted</th><th>criterion</th><th>result</th><th>reason / detail</th>"
       "</tr>\n";
  for (const auto* c : checks) {
    h << "<tr>";
    if (show_engine) h << "<td>" << html_escape(c->engine) << "</td>";
    h << "<td>" << html_escape(c->title) << "</td><td>" << html_escape(c->reproduces)
      << "</td><td>" << html_escape(c->scope) << "</td><td>"
      << html_escape(fmt_value(c->value, c->uncertainty)) << "</td><td>"
      << html_escape(interval_text(*c)) << "</td><td>" << html_escape(accepted_text(*c))
      << "</td><td>" << html_escape(c->criterion) << "</td><td class=" << status_class(c->status) << ">"
      << to_string(c->status) << "</td><td>" << html_escape(c->detail) << "</td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

std::string checks_markdown(const SuiteResult& suite) {
  std::ostringstream md;
  md << "| engine | claim | reproduces | scope | value | 95 % interval | accepted | result | "
        "reason |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto* c : suite.all_checks())
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      md_cell(c->engine.empty() ? "all" : c->engine), md_cell(c->title),
                      md_cell(c->reproduces), md_cell(c->scope),
                      md_cell(fmt_value(c->value, c->uncertainty)), md_cell(interval_text(*c)),
                      md_cell(accepted_text(*c)), to_string(c->status),
                      md_cell(c->status == CheckStatus::pass ? "" : c->detail));
  return md.str();
}

std::string excluded_html(const SuiteResult& suite) {
  std::ostringstream h;
  const auto excluded = suite.excluded();
  h << "<h2 id=excluded-runs>Excluded runs</h2>\n";
  if (excluded.empty()) {
    h << "<p class=note>None: every run was judged healthy and entered the claims.</p>\n";
    return h.str();
  }
  h << fmt::format("<p>{} run(s) were left out of every claim: a run enters only when its "
                   "health was judged and found healthy (design §7).</p>\n",
                   excluded.size())
    << "<table><tr><th>engine</th><th>case</th><th>reasons</th></tr>\n";
  for (const auto* x : excluded) {
    std::string reasons;
    for (const auto& r : x->reasons) reasons += (reasons.empty() ? "" : "; ") + r;
    h << "<tr><td>" << html_escape(x->engine) << "</td><td title=\"" << html_escape(x->source)
      << "\">" << html_escape(x->case_name) << "</td><td>" << html_escape(reasons) << "</td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

std::string excluded_markdown(const SuiteResult& suite) {
  const auto excluded = suite.excluded();
  if (excluded.empty()) return "\nExcluded runs: none.\n";
  std::ostringstream md;
  md << "\n## Excluded runs\n\n| engine | case | reasons |\n|---|---|---|\n";
  for (const auto* x : excluded) {
    std::string reasons;
    for (const auto& r : x->reasons) reasons += (reasons.empty() ? "" : "; ") + r;
    md << fmt::format("| {} | {} | {} |\n", md_cell(x->engine), md_cell(x->case_name), md_cell(reasons));
  }
  return md.str();
}

std::string runs_table(const std::vector<Observables>& runs) {
  std::ostringstream h;
  h << "<h2>Runs: case parameters and main observables</h2>\n<table><tr><th>engine</th>"
       "<th>version</th><th>case</th><th>ρ̄</th><th>boundary</th><th>gravity</th><th>P set "
       "(Pa)</th><th>U (m/s)</th><th>d (m)</th><th>stiffness scale</th><th>κ</th><th>dt "
       "(s)</th><th>N</th><th>window (s)</th><th>I</th><th>v̄_s</th><th>z</th><th>μ_eff</th>"
       "<th>φ</th><th>health</th></tr>\n";
  for (const auto& o : runs) {
    const bool used = exclusion_reasons(o).empty();
    const char* health = used ? "healthy" : o.health.judged ? "unhealthy: excluded" : "not judged: excluded";
    const auto mv = [&](const char* n) {
      const auto it = o.values.find(n);
      return it == o.values.end() ? std::string("—") : fmt_value(it->second.value, it->second.uncertainty);
    };
    h << "<tr><td>" << html_escape(o.run.engine) << "</td><td>" << html_escape(o.run.engine_version)
      << "</td><td title=\"" << html_escape(o.run.case_sha256) << "\">"
      << html_escape(o.run.case_name) << "</td><td>" << fmt::format("{:.3g}", o.value(obs::density_ratio))
      << "</td><td>" << (o.run.constant_volume ? "constant volume" : "constant pressure")
      << "</td><td>" << html_escape(o.run.gravity_mode) << "</td><td>"
      << fmt::format("{:.4g}", o.run.pressure_setpoint) << "</td><td>"
      << fmt::format("{:.3g}", o.run.top_velocity) << "</td><td>"
      << fmt::format("{:.3g}", o.run.diameter) << "</td><td>"
      << fmt::format("{:.3g}", o.run.stiffness_scale) << "</td><td>"
      << fmt::format("{:.4g}", o.run.rigidity_kappa) << "</td><td>"
      << fmt::format("{:.3g}", o.run.dt) << "</td><td>" << o.run.n_total << "</td><td>"
      << fmt::format("{:.4g}–{:.4g}", o.window.t_start, o.window.t_end) << "</td><td>"
      << mv(obs::inertia_number) << "</td><td>" << mv(obs::segregation_velocity_dimless)
      << "</td><td>" << mv(obs::coordination_number) << "</td><td>" << mv(obs::mu_eff)
      << "</td><td>" << mv(obs::packing_fraction) << "</td><td class="
      << (used ? "pass" : o.health.judged ? "fail" : "inconclusive") << ">" << health
      << "</td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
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

}  // namespace report_detail
}  // namespace dembench::validation
