#pragma once
// One (job, engine) of `dembench campaign`: run it in its own process,
// extract its observables, and, while the run is still settling and its case
// allows, run it again with a longer pre-shear (docs/design.md §7,
// "Automatic extension").
#include <filesystem>
#include <string>

#include "campaign_layout.hpp"
#include "dembench/case.hpp"

namespace dembench::cli {

struct JobRun {
  std::filesystem::path executable;  // this dembench binary
  std::filesystem::path case_file;   // the job's declared case
  std::filesystem::path state;       // its shared initial state
  JobPaths paths;
  std::string engine;
  int threads = 1;
  int ranks = 0;                     // >1: pass --ranks (the engine runs MPI ranks)
  int timeout_seconds = 3600;        // per attempt
};

// Runs every attempt; returns the status to record (reason empty: done).
JobStatus run_job(const JobRun& job);

// The strain by which a settling run's pre-shear (and max_strain) is
// lengthened: one production length, capped so that the pre-shear stays
// within max_preshear_strain. 0: no extension is allowed.
double extension_strain(const Protocol& p);

// `text` (a shear case) with protocol.preshear_strain and max_strain both
// lengthened by `by`.
std::string lengthened_case_text(const std::string& text, const Protocol& p, double by);

}  // namespace dembench::cli
