#include "dembench/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace dembench::toml_reader {

Rule positive() { return {[](double v) { return v > 0.0; }, "must be positive"}; }
Rule non_negative() { return {[](double v) { return v >= 0.0; }, "must not be negative"}; }
Rule in_open_closed(double lo, double hi) {
  return {[lo, hi](double v) { return v > lo && v <= hi; },
          fmt::format("must lie in ({}, {}]", lo, hi)};
}
Rule in_open(double lo, double hi) {
  return {[lo, hi](double v) { return v > lo && v < hi; },
          fmt::format("must lie in ({}, {})", lo, hi)};
}
Rule in_closed(double lo, double hi) {
  return {[lo, hi](double v) { return v >= lo && v <= hi; }, fmt::format("must lie in [{}, {}]", lo, hi)};
}
Rule at_least(double lo) {
  return {[lo](double v) { return v >= lo; }, fmt::format("must be at least {}", lo)};
}

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}
}  // namespace

std::string closest(const std::string& key, const std::set<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const auto d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Suggest only plausible typos, not arbitrary keys.
  if (best_d == std::string::npos || best_d > std::max<std::size_t>(2, key.size() / 2)) return {};
  return best;
}

Section::Section(ParseContext& ctx, const toml::table* table, std::string prefix, int line)
    : ctx_(ctx), table_(table), prefix_(std::move(prefix)), line_(line) {}

std::string Section::full(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

const toml::node* Section::get(const std::string& key) {
  known_.insert(key);
  if (table_ == nullptr) return nullptr;
  const toml::node* n = table_->get(key);
  if (n != nullptr) ctx_.lines[full(key)] = line_of(*n);
  return n;
}

void Section::wrong_type(const std::string& key, const toml::node& n, const char* expected) {
  ctx_.add(line_of(n), full(key), fmt::format("expected {}, found {}.", expected, type_name(n)));
}

std::optional<double> Section::number(const std::string& key, bool required,
                                      std::optional<Rule> rule) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), "is required but missing.");
    return std::nullopt;
  }
  double v = 0.0;
  if (auto f = n->value_exact<double>()) {
    v = *f;
  } else if (auto i = n->value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    wrong_type(key, *n, "a number");
    return std::nullopt;
  }
  // TOML has inf and nan literals; no quantity of the suite may be either.
  if (!std::isfinite(v)) {
    ctx_.add(line_of(*n), full(key), fmt::format("{} must be a finite number, but it is {}.", key, v));
    return std::nullopt;
  }
  if (rule && !rule->ok(v)) {
    ctx_.add(line_of(*n), full(key), fmt::format("{} {}, but it is {}.", key, rule->requirement, v));
    return std::nullopt;
  }
  return v;
}

double Section::number_or(const std::string& key, double fallback, std::optional<Rule> rule) {
  return number(key, false, std::move(rule)).value_or(fallback);
}

std::optional<std::string> Section::string(const std::string& key, bool required,
                                           const std::vector<std::string>& choices) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), "is required but missing.");
    return std::nullopt;
  }
  auto s = n->value_exact<std::string>();
  if (!s) {
    wrong_type(key, *n, "a string");
    return std::nullopt;
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), *s) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
    ctx_.add(line_of(*n), full(key), fmt::format("'{}' is not one of {}.", *s, list));
    return std::nullopt;
  }
  return s;
}

std::optional<bool> Section::boolean(const std::string& key) {
  const toml::node* n = get(key);
  if (n == nullptr) return std::nullopt;
  auto b = n->value_exact<bool>();
  if (!b) wrong_type(key, *n, "a boolean (true or false)");
  return b;
}

std::optional<long long> Section::integer(const std::string& key, bool required,
                                          std::optional<Rule> rule) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), "is required but missing.");
    return std::nullopt;
  }
  auto i = n->value_exact<int64_t>();
  if (!i) {
    wrong_type(key, *n, "an integer");
    return std::nullopt;
  }
  if (rule && !rule->ok(static_cast<double>(*i))) {
    ctx_.add(line_of(*n), full(key), fmt::format("{} {}, but it is {}.", key, rule->requirement, *i));
    return std::nullopt;
  }
  return *i;
}

