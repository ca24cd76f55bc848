// The report's first screen: one row per claim (criterion id), one column per
// engine, each cell the value with its 95 % interval and the verdict, the
// criterion in the hover title. The same matrix goes to the Markdown and JSON
// summaries, so all three are built from one ClaimMatrix.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "report_parts.hpp"

namespace dembench::validation::report_detail {
using nlohmann::json;

namespace {

// The check a cell shows: the first with the cell's verdict, so a failed
// claim shows the scope that failed it.
const CheckResult* shown_check(const std::vector<const CheckResult*>& scopes, CheckStatus s) {
  for (const auto* c : scopes)
    if (c->status == s) return c;
  return scopes.empty() ? nullptr : scopes.front();
}

MatrixCell make_cell(std::vector<const CheckResult*> scopes) {
  MatrixCell cell;
  if (scopes.empty()) return cell;
  cell.present = true;
  bool all_pass = true, any_fail = false;
  for (const auto* c : scopes) {
    any_fail = any_fail || c->status == CheckStatus::fail;
    all_pass = all_pass && c->status == CheckStatus::pass;
  }
  cell.status = any_fail ? CheckStatus::fail : all_pass ? CheckStatus::pass : CheckStatus::inconclusive;
  cell.scopes = std::move(scopes);
  cell.shown = shown_check(cell.scopes, cell.status);
  return cell;
}

std::string value_text(const CheckResult& c) {
  if (!std::isfinite(c.value)) return "—";
  const std::string ci = interval_text(c);
  return ci == "—" ? fmt::format("{:.3g}", c.value) : fmt::format("{:.3g} {}", c.value, ci);
}

std::size_t passing(const MatrixCell& cell) {
  return static_cast<std::size_t>(std::count_if(cell.scopes.begin(), cell.scopes.end(), [](const CheckResult* c) {
    return c->status == CheckStatus::pass;
  }));
}

// For a claim judged at several scopes (each I of the paper): which scope
// the value is from, and how many scopes pass. A claim whose shown interval
// lies inside its range but which did not pass was decided by another
// condition (β's linearity, say) or by too few data: said, so the cell does not
// look wrong.
std::string scope_note(const MatrixCell& cell) {
  if (cell.shown == nullptr) return {};
  const CheckResult& c = *cell.shown;
  const bool other = c.status != CheckStatus::pass && std::isfinite(c.ci_lo) && std::isfinite(c.ci_hi) &&
                     interval_status({c.ci_lo, c.ci_hi}, {c.accept_lo, c.accept_hi}) == CheckStatus::pass;
  std::string note;
  if (cell.scopes.size() >= 2)
    note = fmt::format("at {}; {}/{} pass", c.scope, passing(cell), cell.scopes.size());
  if (other) note += note.empty() ? "not decided by this interval" : "; not decided by this interval";
  return note;
}

// The hover title: the criterion, then every scope's verdict and reason.
std::string cell_title(const MatrixCell& cell) {
  if (!cell.present) return "not computed for this engine";
  std::string t = "criterion: " + cell.shown->criterion;
  // Appended piece by piece: GCC 12's -Wrestrict misreads chains of operator+.
  for (const auto* c : cell.scopes) {
    t += '\n';
    if (!c->scope.empty()) t += fmt::format("{}: ", c->scope);
    t += fmt::format("{}, {}", to_string(c->status), value_text(*c));
    if (!c->detail.empty()) t += fmt::format("; {}", c->detail);
  }
  return t;
}

}  // namespace

ClaimMatrix claim_matrix(const SuiteResult& suite) {
  ClaimMatrix m;
  std::vector<std::string> ids;
  for (const auto& ea : suite.engines) {
    m.engines.push_back(ea.engine);
    for (const auto& c : ea.checks)
      if (std::find(ids.begin(), ids.end(), c.id) == ids.end()) ids.push_back(c.id);
  }
  for (const auto& id : ids) {
    ClaimRow row;
    row.id = id;
    for (const auto& ea : suite.engines) {
      std::vector<const CheckResult*> scopes;
      for (const auto& c : ea.checks)
        if (c.id == id) scopes.push_back(&c);
      if (!scopes.empty() && row.title.empty()) {
        row.title = scopes.front()->title;
        row.reproduces = scopes.front()->reproduces;
      }
      for (const auto* c : scopes)
        if (row.accepted.empty() && accepted_text(*c) != "—") row.accepted = accepted_text(*c);
      row.cells.push_back(make_cell(std::move(scopes)));
    }
    if (row.accepted.empty()) row.accepted = "—";
    m.rows.push_back(std::move(row));
  }
  return m;
}

std::string matrix_cell_text(const MatrixCell& cell) {
  if (!cell.present) return "—";
  const std::string note = scope_note(cell);
  return note.empty() ? fmt::format("{}: {}", to_string(cell.status), value_text(*cell.shown))
                      : fmt::format("{}: {} ({})", to_string(cell.status), value_text(*cell.shown), note);
}

std::string matrix_html(const ClaimMatrix& m) {
  std::ostringstream h;
  h << "<table id=claims-matrix class=matrix><tr><th>claim</th><th>accepted</th>";
  for (const auto& e : m.engines) h << "<th>" << html_escape(e) << "</th>";
  h << "</tr>\n";
  for (const auto& row : m.rows) {
    h << "<tr id=\"claim-" << html_escape(row.id) << "\"><td>" << html_escape(row.title)
      << " <span class=note>" << html_escape(row.reproduces) << "</span></td><td>"
      << html_escape(row.accepted) << "</td>";
    for (std::size_t k = 0; k < row.cells.size(); ++k) {
      const MatrixCell& cell = row.cells[k];
      if (!cell.present) {
        h << "<td title=\"" << html_escape(cell_title(cell)) << "\">—</td>";
        continue;
      }
      const std::string note = scope_note(cell);
      h << "<td class=" << status_class(cell.status) << " data-engine=\""
        << html_escape(m.engines[k]) << "\" title=\"" << html_escape(cell_title(cell)) << "\"><b>"
        << to_string(cell.status) << "</b> " << html_escape(value_text(*cell.shown))
        << (note.empty() ? std::string() : fmt::format("<br><small>{}</small>", html_escape(note)))
        << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

std::string matrix_markdown(const ClaimMatrix& m) {
  std::ostringstream md;
  md << "| claim | reproduces | accepted |";
  for (const auto& e : m.engines) md << ' ' << md_cell(e) << " |";
  md << "\n|---|---|---|";
  for (std::size_t k = 0; k < m.engines.size(); ++k) md << "---|";
  md << '\n';
  for (const auto& row : m.rows) {
    md << "| " << md_cell(row.title) << " | " << md_cell(row.reproduces) << " | "
       << md_cell(row.accepted) << " |";
    for (const auto& cell : row.cells) md << ' ' << md_cell(matrix_cell_text(cell)) << " |";
    md << '\n';
  }
  return md.str();
}

json check_json(const CheckResult& c) {
  return {{"scope", c.scope},
          {"status", to_string(c.status)},
          {"value", num(c.value)},
          {"uncertainty", num(c.uncertainty)},
          {"ci95", {num(c.ci_lo), num(c.ci_hi)}},
          {"accepted", {num(c.accept_lo), num(c.accept_hi)}},
          {"criterion", c.criterion},
          {"detail", c.detail}};
}

json matrix_json(const ClaimMatrix& m) {
  json rows = json::array();
  for (const auto& row : m.rows) {
    json cells = json::object();
    for (std::size_t k = 0; k < row.cells.size(); ++k) {
      const MatrixCell& cell = row.cells[k];
      if (!cell.present) continue;
      json scopes = json::array();
      for (const auto* c : cell.scopes) scopes.push_back(check_json(*c));
      json jc = check_json(*cell.shown);
      jc["status"] = to_string(cell.status);  // the claim's, over every scope
      jc["scopes_passed"] = passing(cell);
      jc["scopes"] = std::move(scopes);
      cells[m.engines[k]] = std::move(jc);
    }
    rows.push_back({{"id", row.id},
                    {"title", row.title},
                    {"reproduces", row.reproduces},
                    {"accepted", row.accepted},
                    {"cells", std::move(cells)}});
  }
  return {{"engines", m.engines}, {"claims", std::move(rows)}};
}

}  // namespace dembench::validation::report_detail
