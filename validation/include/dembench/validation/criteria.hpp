#pragma once
// The checks' criteria, loaded from a TOML data file (validation/criteria.toml)
// by the typed reader: unknown criteria or keys, missing keys and values of
// the wrong kind are a CaseError naming file, line and key.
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
  // Each throws Error naming the criterion and key when absent; the reader
  // has already required every key the checks read (criteria.cpp's schema).
  [[nodiscard]] double number(const std::string& key) const;
  [[nodiscard]] const std::vector<double>& number_list(const std::string& key) const;
  [[nodiscard]] const std::vector<std::string>& string_list(const std::string& key) const;
};

struct Criteria {
  std::filesystem::path source;
  std::map<std::string, Criterion> items;
  [[nodiscard]] const Criterion& at(const std::string& id) const;
};

Criteria load_criteria(const std::filesystem::path& file);  // throws CaseError
Criteria parse_criteria(const std::string& text, const std::string& label);
// validation/criteria.toml of the source tree this build came from.
std::filesystem::path default_criteria_path();

}  // namespace dembench::validation
