#pragma once
// The one typed TOML reader of the suite: case files, campaigns, the paper's
// criteria, the verification suite and the conformance tolerances are all
// read through it. A Section is a reading cursor over one table that records
// which keys were asked for, so unknown keys are reported with the closest
// known one, and which line every key came from, so later cross-field checks
// can name it. Every problem becomes a CaseIssue (FILE:LINE: key: sentence).
#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dembench/error.hpp"

namespace dembench::toml_reader {

struct ParseContext {
  std::string file;
  std::vector<CaseIssue> issues;
  std::map<std::string, int> lines;  // dotted key -> line
  void add(int line, const std::string& key, const std::string& message) {
    issues.push_back({file, line, key, message});
  }
  [[nodiscard]] int line_of(const std::string& key) const {
    auto it = lines.find(key);
    return it == lines.end() ? 0 : it->second;
  }
};

// A predicate on a number and the sentence that explains a failure.
struct Rule {
  std::function<bool(double)> ok;
  std::string requirement;  // e.g. "must be positive"
};
Rule positive();
Rule non_negative();
Rule in_open_closed(double lo, double hi);   // (lo, hi]
Rule in_open(double lo, double hi);          // (lo, hi)
Rule in_closed(double lo, double hi);        // [lo, hi]
Rule at_least(double lo);

class Section {
 public:
  // `table` may be null (section absent): every read then yields its default.
  Section(ParseContext& ctx, const toml::table* table, std::string prefix, int line);

  // A number must be finite (TOML's inf and nan are refused) and meet `rule`.
  std::optional<double> number(const std::string& key, bool required,
                               std::optional<Rule> rule = std::nullopt);
  double number_or(const std::string& key, double fallback, std::optional<Rule> rule = std::nullopt);
  std::optional<std::string> string(const std::string& key, bool required,
                                    const std::vector<std::string>& choices = {});
  std::optional<bool> boolean(const std::string& key);
  std::optional<long long> integer(const std::string& key, bool required,
                                   std::optional<Rule> rule = std::nullopt);
  std::optional<std::array<double, 3>> vector3(const std::string& key, bool required);
  // Arrays of one element type; an empty array is an issue when required.
  std::optional<std::vector<double>> numbers(const std::string& key, bool required);
  std::optional<std::vector<long long>> integers(const std::string& key, bool required);
  std::optional<std::vector<std::string>> strings(const std::string& key, bool required);
  // An array of tables ([[key]]); marks the key known.
  std::vector<const toml::table*> tables(const std::string& key, bool required);
  // A sub-table; marks the key known.
  const toml::table* table(const std::string& key, bool required);
  // Every key of the table that is itself a table (e.g. [materials.*]).
  std::vector<std::pair<std::string, const toml::table*>> subtables();
  // Declares a key as known without reading it (read elsewhere).
  void known(const std::string& key) { known_.insert(key); }
  // Reports keys present but never asked for.
  void finish();

  [[nodiscard]] std::string full(const std::string& key) const;
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] bool present() const { return table_ != nullptr; }

 private:
  const toml::node* get(const std::string& key);
  template <typename T>
  std::optional<std::vector<T>> array_of(const std::string& key, bool required, const char* what);
  void wrong_type(const std::string& key, const toml::node& n, const char* expected);
  ParseContext& ctx_;
  const toml::table* table_;
  std::string prefix_;
  int line_;
  std::set<std::string> known_;
};

std::string closest(const std::string& key, const std::set<std::string>& candidates);
int line_of(const toml::node& node);

// Parses TOML text or a file; a syntax error is a CaseError at its line.
toml::table parse_text(const std::string& text, const std::string& label);
toml::table parse_file(const std::filesystem::path& file);
// Throws CaseError with every issue gathered, if there is any.
void throw_if_issues(ParseContext& ctx);

}  // namespace dembench::toml_reader
