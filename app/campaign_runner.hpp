#pragma once
// `dembench campaign`: expand a campaign, prepare each distinct shared state
// once, run every (job, engine) pair isolated in its own folder and process,
// extract, and write the summary and the report. Resumable: what is complete
// (trajectory closed, observables written, same case hash) is skipped.
//
// Layout of the output folder:
//   DIR/campaign.toml                  copy of the campaign file
//   DIR/states/<key>/{case.toml,state.h5,prepare.log}
//   DIR/jobs/<job>/case.toml
//   DIR/jobs/<job>/<engine>/{traj.h5,obs.json,run.log,status.json,work/}
//   DIR/summary.json, DIR/summary.md, DIR/report.html, DIR/report.md
#include <filesystem>
#include <string>
#include <vector>

namespace dembench::cli {

struct CampaignOptions {
  std::filesystem::path file;
  std::vector<std::string> engines;
  int parallel_jobs = 1;
  std::filesystem::path out;
  int timeout_seconds = 3600;   // per job
  int threads = 1;              // per job
  int ranks = 1;                // per LIGGGHTS job
  bool run = true;              // false: extract and report what exists
  bool figures = true;
  std::filesystem::path executable;  // this dembench binary, for the job processes
};

struct JobRecord {
  std::string job;
  std::string engine;
  std::string status;  // "done", "failed", "skipped" (done earlier), "missing" (not run)
  std::string reason;
  double wall_seconds = 0.0;
  int extensions = 0;  // automatic pre-shear extensions (docs/design.md §7)
};

struct CampaignSummary {
  std::vector<JobRecord> records;
  std::size_t failed = 0;
  bool claims_failed = false;
  std::filesystem::path report;
};

CampaignSummary run_campaign(const CampaignOptions& options);

// --emit slurm: job-array scripts for a cluster, same folder layout.
std::filesystem::path emit_slurm(const CampaignOptions& options);

}  // namespace dembench::cli
