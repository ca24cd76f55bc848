// The Chung & Ooi (2011) suite on every engine: each criterion of
// criteria.toml, with its per-engine tolerance where an engine deviates by
// design; the measured deviations are printed so they stay visible.
#include <gtest/gtest.h>

#include <iostream>

#include "dembench/engine.hpp"
#include "dembench/verification/suite.hpp"
#include "verify_runner.hpp"

namespace fs = std::filesystem;
using namespace dembench;
using namespace dembench::verification;

namespace {
const fs::path kSource = DEMBENCH_SOURCE_DIR;

const Suite& suite() {
  static const Suite s = load_suite(kSource / "verification/criteria.toml", kSource);
  return s;
}

fs::path out_dir() { return fs::path(DEMBENCH_BINARY_DIR) / "verification_test_runs"; }

// The reference baseline (reference_dem) of the *_vs_reference criteria: run it once.
const SuiteResult& reference_results() {
  static const SuiteResult r = [] {
    RunSettings s;
    s.out_dir = out_dir();
    s.progress = [](const std::string& line) { std::cout << line << std::endl; };
    return run_suite(suite(), {reference_engine_name()}, s);
  }();
  return r;
}

class Verification : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const auto a = make_engine(GetParam())->probe();
    ASSERT_TRUE(a.found) << a.reason;
    ASSERT_TRUE(a.runnable) << GetParam() << " is found but its adapter cannot run cases yet.";
  }
};

}  // namespace

TEST_P(Verification, ChungOoiTestsMeetTheirCriteria) {
  SuiteResult all = reference_results();
  if (GetParam() != reference_engine_name()) {
    RunSettings s;
    s.out_dir = out_dir();
    s.progress = [](const std::string& line) { std::cout << line << std::endl; };
    const auto mine = run_suite(suite(), {GetParam()}, s);
    all.engines.push_back(GetParam());
    all.jobs.insert(all.jobs.end(), mine.jobs.begin(), mine.jobs.end());
  }
  all.checks = judge(suite(), all);
  std::size_t mine = 0;
  for (const auto& c : all.checks) {
    if (c.engine != GetParam()) continue;
    ++mine;
    if (!c.note.empty())
      std::cout << "[deviation by design] " << c.engine << " test " << c.test << " " << c.job << " " << c.criterion
                << ": error " << c.error << " (documented up to " << c.tolerance << ": " << c.note << ")\n";
    EXPECT_TRUE(c.pass) << c.engine << " test " << c.test << " " << c.job << " " << c.criterion << ": measured "
                        << c.measured << ", theory " << c.theory << ", error " << c.error << " > tolerance "
                        << c.tolerance;
  }
  // Every test ran and was judged on this engine.
  for (const auto& t : suite().tests) {
    bool judged = false;
    for (const auto& c : all.checks) judged = judged || (c.engine == GetParam() && c.test == t.number);
    EXPECT_TRUE(judged) << "test " << t.number << " produced no check on " << GetParam();
  }
  EXPECT_GT(mine, 0u);
  SuiteResult shown;
  for (const auto& c : all.checks)
    if (c.engine == GetParam()) shown.checks.push_back(c);
  std::cout << format_table(shown);
}

std::vector<std::string> registered_engines() {
  std::vector<std::string> names;
  for (const auto& e : engine_registry()) names.push_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Engines, Verification, ::testing::ValuesIn(registered_engines()),
                         [](const auto& p) { return p.param; });
