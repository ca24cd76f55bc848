// The bench's JSON schema and the CI scaling check, on results whose
// exponents and ratios are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "bench_runner.hpp"
#include "dembench/error.hpp"

using namespace dembench;
using namespace dembench::cli;

namespace {

// Cost per step a * N^exponent, so the fitted exponent must come back.
BenchResult synthetic(double ref_exponent, double lig_exponent, double lig_slowdown) {
  BenchResult r;
  r.environment = {{"cpu", "test"}, {"threads", 1}};
  for (long long n : {1000LL, 4000LL, 16000LL, 64000LL}) {
    for (const auto& [engine, exponent, factor] :
         {std::tuple{"reference", ref_exponent, 1.0}, std::tuple{"liggghts", lig_exponent, lig_slowdown}}) {
      BenchPoint p;
      p.engine = engine;
      p.n = n;
      p.steps = 100;
      const double per_step = factor * 3e-8 * std::pow(static_cast<double>(n), exponent);
      p.loop_seconds = {per_step * 100 * 0.99, per_step * 100, per_step * 100 * 1.02};
      p.startup_seconds = {0.5, 0.5, 0.6};
      p.median_loop_seconds = per_step * 100;
      p.particle_steps_per_second = static_cast<double>(n * p.steps) / p.median_loop_seconds;
      p.spread = 0.03;
      r.points.push_back(p);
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
