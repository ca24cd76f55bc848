#pragma once
// The checks' criteria, loaded from a TOML data file (validation/criteria.toml).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dembench::validation {

struct Criterion {
  std::string id;           // the table name
  std::string title;
  std::string reproduces;   // equation / figure of the paper
  std::string measure;      // what is measured and how it passes
  std::map<std::string, double> numbers;                    // dotted keys for sub-tables
  std::map<std::string, std::vector<double>> number_lists;
  std::map<std::string, std::vector<std::string>> string_lists;
  // Throws Error naming the criterion and key when absent.
  [[nodiscard]] double number(const std::string& key) const;
  [[nodiscard]] double number_or(const std::string& key, double fallback) const;
};

struct Criteria {
  std::filesystem::path source;
  std::map<std::string, Criterion> items;
  [[nodiscard]] const Criterion& at(const std::string& id) const;
};

Criteria load_criteria(const std::filesystem::path& file);
Criteria parse_criteria(const std::string& text, const std::string& label);
// validation/criteria.toml of the source tree this build came from.
std::filesystem::path default_criteria_path();

}  // namespace dembench::validation
