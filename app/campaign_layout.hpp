#pragma once
// Paths and the small state files of a campaign folder (campaign_runner.hpp),
// kept in one place so the runner, the Slurm emitter and resumption agree.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "dembench/campaign.hpp"

namespace dembench::cli {

struct JobPaths {
  std::filesystem::path dir, trajectory, observables, log, status, work;
};

struct CampaignLayout {
  std::filesystem::path root;
  [[nodiscard]] std::filesystem::path job_case(const std::string& job) const {
    return root / "jobs" / job / "case.toml";
  }
  [[nodiscard]] JobPaths job(const std::string& job, const std::string& engine) const;
  [[nodiscard]] std::filesystem::path state_dir(const std::string& key) const {
    return root / "states" / key;
  }
};

// The case that defines a job's shared state: the job with every key that
// only matters after compaction (U, boundary, gravity, stage lengths,
// output) set to canonical values, so jobs differing only in those share one
// state. Returns its TOML text; its SHA-256 prefix is the state's key.
std::string state_case_text(const CampaignJob& job);
std::string state_key(const std::string& state_case);

// The whole file; throws Error naming it when it cannot be read.
std::string read_file(const std::filesystem::path& file);
// The file parsed as JSON; throws SchemaError naming it when it is not JSON.
nlohmann::json read_json_file(const std::filesystem::path& file);

// status.json of a (job, engine): written last, so its presence with the
// job's hash means the trajectory and observables are complete.
struct JobStatus {
  std::string status;           // "done" or "failed"
  std::string case_sha256;      // the job's case as declared
  std::string run_case_sha256;  // the case the trajectory ran: differs once extended
  std::string reason;
  double wall_seconds = 0.0;    // all attempts together
  int extensions = 0;           // automatic pre-shear extensions (docs/design.md §7)
  double preshear_strain = 0.0; // of the last attempt
};
void write_status(const JobPaths& p, const JobStatus& s);
// Complete: status "done" for this declared case, and the trajectory is the
// one that status names.
bool is_complete(const JobPaths& p, const std::string& case_sha256);

}  // namespace dembench::cli
