// Campaign expansion: base case + sweeps -> one Case per job. Overrides are
// applied to the base's TOML table and the result re-serialised, so each job
// is an ordinary case file (hashable, storable, re-parsable) and every rule
// of the case schema applies to it unchanged.
#include "dembench/campaign.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <fstream>
#include <sstream>

#include "case_reader.hpp"

namespace dembench {

namespace {

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::string read_text(const std::filesystem::path& p, const std::string& what) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw CaseError({{p.string(), 0, "", fmt::format("the {} could not be opened (does it exist?).", what)}});
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_key(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

void set_path(toml::table& root, const std::string& dotted, const toml::node& value) {
  const auto parts = split_key(dotted);
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto* next = t->get(parts[i]);
    if (next == nullptr || !next->is_table()) {
      t->insert_or_assign(parts[i], toml::table{});
      next = t->get(parts[i]);
    }
    t = next->as_table();
  }
  value.visit([&](const auto& v) { t->insert_or_assign(parts.back(), v); });
}

std::string value_text(const toml::node& n) {
  std::stringstream ss;
  n.visit([&](const auto& v) { ss << toml::toml_formatter(v); });
  return ss.str();
}

struct Axis {
  std::string key;
  const toml::array* values;
};

}  // namespace

bool is_campaign_file(const std::filesystem::path& file) {
  try {
    const auto t = toml::parse_file(file.string());
    return t.contains("campaign");
  } catch (const toml::parse_error&) {
    return false;
  }
}

Campaign load_campaign(const std::filesystem::path& file) {
  detail::ParseContext ctx;
  ctx.file = file.string();
  const std::string text = read_text(file, "campaign file");
  toml::table root_table;
  try {
    root_table = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw CaseError({{file.string(), static_cast<int>(e.source().begin.line), "",
                      fmt::format("this is not valid TOML: {}.", e.description())}});
  }
  Campaign camp;
  camp.source_path = file;
  detail::Section root(ctx, &root_table, "", 1);
  {
    const toml::table* t = root.table("campaign", true);
    detail::Section s(ctx, t, "campaign", t != nullptr ? line_of(*t) : 1);
    camp.name = s.string("name", true).value_or("");
    camp.description = s.string("description", false).value_or("");
    const auto base = s.string("base", true);
    if (base) camp.base_case = file.parent_path() / *base;
    s.finish();
  }
  root.known("sweep");
  const toml::array* sweeps = root_table["sweep"].as_array();
  if (sweeps == nullptr || sweeps->empty())
    ctx.add(1, "sweep", "a campaign needs at least one [[sweep]] table.");
  root.finish();
  if (!ctx.issues.empty()) throw CaseError(std::move(ctx.issues));

  const std::string base_text = read_text(camp.base_case, "base case named by campaign.base");
  // Parse the base on its own first, so its errors name the base file.
  const Case base_case = parse_case(base_text, camp.base_case.string());
  toml::table base_table = toml::parse(base_text, camp.base_case.string());

  std::set<std::string> job_names;
  for (std::size_t si = 0; si < sweeps->size(); ++si) {
    const toml::table* st = sweeps->get(si)->as_table();
    if (st == nullptr) {
      ctx.add(line_of(*sweeps->get(si)), fmt::format("sweep[{}]", si), "each [[sweep]] must be a table.");
      continue;
    }
    detail::Section s(ctx, st, fmt::format("sweep[{}]", si), line_of(*st));
    const std::string sweep_name = s.string("name", true).value_or(fmt::format("sweep{}", si));
    const toml::table* vary = s.table("vary", false);
    const toml::table* set = s.table("set", false);
    s.finish();
    std::vector<Axis> axes;
    if (vary != nullptr)
      for (const auto& [k, v] : *vary) {
        const auto* arr = v.as_array();
        if (arr == nullptr || arr->empty()) {
          ctx.add(line_of(v), fmt::format("sweep.{}.vary.{}", sweep_name, k.str()),
                  "must be a non-empty array of the values to sweep.");
          continue;
        }
        axes.push_back({std::string(k.str()), arr});
      }
    std::size_t total = 1;
    for (const auto& a : axes) total *= a.values->size();
    for (std::size_t j = 0; j < total; ++j) {
      toml::table t = base_table;
      CampaignJob job;
      job.sweep = sweep_name;
      if (set != nullptr)
        for (const auto& [k, v] : *set) {
          set_path(t, std::string(k.str()), v);
          job.overrides.emplace_back(std::string(k.str()), value_text(v));
        }
      std::size_t rest = j;
      for (auto it = axes.rbegin(); it != axes.rend(); ++it) {
        const std::size_t n = it->values->size();
        const toml::node& v = *it->values->get(rest % n);
        rest /= n;
        set_path(t, it->key, v);
        job.overrides.emplace_back(it->key, value_text(v));
      }
      job.name = fmt::format("{}-{:03d}", sweep_name, j);
      if (!job_names.insert(job.name).second)
        ctx.add(line_of(*st), fmt::format("sweep[{}].name", si), fmt::format("the job name '{}' repeats; sweep names must be unique.", job.name));
      set_path(t, "case.name", toml::value<std::string>(base_case.name + "-" + job.name));
      std::stringstream ss;
      ss << "# Generated by dembench from campaign " << file.filename().string() << ", job " << job.name << "\n";
      ss << toml::toml_formatter(t) << "\n";
      try {
        job.spec = parse_case(ss.str(), fmt::format("{} (job {})", file.string(), job.name));
      } catch (const CaseError& e) {
        for (auto issue : e.issues()) ctx.issues.push_back(issue);
        continue;
      }
      camp.jobs.push_back(std::move(job));
    }
  }
  if (!ctx.issues.empty()) throw CaseError(std::move(ctx.issues));
  return camp;
}

}  // namespace dembench
