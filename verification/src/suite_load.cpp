// Reading criteria.toml and expanding each test into its collision cases.
#include <fmt/format.h>
#include <toml++/toml.h>

#include "dembench/campaign.hpp"
#include "dembench/error.hpp"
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

[[noreturn]] void fail(const fs::path& file, const toml::node* node, const std::string& key,
                       const std::string& message) {
  const int line = node != nullptr ? static_cast<int>(node->source().begin.line) : 0;
  throw CaseError({{file.string(), line, key, message}});
}

std::string need_string(const fs::path& file, const toml::table& t, const std::string& key,
                        const std::string& where) {
  const auto v = t[key].value<std::string>();
  if (!v) fail(file, &t, where + "." + key, "is required and must be a string.");
  return *v;
}

double need_number(const fs::path& file, const toml::table& t, const std::string& key,
                   const std::string& where) {
  const auto v = t[key].value<double>();
  if (!v || *v < 0) fail(file, &t, where + "." + key, "is required and must be a number >= 0.");
  return *v;
}

}  // namespace

Suite load_suite(const fs::path& criteria_file, const fs::path& project_root) {
  toml::table root;
  try {
    root = toml::parse_file(criteria_file.string());
  } catch (const toml::parse_error& e) {
    throw CaseError({{criteria_file.string(), static_cast<int>(e.source().begin.line), "",
                      std::string(e.description())}});
  }
  Suite s;
  s.file = criteria_file;
  const toml::array* tests = root["test"].as_array();
  if (tests == nullptr || tests->empty()) fail(criteria_file, &root, "test", "needs at least one [[test]] table.");
  for (const auto& node : *tests) {
    const toml::table* t = node.as_table();
    if (t == nullptr) fail(criteria_file, &node, "test", "must be an array of tables.");
    TestSpec spec;
    spec.number = static_cast<int>(need_number(criteria_file, *t, "number", "test"));
    const std::string where = fmt::format("test[{}]", spec.number);
    spec.title = need_string(criteria_file, *t, "title", where);
    spec.sweep = (*t)["sweep"].value_or(std::string{});
    if (!spec.sweep.empty() && spec.sweep != "restitution" && spec.sweep != "incidence")
      fail(criteria_file, t, where + ".sweep", "must be \"restitution\" or \"incidence\".");
    const toml::array* files = (*t)["files"].as_array();
    if (files == nullptr || files->empty()) fail(criteria_file, t, where + ".files", "must list at least one case file.");
    for (const auto& f : *files) {
      const auto p = f.value<std::string>();
      if (!p) fail(criteria_file, &f, where + ".files", "must be strings.");
      const fs::path full = project_root / *p;
      if (!fs::exists(full)) fail(criteria_file, &f, where + ".files", fmt::format("names '{}', which does not exist.", full.string()));
      spec.files.push_back(full);
    }
    s.tests.push_back(std::move(spec));
  }
  const toml::array* criteria = root["criterion"].as_array();
  if (criteria == nullptr || criteria->empty()) fail(criteria_file, &root, "criterion", "needs at least one [[criterion]] table.");
  static const std::vector<std::string> quantities{
      "max_overlap", "max_force", "contact_time", "restitution", "tangential_velocity", "spin", "coulomb_impulse_ratio",
      "contact_time_ratio_to_reference", "tangential_velocity_vs_reference", "spin_vs_reference"};
  for (const auto& node : *criteria) {
    const toml::table* t = node.as_table();
    if (t == nullptr) fail(criteria_file, &node, "criterion", "must be an array of tables.");
    Criterion c;
    c.name = need_string(criteria_file, *t, "name", "criterion");
    const std::string where = "criterion." + c.name;
    c.quantity = need_string(criteria_file, *t, "quantity", where);
    if (std::find(quantities.begin(), quantities.end(), c.quantity) == quantities.end())
      fail(criteria_file, t, where + ".quantity", fmt::format("'{}' is not a known quantity.", c.quantity));
    c.error = need_string(criteria_file, *t, "error", where);
    if (c.error != "relative" && c.error != "maw") fail(criteria_file, t, where + ".error", "must be \"relative\" or \"maw\".");
    c.applies = need_string(criteria_file, *t, "applies", where);
    if (c.applies != "all" && c.applies != "sliding" && c.applies != "sticking")
      fail(criteria_file, t, where + ".applies", "must be \"all\", \"sliding\" or \"sticking\".");
    c.tolerance = need_number(criteria_file, *t, "tolerance", where);
    c.source = need_string(criteria_file, *t, "source", where);
    if (const toml::array* nums = (*t)["tests"].as_array())
      for (const auto& n : *nums) c.tests.push_back(static_cast<int>(n.value_or(0)));
    if (c.tests.empty()) fail(criteria_file, t, where + ".tests", "must list the test numbers it applies to.");
    if (const toml::table* eng = (*t)["engine"].as_table())
      for (const auto& [name, sub] : *eng) {
        const toml::table* et = sub.as_table();
        if (et == nullptr) fail(criteria_file, &sub, where + ".engine", "must hold one table per engine.");
        const std::string ew = where + ".engine." + std::string(name.str());
        c.engine[std::string(name.str())] = {need_number(criteria_file, *et, "tolerance", ew),
                                             need_string(criteria_file, *et, "note", ew)};
      }
    s.criteria.push_back(std::move(c));
  }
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
