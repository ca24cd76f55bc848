// The per-engine details, collapsed by default below the figures: each
// engine's full check table (every scope, interval, accepted range and
// reason) and its runs' pictures. Runs without pictures are named with the
// reason in one note, so a campaign whose trajectories were removed still
// gives a readable page.
#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "report_parts.hpp"

namespace dembench::validation::report_detail {
namespace {

const std::map<std::string, std::string>& picture_captions() {
  static const std::map<std::string, std::string> c{
      {"side", "side view (x–y) at the start and the end of production; bed grey, intruders red "
               "(drawn larger), walls dark"},
      {"heights", "intruder heights in the bed's frame against strain; the window the "
                  "extractor used shaded, its v_s as the dashed line"},
      {"profile", "time-averaged v_x per 1 d bin over the window, with the extractor's shear "
                  "rate fitted to the central region (shaded: excluded near the walls)"}};
  return c;
}

std::string picture_block(const Observables& o, const RunPicture& pic,
                          const std::map<std::string, std::string>& figures) {
  std::ostringstream h;
  h << "<div class=run id=\"" << html_escape(pic.name) << "\"><b>" << html_escape(o.run.case_name)
    << "</b> <span class=note>" << html_escape(pic.trajectory.string()) << "</span><br>\n";
  for (const char* kind : kRunPictureKinds) {
    const std::string key = pic.name + "-" + kind;
    const auto it = figures.find(key);
    const std::string& caption = picture_captions().at(kind);
    if (it == figures.end()) {
      h << "<span class=note>(" << kind << ": the plotting script drew no picture)</span>\n";
      continue;
    }
    h << "<img class=pic alt=\"" << html_escape(key) << "\" title=\"" << html_escape(caption)
      << "\" src=\"data:image/png;base64," << it->second << "\">\n";
  }
  h << "</div>\n";
  return h.str();
}

// Each of an engine's runs, in input order: the healthy ones and the excluded.
std::vector<std::size_t> engine_runs(const EngineAnalysis& ea) {
  std::vector<std::size_t> idx = ea.runs;
  for (const auto& x : ea.excluded) idx.push_back(x.run);
  std::sort(idx.begin(), idx.end());
  return idx;
}

std::string pictures_html(const EngineAnalysis& ea, const std::vector<Observables>& runs,
                          const std::vector<RunPicture>& pictures,
                          const std::map<std::string, std::string>& figures,
                          const std::string& figures_note) {
  std::ostringstream h;
  h << "<h4>Runs</h4>\n";
  if (!figures_note.empty()) {
    h << "<p class=note>No pictures: " << html_escape(figures_note) << "</p>\n";
    return h.str();
  }
  std::vector<std::string> without;
  for (std::size_t i : engine_runs(ea)) {
    if (i >= pictures.size()) continue;  // locate_trajectories gives one per run, in order
    const RunPicture& pic = pictures[i];
    if (!pic.missing.empty()) {
      without.push_back(runs[i].run.case_name + ": " + pic.missing);
      continue;
    }
    h << picture_block(runs[i], pic, figures);
  }
  if (!without.empty()) {
    h << fmt::format("<p class=note>No pictures for {} run(s):</p>\n<ul class=note>",
                     without.size());
    for (const auto& w : without) h << "<li>" << html_escape(w) << "</li>";
    h << "</ul>\n";
  }
  return h.str();
}

std::string engine_summary(const EngineAnalysis& ea) {
  std::size_t pass = 0, fail = 0, inc = 0;
  for (const auto& c : ea.checks) {
    if (c.status == CheckStatus::pass) ++pass;
    else if (c.status == CheckStatus::fail) ++fail;
    else ++inc;
  }
  return fmt::format("{} healthy run(s) used, {} excluded; checks: {} pass, {} fail, {} inconclusive",
                     ea.runs.size(), ea.excluded.size(), pass, fail, inc);
}

}  // namespace

std::string engine_details_html(const SuiteResult& suite, const std::vector<Observables>& runs,
                                const std::vector<RunPicture>& pictures,
                                const std::map<std::string, std::string>& figures,
                                const std::string& figures_note) {
  std::ostringstream h;
  h << "<h2 id=engine-details>Per-engine details</h2>\n"
    << "<p class=note>Every check with its scope, interval, accepted range and reason, and "
       "each run's pictures. Click an engine to open it.</p>\n";
  for (const auto& ea : suite.engines) {
    h << "<details class=engine id=\"engine-" << html_escape(ea.engine) << "\"><summary><b>"
      << html_escape(ea.engine) << "</b>: " << html_escape(engine_summary(ea)) << "</summary>\n";
    std::vector<const CheckResult*> cs;
    for (const auto& c : ea.checks) cs.push_back(&c);
    h << check_rows(cs, false);
    h << pictures_html(ea, runs, pictures, figures, figures_note);
    h << "</details>\n";
  }
  return h.str();
}

}  // namespace dembench::validation::report_detail
