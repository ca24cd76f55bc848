// The bench's JSON schema and the CI scaling check, on results whose
// exponents and ratios are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bench_runner.hpp"
#include "dembench/error.hpp"

using namespace dembench;
using namespace dembench::cli;

namespace {

// One result row whose median loop takes per_step seconds a step.
BenchPoint point(const std::string& engine, long long n, long long steps, double per_step) {
  BenchPoint p;
  p.engine = engine;
  p.n = n;
  p.steps = steps;
  p.median_loop_seconds = per_step * static_cast<double>(steps);
  p.loop_seconds = {p.median_loop_seconds * 0.99, p.median_loop_seconds, p.median_loop_seconds * 1.02};
  p.startup_seconds = {0.5, 0.5, 0.6};
  p.particle_steps_per_second = static_cast<double>(n * steps) / p.median_loop_seconds;
  p.spread = 0.03;
  return p;
}

// Cost per step a * N^exponent, so the fitted exponent must come back.
BenchResult synthetic(double ref_exponent, double lig_exponent, double lig_slowdown) {
  BenchResult r;
  r.environment = {{"cpu", "test"}, {"threads", 1}};
  for (long long n : {1000LL, 4000LL, 16000LL, 64000LL}) {
    for (const auto& [engine, exponent, factor] :
         {std::tuple{"reference", ref_exponent, 1.0}, std::tuple{"liggghts", lig_exponent, lig_slowdown}}) {
      r.points.push_back(point(engine, n, 100, factor * 3e-8 * std::pow(static_cast<double>(n), exponent)));
    }
  }
  summarise(r);
  return r;
}

}  // namespace

TEST(Bench, ExponentsAndRatiosAreRecovered) {
  const auto r = synthetic(1.0, 1.1, 4.0);
  EXPECT_NEAR(r.exponents.at("reference").first, 1.0, 1e-9);
  EXPECT_NEAR(r.exponents.at("liggghts").first, 1.1, 1e-9);
  for (const auto& p : r.points)
    if (p.engine == "liggghts" && p.n == 1000) {
      EXPECT_NEAR(p.ratio_to_reference, 1.0 / (4.0 * std::pow(1000.0, 0.1)), 1e-12);
    }
}

TEST(Bench, JsonRoundTrips) {
  const auto r = synthetic(1.0, 1.05, 3.0);
  const auto j = to_json(r);
  EXPECT_EQ(j["schema"], "dembench-bench");
  const auto back = bench_from_json(nlohmann::json::parse(j.dump()), "roundtrip");
  ASSERT_EQ(back.points.size(), r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_EQ(back.points[i].engine, r.points[i].engine);
    EXPECT_EQ(back.points[i].n, r.points[i].n);
    EXPECT_EQ(back.points[i].loop_seconds, r.points[i].loop_seconds);
    EXPECT_DOUBLE_EQ(back.points[i].ratio_to_reference, r.points[i].ratio_to_reference);
  }
  EXPECT_EQ(to_json(back), j);
  EXPECT_THROW(bench_from_json(nlohmann::json{{"schema", "other"}}, "bad"), SchemaError);
}

TEST(Bench, CheckPassesOnAMetBaselineAndFailsOnAMissedOne) {
  const auto r = synthetic(1.0, 1.0, 5.0);  // reference 5x LIGGGHTS, linear
  const nlohmann::json met{{"max_exponent", 1.2}, {"reference_over_liggghts", 5.5}, {"tolerance_fraction", 0.2}};
  EXPECT_TRUE(check_against_baseline(r, met, "baseline.json").empty());
  const nlohmann::json ratio_missed{{"max_exponent", 1.2}, {"reference_over_liggghts", 8.0}, {"tolerance_fraction", 0.2}};
  const auto f1 = check_against_baseline(r, ratio_missed, "baseline.json");
  EXPECT_EQ(f1.size(), 4u);  // every N
  const auto steep = synthetic(1.4, 1.0, 5.0);
  const auto f2 = check_against_baseline(steep, met, "baseline.json");
  ASSERT_FALSE(f2.empty());
  EXPECT_NE(f2[0].find("reference: cost per step grows as N^1.400"), std::string::npos) << f2[0];
  // Per-engine bounds: only the named engines are bounded.
  const nlohmann::json per_engine{{"max_exponent", {{"liggghts", 1.2}}}};
  EXPECT_TRUE(check_against_baseline(steep, per_engine, "baseline.json").empty());
  const nlohmann::json tight{{"max_exponent", {{"reference", 1.2}}}};
  EXPECT_EQ(check_against_baseline(steep, tight, "baseline.json").size(), 1u);
}

