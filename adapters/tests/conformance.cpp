#include "conformance.hpp"

#include <filesystem>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/toml_reader.hpp"
#include "engine_cell.hpp"

namespace dembench::enginetest {
namespace {

using toml_reader::ParseContext;
using toml_reader::Section;

struct Entry {
  double value = 0.0;
  std::string checks;
  std::map<std::string, std::pair<double, std::string>> engine;  // value, reason
};

using Table = std::map<std::string, Entry>;  // "group.name"

// Every tolerance the suite reads: a name the file lacks, or one it has but
// no test reads (a typo), is an error at load.
const std::map<std::string, std::vector<std::string>>& names() {
  static const std::map<std::string, std::vector<std::string>> n{
      {"shear", {"profile_r2", "slope_min", "slope_max", "load", "sink"}},
      {"collision",
       {"momentum", "restitution", "elastic_contact_time", "elastic_overlap", "damped_contact_time_min",
        "damped_contact_time_max", "damped_overlap_min", "damped_overlap_max", "same_law_velocity",
        "same_law_steps"}},
  };
  return n;
}

Entry read_entry(ParseContext& ctx, const std::string& key, const toml::table& t) {
  Section s(ctx, &t, key, toml_reader::line_of(t));
  Entry e;
  e.value = s.number("tolerance", true).value_or(0.0);
  e.checks = s.string("checks", true).value_or("");
  const toml::table* engines = s.table("engine", false);
  Section es(ctx, engines, s.full("engine"), engines != nullptr ? toml_reader::line_of(*engines) : s.line());
  for (const auto& [name, table] : es.subtables()) {
    Section o(ctx, table, es.full(name), toml_reader::line_of(*table));
    e.engine[name] = {o.number("tolerance", true).value_or(0.0), o.string("reason", true).value_or("")};
    o.finish();
  }
  es.finish();
  s.finish();
  return e;
}

Table load() {
  const auto file = data_root() / "adapters" / "tests" / "data" / "conformance.toml";
  const toml::table root_table = toml_reader::parse_file(file);
  ParseContext ctx;
  ctx.file = file.string();
  Section root(ctx, &root_table, "", 1);
  Table out;
  for (const auto& [group, group_names] : names()) {
    const toml::table* g = root.table(group, true);
    Section gs(ctx, g, group, g != nullptr ? toml_reader::line_of(*g) : 1);
    for (const auto& name : group_names)
      if (const toml::table* t = gs.table(name, true)) out[gs.full(name)] = read_entry(ctx, gs.full(name), *t);
    gs.finish();
  }
  root.finish();
  toml_reader::throw_if_issues(ctx);
  return out;
}

const Entry& entry(const std::string& group, const std::string& name) {
  static const Table table = load();
  const auto it = table.find(group + "." + name);
  if (it == table.end())
    throw Error(fmt::format("adapters/tests/data/conformance.toml has no tolerance [{}.{}].", group, name));
  return it->second;
}

}  // namespace

double tolerance(const std::string& group, const std::string& name, const std::string& engine) {
  const Entry& e = entry(group, name);
  const auto it = e.engine.find(engine);
  return it == e.engine.end() ? e.value : it->second.first;
}

std::string rationale(const std::string& group, const std::string& name, const std::string& engine) {
  const Entry& e = entry(group, name);
  const auto it = e.engine.find(engine);
  return it == e.engine.end() ? e.checks : fmt::format("{} [{}: {}]", e.checks, engine, it->second.second);
}

}  // namespace dembench::enginetest
