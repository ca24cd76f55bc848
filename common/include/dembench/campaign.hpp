#pragma once
// Campaign files (cases/SCHEMA.md, "Campaigns"): a base case plus sweeps,
// each sweep the full product of its listed keys. Expansion produces real
// Case values whose source_text is the base with overrides applied, so each
// job's case hash identifies exactly what it runs.
#include <filesystem>
#include <string>
#include <vector>

#include "dembench/case.hpp"

namespace dembench {

struct CampaignJob {
  std::string name;     // unique, filesystem-safe: "<sweep>-<index>-<summary>"
  std::string sweep;
  std::vector<std::pair<std::string, std::string>> overrides;  // dotted key -> value as TOML
  Case spec;
  // The sweep's declared engines (`engines = [...]` in its table): a slow
  // engine runs a stated subset of a campaign. Empty: every engine given.
  std::vector<std::string> engines;
  [[nodiscard]] bool runs_on(const std::string& engine) const;
};

struct Campaign {
  std::string name;
  std::string description;
  std::filesystem::path source_path;
  std::filesystem::path base_case;
  std::vector<CampaignJob> jobs;
};

// The most jobs one campaign may expand to (cases/SCHEMA.md, "Campaigns"):
// counted before any job is built, so a runaway sweep is refused at once.
inline constexpr std::size_t kMaxCampaignJobs = 10000;

Campaign load_campaign(const std::filesystem::path& file);  // throws CaseError

// A case with dotted keys set to TOML literals (e.g. {"geometry.box_x_d",
// "40.0"}), re-serialised and re-validated like a campaign job.
Case apply_overrides(const Case& base, const std::vector<std::pair<std::string, std::string>>& overrides,
                     const std::string& label);

// True when the TOML file is a campaign (has a [campaign] table).
bool is_campaign_file(const std::filesystem::path& file);

}  // namespace dembench
