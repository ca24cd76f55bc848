// `dembench verify`: the Chung & Ooi (2011) impact tests (design §9) on every
// selected engine, against Hertz and rigid-body impact theory, with the
// criteria of verification/criteria.toml.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "engine_list.hpp"
#include "engine_log.hpp"
#include "progress_line.hpp"
#include "dembench/adapter_support.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/verification/suite.hpp"
#include "verify_runner.hpp"

namespace fs = std::filesystem;

namespace dembench::cli {

namespace {

struct VerifyOptions {
  std::string engines;
  // Outside the source tree: ./verification is the suite's own module.
  fs::path out_dir = "build/verification";
  fs::path criteria;
  std::vector<int> tests;
  bool plots = true;
  int timeout = 120;
  std::string law;  // every engine under this [contact] law; empty: each its own
  bool verbose = false;
};

// Asked-for tests that the suite does not have would otherwise give an empty
// table and "0 of 0 checks pass" with exit 0.
void check_test_numbers(const std::vector<int>& wanted, const verification::Suite& suite, const fs::path& file) {
  std::string have;
  for (const auto& t : suite.tests) have += (have.empty() ? "" : ", ") + std::to_string(t.number);
  for (const int n : wanted)
    if (std::none_of(suite.tests.begin(), suite.tests.end(), [n](const auto& t) { return t.number == n; }))
      throw Error(fmt::format("verify --tests: {} has no test {}; its tests are {}.", file.string(), n, have));
}

void run_verify(const VerifyOptions& o) {
  const fs::path root = DEMBENCH_SOURCE_DIR;
  const fs::path criteria = o.criteria.empty() ? root / "verification/criteria.toml" : o.criteria;
  const auto suite = verification::load_suite(criteria, root);
  check_test_numbers(o.tests, suite, criteria);
  auto engines = o.engines.empty() ? installed_engines("verify") : split_engine_list(o.engines);
  // By default, every installed engine that runs the law; one named that does
  // not is refused (check_supported, before the first run).
  if (!o.law.empty() && o.engines.empty())
    std::erase_if(engines, [&](const auto& e) { return !engine_capabilities(e).runs_law(o.law); });
  if (engines.empty()) throw EngineError("No engine to verify: none is installed and runnable (see 'dembench engines').");
  // The reference baseline first, so the *_vs_reference criteria have it.
  std::stable_partition(engines.begin(), engines.end(),
                        [](const auto& e) { return engine_capabilities(e).reference_baseline; });
  fs::create_directories(o.out_dir);
  verification::RunSettings settings;
  settings.out_dir = o.out_dir;
  settings.timeout_seconds = o.timeout;
  settings.only_tests = o.tests;
  settings.law = o.law;
  RunCounter counter("verify");
  settings.planned = [&counter](std::size_t runs) { counter.set_total(runs); };
  settings.starting = [&counter](const std::string& what) { counter.start(what); };
  settings.progress = [&counter](const std::string& line) { counter.done(line); };
  if (o.verbose) settings.engine_log = [](const fs::path& log) { print_engine_log(log); };
  const auto results = verification::run_suite(suite, engines, settings);
  counter.finish();
  const fs::path json = o.out_dir / "verification.json";
  verification::write_results_json(json, suite, results);
  const std::string table = verification::format_table(results);
  fmt::print("{}", table);
  write_text_file_atomically(o.out_dir / "verification.txt", table);
  // The plots illustrate the table; without them the results still stand,
  // so a failure to draw them is reported, not fatal.
  if (o.plots) {
    try {
      for (const auto& png : verification::make_plots(json, o.out_dir / "plots", root)) fmt::print("plot: {}\n", png.string());
    } catch (const Error& e) {
      fmt::print(stderr, "verify: plots skipped: {}\n", e.what());
    }
  }
  std::size_t failed = 0;
  for (const auto& c : results.checks) failed += c.pass ? 0 : 1;
  fmt::print("{} of {} checks pass; results in {}\n", results.checks.size() - failed, results.checks.size(), json.string());
  if (failed > 0) set_exit_code(kExitClaimsFailed);
}

}  // namespace

void register_verify(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "Chung & Ooi (2011) particle impact tests on each engine (design §9).");
  static VerifyOptions o;
  cmd->add_option("--engines", o.engines, "Comma-separated engines (default: every installed one).");
  cmd->add_option("-o,--output", o.out_dir, "Output folder (verification.json, verification.txt, plots/, runs/; default build/verification).")
      ->check(output_folder());
  cmd->add_option("--criteria", o.criteria, "Criteria file (default: verification/criteria.toml).")->check(existing_file());
  cmd->add_option("--tests", o.tests, "Only these test numbers (1-8).")->delimiter(',');
  cmd->add_option("--timeout", o.timeout, "Seconds allowed per engine run.")->check(positive());
  cmd->add_option("--law", o.law, "Run every engine under this contact law (docs/contact_laws.md); default: each its own.")
      ->check(CLI::IsMember(known_contact_laws()));
  cmd->add_flag("!--no-plots", o.plots, "Skip the matplotlib plots.");
  cmd->add_flag("-v,--verbose", o.verbose, "Also print each engine run's own output (kept in its log otherwise).");
  cmd->callback([] { run_verify(o); });
}

}  // namespace dembench::cli
