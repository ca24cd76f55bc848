// Running the Chung & Ooi suite (verification/): every job on every engine
// through the registry, then verification's judging. The running lives in
// the app so that verification/ is theory, measurement and judging alone.
#include "verify_runner.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "dembench/engine.hpp"
#include "dembench/error.hpp"

namespace fs = std::filesystem;

namespace dembench::verification {

namespace {

JobResult run_job(const std::string& engine_name, const Job& job, const RunSettings& settings) {
  const auto engine = make_engine(engine_name);
  const fs::path dir = settings.out_dir / "runs" / engine_name / fmt::format("test{}", job.test) / job.name;
  fs::create_directories(dir);
  RunOptions opt;
  opt.work_dir = dir / "work";
  opt.timeout = std::chrono::seconds(settings.timeout_seconds);
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = engine->run(job.spec, make_collision_state(job.spec), dir / "trajectory.h5", opt);
  if (settings.engine_log) settings.engine_log(run.log);
  JobResult r;
  r.engine = engine_name;
  r.test = job.test;
  r.job = job.name;
  r.case_name = job.spec.name;
  r.trajectory = run.trajectory;
  r.theory = impact_theory(job.spec);
  r.measured = measure_impact(read_trajectory(run.trajectory));
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.measured.separated)
    throw EngineError(fmt::format("{} did not separate the bodies of '{}' within the case's duration; see {}.",
                                  engine_name, job.spec.name, run.log.string()),
                      run.log.string());
  return r;
}

}  // namespace

SuiteResult run_suite(const Suite& suite, const std::vector<std::string>& engines, const RunSettings& settings) {
  SuiteResult result;
  result.engines = engines;
  result.baseline = reference_engine_name();
  result.law = settings.law;
  std::vector<Job> jobs;
  for (const auto& test : suite.tests) {
    if (!settings.only_tests.empty() &&
        std::find(settings.only_tests.begin(), settings.only_tests.end(), test.number) == settings.only_tests.end())
      continue;
    auto more = expand_jobs(test);
    if (!settings.law.empty())
      for (auto& job : more) job.spec.contact.law = settings.law;
    jobs.insert(jobs.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  if (settings.planned) settings.planned(jobs.size() * engines.size());
  for (const auto& engine_name : engines) {
    const auto engine = make_engine(engine_name);
    const auto availability = engine->probe();
    if (!availability.found || !availability.runnable)
      throw EngineError(fmt::format("Engine '{}' cannot run the verification suite: {}", engine_name,
                                    availability.reason.empty() ? "its adapter is not runnable in this build." : availability.reason));
    // Every job refused before the first runs, not midway.
    for (const auto& job : jobs) check_supported(engine->capabilities(), job.spec);
    // One run at a time: the HDF5 library of Debian is not thread-safe, and
    // the adapters convert engine output to HDF5 in process.
    for (const auto& job : jobs) {
      if (settings.starting) settings.starting(fmt::format("{} test {} {}", engine_name, job.test, job.name));
      result.jobs.push_back(run_job(engine_name, job, settings));
      if (settings.progress) {
        const auto& r = result.jobs.back();
        settings.progress(fmt::format("{:<9} test {} {:<24} e_n {:.4f}  {:.1f} s", engine_name, r.test, r.job,
                                      r.measured.restitution, r.wall_seconds));
      }
    }
  }
  result.checks = judge(suite, result);
  return result;
}

}  // namespace dembench::verification
