// The report's cross-engine agreement (design §8, claim 5): a compact matrix
// of observables against engine pairs, each cell "agreeing / shared cases"
// coloured by the pair check's verdict, then every comparison collapsed. Kept
// apart from the other tables so that further views of the agreement (a
// decomposition by contact law, say) can be added here as their own parts.
#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "report_parts.hpp"

namespace dembench::validation::report_detail {
using nlohmann::json;

AgreementMatrix agreement_matrix(const SuiteResult& suite) {
  AgreementMatrix m;
  for (const auto& c : suite.agreement_checks) {
    // The pair checks' scope is "observable: a vs b" (agreement.cpp).
    const auto colon = c.scope.find(": ");
    const std::string o = c.scope.substr(0, colon);
    const std::string p = colon == std::string::npos ? std::string() : c.scope.substr(colon + 2);
    if (std::find(m.observables.begin(), m.observables.end(), o) == m.observables.end())
      m.observables.push_back(o);
    if (std::find(m.pairs.begin(), m.pairs.end(), p) == m.pairs.end()) m.pairs.push_back(p);
    AgreementCell& cell = m.cells[{o, p}];
    cell.check = &c;
  }
  for (const auto& e : suite.agreement) {
    const auto it = m.cells.find({e.observable, e.engine_a + " vs " + e.engine_b});
    if (it == m.cells.end()) continue;
    ++it->second.shared;
    if (e.agree) ++it->second.agreeing;
  }
  return m;
}

namespace {

std::string agreement_cell_text(const AgreementCell& cell) {
  if (cell.shared == 0) return "no shared case";
  return fmt::format("{}/{}", cell.agreeing, cell.shared);
}

std::string every_comparison_html(const SuiteResult& suite) {
  std::ostringstream h;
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
  return h.str();
}

}  // namespace

std::string agreement_section(const SuiteResult& suite, const Criteria& criteria) {
  std::ostringstream h;
  h << "<h2 id=agreement>Cross-engine agreement</h2>\n";
  if (suite.agreement_checks.empty()) {
    h << "<p class=note>Only one engine: nothing to compare.</p>\n";
    return h.str();
  }
  const AgreementMatrix m = agreement_matrix(suite);
  h << "<table id=agreement-matrix class=matrix><tr><th>observable</th>";
  for (const auto& p : m.pairs) h << "<th>" << html_escape(p) << "</th>";
  h << "</tr>\n";
  for (const auto& o : m.observables) {
    h << "<tr><td>" << html_escape(o) << "</td>";
    for (const auto& p : m.pairs) {
      const auto it = m.cells.find({o, p});
      if (it == m.cells.end()) {
        h << "<td></td>";
        continue;
      }
      const CheckResult& c = *it->second.check;
      h << "<td class=" << status_class(c.status) << " title=\""
        << html_escape(to_string(c.status) + std::string(": ") + c.criterion + "\n" + c.detail)
        << "\">" << html_escape(agreement_cell_text(it->second)) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n<p class=note>Cells: cases on which the pair agrees / cases both ran "
       "healthily; green: the observable agrees, red: it does not, amber: no shared case. "
    << html_escape(criteria.at("agreement").measure) << "</p>\n";
  h << every_comparison_html(suite);
  return h.str();
}

std::string agreement_markdown(const SuiteResult& suite) {
  if (suite.agreement_checks.empty()) return "Cross-engine agreement: only one engine.\n";
  const AgreementMatrix m = agreement_matrix(suite);
  std::ostringstream md;
  md << "| observable |";
  for (const auto& p : m.pairs) md << ' ' << md_cell(p) << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < m.pairs.size(); ++k) md << "---|";
  md << '\n';
  for (const auto& o : m.observables) {
    md << "| " << md_cell(o) << " |";
    for (const auto& p : m.pairs) {
      const auto it = m.cells.find({o, p});
      if (it == m.cells.end()) md << " |";
      else md << ' ' << to_string(it->second.check->status) << ": "
              << md_cell(agreement_cell_text(it->second)) << " |";
    }
    md << '\n';
  }
  return md.str();
}

json agreement_json(const SuiteResult& suite) {
  const AgreementMatrix m = agreement_matrix(suite);
  json cells = json::array();
  for (const auto& o : m.observables)
    for (const auto& p : m.pairs) {
      const auto it = m.cells.find({o, p});
      if (it == m.cells.end()) continue;
      const CheckResult& c = *it->second.check;
      cells.push_back({{"observable", o},
                       {"pair", p},
                       {"status", to_string(c.status)},
                       {"agreeing", it->second.agreeing},
                       {"shared", it->second.shared},
                       {"criterion", c.criterion},
                       {"detail", c.detail}});
    }
  return {{"observables", m.observables}, {"pairs", m.pairs}, {"cells", std::move(cells)}};
}

}  // namespace dembench::validation::report_detail
