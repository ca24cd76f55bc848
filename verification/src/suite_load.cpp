// Reading criteria.toml (through the suite's one typed TOML reader, so an
// unknown or misspelt key is an error naming its file and line) and
// expanding each test into its collision cases.
#include <algorithm>

#include <fmt/format.h>

#include "dembench/campaign.hpp"
#include "dembench/error.hpp"
#include "dembench/toml_reader.hpp"
#include "dembench/verification/suite.hpp"

namespace fs = std::filesystem;

namespace dembench::verification {

double Criterion::tolerance_for(const std::string& engine_name) const {
  const auto it = engine.find(engine_name);
  return it == engine.end() ? tolerance : it->second.tolerance;
}

std::string Criterion::note_for(const std::string& engine_name) const {
  const auto it = engine.find(engine_name);
  return it == engine.end() ? std::string{} : it->second.note;
}

namespace {

using toml_reader::non_negative;
using toml_reader::ParseContext;
using toml_reader::Section;

const std::vector<std::string> kQuantities{
    "max_overlap", "max_force", "contact_time", "restitution", "tangential_velocity", "spin",
    "coulomb_impulse_ratio", "contact_time_ratio_to_reference", "tangential_velocity_vs_reference",
    "spin_vs_reference"};

TestSpec read_test(ParseContext& ctx, const toml::table& t, const fs::path& project_root) {
  Section s(ctx, &t, "test", toml_reader::line_of(t));
  TestSpec spec;
  spec.number = static_cast<int>(s.integer("number", true, toml_reader::at_least(1)).value_or(0));
  spec.title = s.string("title", true).value_or("");
  spec.sweep = s.string("sweep", false, {"restitution", "incidence"}).value_or("");
  for (const auto& p : s.strings("files", true).value_or(std::vector<std::string>{})) {
    const fs::path full = project_root / p;
    if (!fs::exists(full))
      ctx.add(ctx.line_of("test.files"), s.full("files"), fmt::format("names '{}', which does not exist.", full.string()));
    spec.files.push_back(full);
  }
  s.finish();
  return spec;
}

std::map<std::string, EngineOverride> read_overrides(ParseContext& ctx, Section& parent) {
  std::map<std::string, EngineOverride> out;
  const toml::table* engines = parent.table("engine", false);
  Section es(ctx, engines, parent.full("engine"), engines != nullptr ? toml_reader::line_of(*engines) : parent.line());
  for (const auto& [name, table] : es.subtables()) {
    Section e(ctx, table, es.full(name), toml_reader::line_of(*table));
    out[name] = {e.number("tolerance", true, non_negative()).value_or(0.0), e.string("note", true).value_or("")};
    e.finish();
  }
  es.finish();
  return out;
}

Criterion read_criterion(ParseContext& ctx, const toml::table& t) {
  Criterion c;
  Section s(ctx, &t, "criterion", toml_reader::line_of(t));
  c.name = s.string("name", true).value_or("");
  c.quantity = s.string("quantity", true, kQuantities).value_or("");
  c.error = s.string("error", true, {"relative", "maw"}).value_or("");
  c.applies = s.string("applies", true, {"all", "sliding", "sticking"}).value_or("");
  c.tolerance = s.number("tolerance", true, non_negative()).value_or(0.0);
  c.source = s.string("source", true).value_or("");
  for (const long long n : s.integers("tests", true).value_or(std::vector<long long>{}))
    c.tests.push_back(static_cast<int>(n));
  c.engine = read_overrides(ctx, s);
  s.finish();
  return c;
}

}  // namespace

Suite load_suite(const fs::path& criteria_file, const fs::path& project_root) {
  const toml::table root_table = toml_reader::parse_file(criteria_file);
  ParseContext ctx;
  ctx.file = criteria_file.string();
  Section root(ctx, &root_table, "", 1);
  Suite s;
  s.file = criteria_file;
  for (const toml::table* t : root.tables("test", true)) s.tests.push_back(read_test(ctx, *t, project_root));
  for (const toml::table* t : root.tables("criterion", true)) s.criteria.push_back(read_criterion(ctx, *t));
  root.finish();
  toml_reader::throw_if_issues(ctx);
  return s;
}

std::vector<Job> expand_jobs(const TestSpec& test) {
  std::vector<Job> jobs;
  for (const auto& file : test.files) {
    if (is_campaign_file(file)) {
      const Campaign camp = load_campaign(file);
      for (const auto& j : camp.jobs) jobs.push_back({test.number, j.name, j.spec});
    } else {
      Case c = load_case(file);
      jobs.push_back({test.number, file.stem().string(), std::move(c)});
    }
  }
  for (const auto& j : jobs)
    if (j.spec.kind != CaseKind::collision)
      throw CaseError({{j.spec.source_path.string(), 0, "case.kind",
                        fmt::format("test {} needs collision cases, but '{}' is not one.", test.number, j.spec.name)}});
  return jobs;
}

}  // namespace dembench::verification
