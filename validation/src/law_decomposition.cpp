// The law / implementation decomposition (law_decomposition.hpp).
#include "dembench/validation/law_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "dembench/validation/checks.hpp"
#include "dembench/validation/report.hpp"

namespace dembench::validation {

namespace {



double sigma_of(const Measurement& m) { return std::isfinite(m.uncertainty) ? m.uncertainty : 0.0; }
double sigma_of(const Effect& e) { return std::isfinite(e.uncertainty) ? e.uncertainty : 0.0; }

Effect difference(const Measurement& a, const Measurement& b) {
  return {a.value - b.value, std::hypot(sigma_of(a), sigma_of(b))};
}

// The runs of one condition: A's, the reference's under its own law, and
// the reference's under each other law.
struct Condition {
  std::map<std::string, const Observables*> own;        // engine -> its run under its own law
  std::map<std::string, const Observables*> emulated;   // law -> reference's run under it
};

bool runs_own_law(const Observables& o, const LawDecompositionInput& in) {
  const auto it = in.own_law.find(o.run.engine);
  return o.run.contact_law.empty() || (it != in.own_law.end() && it->second == o.run.contact_law);
}

std::map<std::string, Condition> conditions(const std::vector<Observables>& runs,
                                            const LawDecompositionInput& in) {
  std::map<std::string, Condition> out;
  for (const auto& o : runs) {
    if (o.run.conditions_sha256.empty() || !exclusion_reasons(o).empty()) continue;
    Condition& c = out[o.run.conditions_sha256];
    if (runs_own_law(o, in))
      c.own.emplace(o.run.engine, &o);
    else if (o.run.engine == in.reference)
      c.emulated.emplace(o.run.contact_law, &o);
  }
  return out;
}

const Measurement* find(const Observables& o, const std::string& name) {
  const auto it = o.values.find(name);
  return it != o.values.end() && it->second.valid() ? &it->second : nullptr;
}

std::string pm(const Effect& e) {
  return fmt::format("{:+.3g} ± {:.2g}{}", e.value, kZ95 * e.uncertainty, e.significant() ? " *" : "");
}

}  // namespace

bool Effect::significant() const { return std::abs(value) > kZ95 * (std::isfinite(uncertainty) ? uncertainty : 0.0); }

std::vector<LawDecompositionRow> decompose_laws(const std::vector<Observables>& runs,
                                                const LawDecompositionInput& in) {
  std::vector<LawDecompositionRow> rows;
  for (const auto& [key, c] : conditions(runs, in)) {
    const auto ref = c.own.find(in.reference);
    if (ref == c.own.end()) continue;
    for (const auto& [engine, run] : c.own) {
      if (engine == in.reference) continue;
      const auto law = in.own_law.find(engine);
      if (law == in.own_law.end()) continue;
      const auto emu = c.emulated.find(law->second);
      if (emu == c.emulated.end()) continue;
      for (const auto& name : in.observables) {
        const Measurement* a = find(*run, name);
        const Measurement* r = find(*ref->second, name);
        const Measurement* m = find(*emu->second, name);
        if (!a || !r || !m) continue;
        const std::string label = fmt::format("{} (U = {:.3g} m/s)", run->run.case_name, run->run.top_velocity);
        LawDecompositionRow row{engine, law->second, label, name, *a, *r, *m, {}, {}, {}};
        row.total = difference(*a, *r);
        row.law_effect = difference(*m, *r);
        row.implementation = difference(*a, *m);
        rows.push_back(row);
      }
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
    return std::tie(x.engine, x.observable, x.case_name) < std::tie(y.engine, y.observable, y.case_name);
  });
  return rows;
}

std::string law_decomposition_markdown(const std::vector<LawDecompositionRow>& rows) {
  std::ostringstream md;
  md << "| engine | case | observable | engine − reference | law effect | implementation effect |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", r.engine, r.case_name, r.observable, pm(r.total),
                      pm(r.law_effect), pm(r.implementation));
  md << "\nEach effect with its 95 % interval (1.96 × the combined standard error); * marks one beyond it. "
        "Law effect: reference_dem under the engine's law against reference_dem under its own; "
        "implementation effect: the engine against reference_dem under the engine's law.\n";
  return md.str();
}