std::optional<std::array<double, 3>> Section::vector3(const std::string& key, bool required) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), "is required but missing.");
    return std::nullopt;
  }
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 3) {
    ctx_.add(line_of(*n), full(key), "expected an array of three numbers [x, y, z].");
    return std::nullopt;
  }
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(i);
    if (auto f = e.value_exact<double>()) v[i] = *f;
    else if (auto k = e.value_exact<int64_t>()) v[i] = static_cast<double>(*k);
    else {
      ctx_.add(line_of(e), full(key), "expected an array of three numbers [x, y, z].");
      return std::nullopt;
    }
    if (!std::isfinite(v[i])) {
      ctx_.add(line_of(e), full(key), fmt::format("{} must hold finite numbers, but it holds {}.", key, v[i]));
      return std::nullopt;
    }
  }
  return v;
}

namespace {

template <typename T>
std::optional<T> element(const toml::node& e) {
  if constexpr (std::is_same_v<T, double>) {
    if (auto f = e.value_exact<double>()) return std::isfinite(*f) ? std::optional<double>(*f) : std::nullopt;
    if (auto i = e.value_exact<int64_t>()) return static_cast<double>(*i);
    return std::nullopt;
  } else if constexpr (std::is_same_v<T, long long>) {
    if (auto i = e.value_exact<int64_t>()) return static_cast<long long>(*i);
    return std::nullopt;
  } else {
    return e.value_exact<std::string>();
  }
}

}  // namespace

template <typename T>
std::optional<std::vector<T>> Section::array_of(const std::string& key, bool required, const char* what) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), "is required but missing.");
    return std::nullopt;
  }
  const toml::array* a = n->as_array();
  if (a == nullptr) {
    wrong_type(key, *n, what);
    return std::nullopt;
  }
  std::vector<T> out;
  for (const auto& e : *a) {
    auto v = element<T>(e);
    if (!v) {
      ctx_.add(line_of(e), full(key), fmt::format("expected {}, found {} in it.", what, type_name(e)));
      return std::nullopt;
    }
    out.push_back(*v);
  }
  if (out.empty() && required) {
    ctx_.add(line_of(*n), full(key), "must not be empty.");
    return std::nullopt;
  }
  return out;
}

std::optional<std::vector<double>> Section::numbers(const std::string& key, bool required) {
  return array_of<double>(key, required, "an array of numbers");
}
std::optional<std::vector<long long>> Section::integers(const std::string& key, bool required) {
  return array_of<long long>(key, required, "an array of integers");
}
std::optional<std::vector<std::string>> Section::strings(const std::string& key, bool required) {
  return array_of<std::string>(key, required, "an array of strings");
}

std::vector<const toml::table*> Section::tables(const std::string& key, bool required) {
  std::vector<const toml::table*> out;
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), fmt::format("needs at least one [[{}]] table.", full(key)));
    return out;
  }
  const toml::array* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables()) {
    wrong_type(key, *n, "an array of tables ([[...]])");
    return out;
  }
  for (const auto& e : *a) out.push_back(e.as_table());
  if (out.empty() && required) ctx_.add(line_of(*n), full(key), fmt::format("needs at least one [[{}]] table.", full(key)));
  return out;
}

const toml::table* Section::table(const std::string& key, bool required) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) ctx_.add(line_, full(key), fmt::format("the table [{}] is required but missing.", full(key)));
    return nullptr;
  }
  const toml::table* t = n->as_table();
  if (t == nullptr) wrong_type(key, *n, "a table");
  return t;
}

std::vector<std::pair<std::string, const toml::table*>> Section::subtables() {
  std::vector<std::pair<std::string, const toml::table*>> out;
  if (table_ == nullptr) return out;
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    known_.insert(key);
    if (const auto* t = v.as_table()) {
      ctx_.lines[full(key)] = line_of(v);
      out.emplace_back(key, t);
    } else {
      wrong_type(key, v, "a table");
    }
  }
  return out;
}

void Section::finish() {
  if (table_ == nullptr) return;
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (known_.count(key) != 0) continue;
    const auto suggestion = closest(key, known_);
    ctx_.add(line_of(v), full(key),
             suggestion.empty() ? std::string("is not a known key here.")
                                : fmt::format("is not a known key here; did you mean '{}'?", suggestion));
  }
}

toml::table parse_text(const std::string& text, const std::string& label) {
  try {
    return toml::parse(text, label);
  } catch (const toml::parse_error& e) {
    throw CaseError({{label, static_cast<int>(e.source().begin.line), "",
                      fmt::format("this is not valid TOML: {}.", e.description())}});
  }
}

toml::table parse_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError({{file.string(), 0, "", "cannot be opened for reading."}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_text(text.str(), file.string());
}

void throw_if_issues(ParseContext& ctx) {
  if (!ctx.issues.empty()) throw CaseError(std::move(ctx.issues));
}

}  // namespace dembench::toml_reader
