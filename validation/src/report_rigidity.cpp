// The report's "Rigidity series" section: per engine, one row per κ group
// with the numbers the per-engine checks computed on that group alone.
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "report_parts.hpp"

namespace dembench::validation::report_detail {
namespace {

// The columns, each the check that measures it (criterion ids of criteria.toml).
struct Column {
  const char* heading;
  const char* check_id;
};
constexpr Column kColumns[] = {
    {"I_c (z breakpoint)", "transition_breakpoint"},
    {"a below I_c", "transition_exponent_low"},
    {"a above I_c", "transition_exponent_high"},
    {"φ(I_c)", "phi_at_breakpoint"},
    {"dμ_eff/d ln I above I_c", "mu_saturation"},
    {"β (Eq. 9)", "beta"},
};

std::string scales_text(const RigidityGroup& g) {
  std::string s;
  for (double x : g.stiffness_scales) s += (s.empty() ? "" : ", ") + fmt::format("{:.4g}", x);
  return s.empty() ? "—" : s;
}

// The measured value ("—" when none) with its 95 % interval.
std::string cell_text(const CheckResult* c) {
  if (c == nullptr) return "—";
  const std::string ci = interval_text(*c);
  return fmt_value(c->value, c->uncertainty) + (ci == "—" ? "" : " " + ci);
}

std::string cell_note(const CheckResult* c) {
  if (c == nullptr) return "not computed";
  return std::string(to_string(c->status)) + ": " + c->criterion +
         (c->detail.empty() ? "" : "; " + c->detail);
}

std::string plateau_text(const RigidityGroup& g) {
  const auto& m = g.analysis.mu_fit;
  return m.ok ? fmt::format("{:.4g}", m.level) : "—";
}

}  // namespace

std::string rigidity_html(const RigidityAnalysis& rigidity,
                          const std::map<std::string, std::string>& figures) {
  if (!rigidity.present()) return {};
  std::ostringstream h;
  h << "<h2 id=rigidity-series>Rigidity series</h2>\n"
    << fmt::format(
           "<p>Runs grouped per engine by their rigidity κ = (Y*/P)^(2/3) ({} distinct values; "
           "Y* is divided by the case's stiffness scale). Each group is analysed by the same "
           "checks and fits as the engine's whole set; a cell's colour is that check's verdict "
           "at this κ (green pass, red fail, amber inconclusive), shown for orientation and not "
           "counted in the totals above. Values are ± one standard error with the 95 % "
           "interval the verdict reads; hover a cell for the criterion and the reason.</p>\n",
           rigidity.distinct_kappa);
  if (rigidity.runs_without_kappa > 0)
    h << fmt::format("<p class=note>{} run(s) record no κ (observables written before κ was "
                     "recorded, or a case without one) and are left out of this section.</p>\n",
                     rigidity.runs_without_kappa);
  for (const auto& series : rigidity.engines) {
    h << "<h3>" << html_escape(series.engine) << "</h3>\n<table><tr><th>κ</th><th>stiffness "
      << "scale</th><th>runs</th>";
    for (const auto& col : kColumns) h << "<th>" << html_escape(col.heading) << "</th>";
    h << "<th>μ_eff plateau</th></tr>\n";
    for (const auto& g : series.groups) {
      h << "<tr><td>" << fmt::format("{:.4g}", g.kappa) << "</td><td>"
        << html_escape(scales_text(g)) << "</td><td>" << g.analysis.runs.size() << "</td>";
      for (const auto& col : kColumns) {
        const CheckResult* c = g.analysis.check(col.check_id);
        h << "<td class=" << status_class(c == nullptr ? CheckStatus::inconclusive : c->status)
          << " title=\"" << html_escape(cell_note(c)) << "\">" << html_escape(cell_text(c))
          << "</td>";
      }
      h << "<td>" << plateau_text(g) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  if (const auto it = figures.find(kRigidityFigure); it != figures.end())
    h << figure_html(kRigidityFigure, it->second);
  return h.str();
}

std::string rigidity_markdown(const RigidityAnalysis& rigidity) {
  if (!rigidity.present()) return {};
  std::ostringstream md;
  md << "\n## Rigidity series\n\n"
     << fmt::format("Per engine and rigidity κ = (Y*/P)^(2/3) ({} values): the per-engine "
                    "checks' numbers on each κ group alone (± one standard error; verdicts not "
                    "counted above).{}\n",
                    rigidity.distinct_kappa,
                    rigidity.runs_without_kappa > 0
                        ? fmt::format(" {} run(s) without κ left out.", rigidity.runs_without_kappa)
                        : std::string());
  for (const auto& series : rigidity.engines) {
    md << "\n### " << series.engine << "\n\n| κ | stiffness scale | runs |";
    for (const auto& col : kColumns) md << ' ' << md_cell(col.heading) << " |";
    md << " μ_eff plateau |\n|---|---|---|";
    for (std::size_t k = 0; k < std::size(kColumns); ++k) md << "---|";
    md << "---|\n";
    for (const auto& g : series.groups) {
      md << fmt::format("| {:.4g} | {} | {} |", g.kappa, md_cell(scales_text(g)),
                        g.analysis.runs.size());
      for (const auto& col : kColumns) {
        const CheckResult* c = g.analysis.check(col.check_id);
        md << ' ' << md_cell(cell_text(c));
        if (c != nullptr) md << " (" << to_string(c->status) << ')';
        md << " |";
      }
      md << ' ' << plateau_text(g) << " |\n";
    }
  }
  return md.str();
}

}  // namespace dembench::validation::report_detail
