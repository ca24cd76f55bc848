// The report's first screen as files beside the page: summary.md (the
// claims × engines matrix and the agreement matrix as Markdown tables, for a
// terminal, a CI log or a closing note) and summary.json (the same verdicts,
// values and intervals for programs; schema "dembench-report-summary").
#include <fmt/format.h>

#include "report_parts.hpp"

namespace dembench::validation::report_detail {
using nlohmann::json;

namespace {

constexpr const char* kSummarySchema = "dembench-report-summary";
constexpr int kSummarySchemaMajor = 1;
constexpr int kSummarySchemaMinor = 0;

json excluded_json(const SuiteResult& suite) {
  json out = json::array();
  for (const auto* x : suite.excluded())
    out.push_back({{"engine", x->engine}, {"case", x->case_name}, {"source", x->source},
                   {"reasons", x->reasons}});
  return out;
}

}  // namespace

std::string summary_markdown(const SummaryInput& in) {
  const ReportOutcome& r = in.outcome;
  std::string md = fmt::format(
      "# Which claims hold on which engine\n\n"
      "{} run(s) under `{}`, {} excluded as unhealthy or not judged; {} passed, {} failed, {} "
      "inconclusive. Each cell: verdict, value and its 95 % interval (for a claim checked at "
      "several I: the first I with that verdict, and how many pass). Generated {}; full "
      "report `{}`.\n\n",
      r.runs, in.dir.string(), r.excluded, r.passed, r.failed, r.inconclusive, in.generated_utc,
      r.html.string());
  md += matrix_markdown(claim_matrix(in.suite));
  md += "\n## Cross-engine agreement\n\nCells: verdict, cases that agree / cases both engines "
        "ran healthily.\n\n";
  md += agreement_markdown(in.suite);
  return md;
}

json summary_json(const SummaryInput& in) {
  const ReportOutcome& r = in.outcome;
  json j = matrix_json(claim_matrix(in.suite));
  j["schema"] = kSummarySchema;
  j["schema_version"] = {kSummarySchemaMajor, kSummarySchemaMinor};
  j["generated_utc"] = in.generated_utc;
  j["dir"] = in.dir.string();
  j["report"] = r.html.string();
  j["runs"] = r.runs;
  j["excluded"] = r.excluded;
  j["excluded_runs"] = excluded_json(in.suite);
  j["totals"] = {{"passed", r.passed}, {"failed", r.failed}, {"inconclusive", r.inconclusive}};
  j["claims_failed"] = r.claims_failed();
  j["agreement"] = agreement_json(in.suite);
  return j;
}

}  // namespace dembench::validation::report_detail