// The shipped gate (bench/baseline.json) against its noise model
// (bench/README.md): every combination of +/-25 % on the reference engine's
// time at each of the gate's three sizes, LIGGGHTS's times the control.
// Noise alone never trips it; a cost growing 0.3 faster in the exponent
// (N^1.2 -> N^1.5), or a 2x loss against LIGGGHTS at every size, always does.
namespace {

nlohmann::json shipped_baseline() {
  std::ifstream in(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "bench" / "baseline.json");
  return nlohmann::json::parse(in);
}

BenchResult gate_run(const nlohmann::json& baseline, unsigned noise, double extra_exponent, double slowdown) {
  BenchResult r;
  r.environment = {{"cpu", "test"}, {"threads", 1}};
  const long long sizes[] = {1000, 10000, 100000};
  for (int s = 0; s < 3; ++s) {
    const auto n = static_cast<double>(sizes[s]);
    const double lig = 2e-7 * std::pow(n, 1.05);  // s per step, LIGGGHTS's measured growth
    const double ratio = baseline["reference_over_liggghts"][std::to_string(sizes[s])].get<double>();
    const double factor = ((noise >> s) & 1U) ? 1.25 : 0.8;
    const double ref = lig / ratio * std::pow(n / 1000.0, extra_exponent) * slowdown * factor;
    r.points.push_back(point("reference", sizes[s], 400, ref));
    r.points.push_back(point("liggghts", sizes[s], 400, lig));
  }
  summarise(r);
  return r;
}

}  // namespace

TEST(Bench, ShippedGateIgnoresNoiseAndCatchesRegressions) {
  const auto baseline = shipped_baseline();
  for (unsigned noise = 0; noise < 8; ++noise) {
    SCOPED_TRACE(::testing::Message() << "noise pattern " << noise);
    const auto clean = check_against_baseline(gate_run(baseline, noise, 0.0, 1.0), baseline, "baseline.json");
    EXPECT_TRUE(clean.empty()) << clean.front();
    // The exponent bound alone misses the worst pattern (slow at 1e3, fast
    // at 1e5: 1.39 against 1.4); the ratio at 1e5, 4x down, catches it.
    EXPECT_FALSE(check_against_baseline(gate_run(baseline, noise, 0.3, 1.0), baseline, "baseline.json").empty());
    const auto slower = check_against_baseline(gate_run(baseline, noise, 0.0, 2.0), baseline, "baseline.json");
    ASSERT_FALSE(slower.empty());
    EXPECT_NE(slower.front().find("reference runs"), std::string::npos) << slower.front();
  }
}

TEST(Bench, RatioBaselinesPerSizeUseTheNearestSize) {
  const auto r = synthetic(1.0, 1.0, 5.0);  // 5x at every N
  const nlohmann::json per_size{{"reference_over_liggghts", {{"1000", 5.0}, {"50000", 9.0}}},
                                {"tolerance_fraction", 0.2}};
  // 1000 and 4000 are nearer 1000 (met), 16000 and 64000 nearer 50000 (missed).
  EXPECT_EQ(check_against_baseline(r, per_size, "baseline.json").size(), 2u);
  const nlohmann::json bad_key{{"reference_over_liggghts", {{"many", 5.0}}}};
  EXPECT_THROW(check_against_baseline(r, bad_key, "baseline.json"), SchemaError);
}
