#include "dembench/validation/criteria.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "dembench/error.hpp"

namespace dembench::validation {
namespace {

void flatten(const toml::table& t, const std::string& prefix, Criterion& c,
             const std::string& label) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* s = node.as_string()) {
      const std::string v = s->get();
      if (key == "title") c.title = v;
      else if (key == "reproduces") c.reproduces = v;
      else if (key == "measure") c.measure = v;
    } else if (const auto* i = node.as_integer()) {
      c.numbers[key] = static_cast<double>(i->get());
    } else if (const auto* f = node.as_floating_point()) {
      c.numbers[key] = f->get();
    } else if (const auto* a = node.as_array()) {
      std::vector<double> nums;
      std::vector<std::string> strs;
      for (const auto& e : *a) {
        if (const auto* es = e.as_string()) strs.push_back(es->get());
        else if (auto ev = e.value<double>()) nums.push_back(*ev);
        else
          throw Error(fmt::format("{}: [{}] key '{}' mixes types; use numbers or strings only.",
                                  label, c.id, key));
      }
      if (!strs.empty() && !nums.empty())
        throw Error(fmt::format("{}: [{}] key '{}' mixes numbers and strings.", label, c.id, key));
      if (!strs.empty()) c.string_lists[key] = strs;
      else c.number_lists[key] = nums;
    } else if (const auto* sub = node.as_table()) {
      flatten(*sub, key, c, label);
    }
  }
}

}  // namespace

double Criterion::number(const std::string& key) const {
  const auto it = numbers.find(key);
  if (it == numbers.end())
    throw Error(fmt::format("Criterion [{}] has no numeric key '{}'.", id, key));
  return it->second;
}

double Criterion::number_or(const std::string& key, double fallback) const {
  const auto it = numbers.find(key);
  return it == numbers.end() ? fallback : it->second;
}

const Criterion& Criteria::at(const std::string& id) const {
  const auto it = items.find(id);
  if (it == items.end())
    throw Error(fmt::format("The criteria file {} has no table [{}].", source.string(), id));
  return it->second;
}

Criteria parse_criteria(const std::string& text, const std::string& label) {
  Criteria out;
  out.source = label;
  toml::table root;
  try {
    root = toml::parse(text, label);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw Error(fmt::format("{}:{}:{}: {}", label, b.line, b.column, e.description()));
  }
  for (const auto& [k, node] : root) {
    const auto* t = node.as_table();
    if (t == nullptr)
      throw Error(fmt::format("{}: top-level key '{}' must be a table (one per criterion).", label,
                              k.str()));
    Criterion c;
    c.id = std::string(k.str());
    flatten(*t, "", c, label);
    if (c.reproduces.empty())
      throw Error(fmt::format("{}: criterion [{}] must say what it reproduces (key 'reproduces').",
                              label, c.id));
    out.items[c.id] = std::move(c);
  }
  return out;
}

Criteria load_criteria(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("Cannot open the criteria file {}.", file.string()));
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
