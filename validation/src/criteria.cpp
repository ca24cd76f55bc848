// The paper's criteria file, read through the suite's one typed TOML reader
// against a schema: every criterion the checks use, every key each of them
// reads, all required. A misspelt or unknown key, a missing one, or a value
// of the wrong kind is an error naming the file, the line and the key, so no
// check ever falls back to a default the file did not state.
#include "dembench/validation/criteria.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/toml_reader.hpp"

namespace dembench::validation {
namespace {

using toml_reader::ParseContext;
using toml_reader::Section;

enum class Kind { number, numbers, strings, number_table };

struct KeySpec {
  const char* key;
  Kind kind;
};

using Schema = std::map<std::string, std::vector<KeySpec>>;

// What each check reads (validation/src/check_*.cpp, agreement.cpp).
const Schema& schema() {
  static const Schema s{
      {"i_collapse", {{"max_ratio", Kind::number}, {"min_runs_per_density", Kind::number}, {"bootstrap", Kind::number}}},
      {"density_linear",
       {{"target_inertia", Kind::numbers}, {"min_densities", Kind::number}, {"max_intercept_fraction", Kind::number},
        {"max_curvature", Kind::number}}},
      {"traditional_exponent", {{"min", Kind::number}, {"max", Kind::number}, {"tolerance", Kind::number}}},
      {"density_collapse",
       {{"max_ratio", Kind::number}, {"min_densities", Kind::number}, {"min_runs", Kind::number},
        {"bootstrap", Kind::number}}},
      {"transition_exponent_low", {{"expected", Kind::number}, {"tolerance", Kind::number}, {"bootstrap", Kind::number}}},
      {"transition_exponent_high", {{"expected", Kind::number}, {"tolerance", Kind::number}}},
      {"transition_breakpoint",
       {{"expected", Kind::number}, {"factor", Kind::number}, {"min_distinct_per_side", Kind::number},
        {"distinct_relative_tolerance", Kind::number}}},
      {"mu_saturation", {{"max_slope_above", Kind::number}, {"bootstrap", Kind::number}}},
      {"phi_at_breakpoint", {{"expected", Kind::number}, {"tolerance", Kind::number}}},
      {"beta",
       {{"expected", Kind::number}, {"tolerance", Kind::number}, {"min_runs", Kind::number},
        {"sinking_sigma", Kind::number}, {"max_curvature", Kind::number}}},
      {"agreement",
       {{"sigma", Kind::number}, {"min_fraction", Kind::number}, {"outlier_sigma", Kind::number},
        {"observables", Kind::strings}, {"relative_tolerance", Kind::number_table}}},
  };
  return s;
}

std::set<std::string> criterion_names() {
  std::set<std::string> out;
  for (const auto& [id, keys] : schema()) out.insert(id);
  return out;
}

void read_number_table(ParseContext& ctx, Section& parent, const std::string& key, Criterion& c) {
  const toml::table* t = parent.table(key, true);
  Section s(ctx, t, parent.full(key), t != nullptr ? toml_reader::line_of(*t) : parent.line());
  if (t != nullptr)
    for (const auto& [name, node] : *t) {
      const std::string k(name.str());
      if (auto v = s.number(k, true)) c.numbers[key + "." + k] = *v;
    }
  s.finish();
}

Criterion read_criterion(ParseContext& ctx, const std::string& id, const toml::table& t) {
  Criterion c;
  c.id = id;
  Section s(ctx, &t, id, toml_reader::line_of(t));
  c.title = s.string("title", true).value_or("");
  c.reproduces = s.string("reproduces", true).value_or("");
  c.measure = s.string("measure", true).value_or("");
  for (const KeySpec& k : schema().at(id)) {
    switch (k.kind) {
      case Kind::number:
        if (auto v = s.number(k.key, true)) c.numbers[k.key] = *v;
        break;
      case Kind::numbers:
        if (auto v = s.numbers(k.key, true)) c.number_lists[k.key] = *v;
        break;
      case Kind::strings:
        if (auto v = s.strings(k.key, true)) c.string_lists[k.key] = *v;
        break;
      case Kind::number_table:
        read_number_table(ctx, s, k.key, c);
        break;
    }
  }
  s.finish();
  // Every observable the engines are compared on needs its relative tolerance.
  if (const auto it = c.string_lists.find("observables"); it != c.string_lists.end())
    for (const auto& name : it->second)
      if (c.numbers.count("relative_tolerance." + name) == 0 && ctx.issues.empty())
        ctx.add(ctx.line_of(id + ".observables"), id + ".relative_tolerance." + name,
                fmt::format("is required: '{}' is listed in {}.observables.", name, id));
  return c;
}

}  // namespace

double Criterion::number(const std::string& key) const {
  const auto it = numbers.find(key);
  if (it == numbers.end()) throw Error(fmt::format("Criterion [{}] has no numeric key '{}'.", id, key));
  return it->second;
}

const std::vector<double>& Criterion::number_list(const std::string& key) const {
  const auto it = number_lists.find(key);
  if (it == number_lists.end()) throw Error(fmt::format("Criterion [{}] has no list of numbers '{}'.", id, key));
  return it->second;
}

const std::vector<std::string>& Criterion::string_list(const std::string& key) const {
  const auto it = string_lists.find(key);
  if (it == string_lists.end()) throw Error(fmt::format("Criterion [{}] has no list of strings '{}'.", id, key));
  return it->second;
}

const Criterion& Criteria::at(const std::string& id) const {
  const auto it = items.find(id);
  if (it == items.end()) throw Error(fmt::format("The criteria file {} has no table [{}].", source.string(), id));
  return it->second;
}

Criteria parse_criteria(const std::string& text, const std::string& label) {
  const toml::table root_table = toml_reader::parse_text(text, label);
  ParseContext ctx;
  ctx.file = label;
  Criteria out;
  out.source = label;
  Section root(ctx, &root_table, "", 1);
  for (const auto& [id, table] : root.subtables()) {
    if (schema().count(id) == 0) {
      const auto near = toml_reader::closest(id, criterion_names());
      ctx.add(toml_reader::line_of(*table), id,
              near.empty() ? std::string("is not a criterion the checks know.")
                           : fmt::format("is not a criterion the checks know; did you mean '{}'?", near));
      continue;
    }
    out.items[id] = read_criterion(ctx, id, *table);
  }
  for (const auto& [id, keys] : schema())
    if (out.items.count(id) == 0 && ctx.issues.empty())
      ctx.add(0, id, fmt::format("the criterion [{}] is required but missing.", id));
  toml_reader::throw_if_issues(ctx);
  return out;
}

Criteria load_criteria(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError({{file.string(), 0, "", "cannot be opened for reading."}});
  std::ostringstream s;
  s << in.rdbuf();
  Criteria c = parse_criteria(s.str(), file.string());
  c.source = file;
  return c;
}

std::filesystem::path default_criteria_path() {
  return std::filesystem::path(DEMBENCH_VALIDATION_DIR) / "criteria.toml";
}

}  // namespace dembench::validation