std::string law_decomposition_html(const std::vector<LawDecompositionRow>& rows) {
  std::ostringstream h;
  h << "<table class=\"decomposition\"><tr><th>engine</th><th>case</th><th>observable</th>"
       "<th>engine − reference</th><th>law effect</th><th>implementation effect</th></tr>\n";
  for (const auto& r : rows) {
    h << "<tr><td>" << html_escape(r.engine) << "</td><td>" << html_escape(r.case_name) << "</td><td>"
      << html_escape(r.observable) << "</td>";
    for (const Effect* e : {&r.total, &r.law_effect, &r.implementation})
      h << "<td class=\"" << (e->significant() ? "fail" : "pass") << "\">" << html_escape(pm(*e)) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

// One row per decomposition row: the law effect (circle) and the
// implementation effect (square), each over |reference value|, with its
// 95 % interval as a bar; the zero line in the middle.
std::string law_decomposition_svg(const std::vector<LawDecompositionRow>& rows) {
  const double row_h = 16.0, left = 330.0, width = 360.0, top = 24.0;
  double span = 1e-3;
  for (const auto& r : rows) {
    const double scale = std::max(std::abs(r.reference_value.value), 1e-300);
    for (const Effect* e : {&r.law_effect, &r.implementation})
      span = std::max(span, (std::abs(e->value) + kZ95 * sigma_of(*e)) / scale);
  }
  const auto x = [&](double rel) { return left + width * (0.5 + 0.5 * rel / span); };
  std::ostringstream s;
  const double height = top + row_h * static_cast<double>(rows.size()) + 24.0;
  s << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
                   "font-family=\"sans-serif\" font-size=\"11\">\n", left + width + 20, height);
  s << fmt::format("<text x=\"{:.0f}\" y=\"14\">relative effect (circle: law; square: implementation); "
                   "axis ±{:.2g}</text>\n", left, span);
  s << fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.0f}\" x2=\"{0:.1f}\" y2=\"{2:.0f}\" stroke=\"#888\"/>\n", x(0.0),
                   top - 4, height - 20);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    const double y = top + row_h * (static_cast<double>(k) + 0.5);
    const double scale = std::max(std::abs(r.reference_value.value), 1e-300);
    s << fmt::format("<text x=\"4\" y=\"{:.1f}\">{}</text>\n", y + 4,
                     html_escape(fmt::format("{} {} {}", r.engine, r.observable, r.case_name)));
    const double dy[2] = {-3.0, 3.0};
    const char* colour[2] = {"#1f77b4", "#d62728"};
    const Effect* effects[2] = {&r.law_effect, &r.implementation};
    for (int q = 0; q < 2; ++q) {
      const double v = effects[q]->value / scale, u = kZ95 * sigma_of(*effects[q]) / scale;
      s << fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\"/>\n", x(v - u),
                       y + dy[q], x(v + u), y + dy[q], colour[q]);
      if (q == 0)
        s << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n", x(v), y + dy[q], colour[q]);
      else
        s << fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"6\" height=\"6\" fill=\"{}\"/>\n", x(v) - 3,
                         y + dy[q] - 3, colour[q]);
    }
  }
  s << "</svg>\n";
  return s.str();
}

LawDecompositionSection law_decomposition_section(const std::vector<Observables>& runs,
                                                  const LawDecompositionInput& input) {
  const auto rows = decompose_laws(runs, input);
  if (rows.empty()) return {};
  const char* why =
      "Each difference between an engine and reference_dem splits into the <b>law effect</b> (reference_dem "
      "under the engine's contact law against reference_dem under its own) and the <b>implementation "
      "effect</b> (the engine against reference_dem under the engine's law), paired by the runs' conditions "
      "(docs/contact_laws.md). Healthy runs only.";
  LawDecompositionSection out;
  out.rows = rows.size();
  out.html = std::string("<h3 id=\"law-decomposition\">Law or implementation?</h3>\n<p>") + why + "</p>\n" +
             law_decomposition_svg(rows) + law_decomposition_html(rows);
  out.markdown = "### Law or implementation?\n\n" + law_decomposition_markdown(rows) + "\n";
  return out;
}

}  // namespace dembench::validation
