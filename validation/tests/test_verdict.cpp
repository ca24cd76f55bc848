// The one verdict rule every check uses (verdict.cpp): pass when the whole
// 95 % interval lies inside the accepted range, fail when wholly outside,
// inconclusive otherwise, with the reason.
#include <gtest/gtest.h>

#include <cmath>

#include "dembench/validation/checks.hpp"

namespace dv = dembench::validation;
using dv::CheckStatus;

TEST(Verdict, IntervalInsideOutsideOrStraddling) {
  const dv::Interval acc{0.18, 0.48};
  EXPECT_EQ(dv::interval_status({0.2, 0.4}, acc), CheckStatus::pass);
  EXPECT_EQ(dv::interval_status({0.18, 0.48}, acc), CheckStatus::pass);  // closed range
  EXPECT_EQ(dv::interval_status({0.5, 0.9}, acc), CheckStatus::fail);
  EXPECT_EQ(dv::interval_status({-0.3, 0.1}, acc), CheckStatus::fail);
  EXPECT_EQ(dv::interval_status({0.1, 2.3}, acc), CheckStatus::inconclusive);
  EXPECT_EQ(dv::interval_status({0.3, 0.6}, acc), CheckStatus::inconclusive);
  EXPECT_EQ(dv::interval_status({NAN, 0.3}, acc), CheckStatus::inconclusive);
  EXPECT_EQ(dv::interval_status({0.4, 0.3}, acc), CheckStatus::inconclusive);  // malformed
}

TEST(Verdict, OpenEndedRangesAndIntervals) {
  const dv::Interval at_most_one{-INFINITY, 1.0};
  EXPECT_EQ(dv::interval_status({0.2, 0.9}, at_most_one), CheckStatus::pass);
  EXPECT_EQ(dv::interval_status({1.1, 1.4}, at_most_one), CheckStatus::fail);
  EXPECT_EQ(dv::interval_status({0.9, 1.1}, at_most_one), CheckStatus::inconclusive);
  // beta when the slope's interval reaches zero: unbounded above.
  const dv::Interval beta{0.5, 1.5};
  EXPECT_EQ(dv::interval_status({0.8, INFINITY}, beta), CheckStatus::inconclusive);
  EXPECT_EQ(dv::interval_status({1.7, INFINITY}, beta), CheckStatus::fail);
  EXPECT_EQ(dv::format_range(at_most_one), "(-∞, 1]");
  EXPECT_EQ(dv::format_range({0.0, INFINITY}), "[0, ∞)");
  EXPECT_EQ(dv::format_range({0.18, 0.48}), "[0.18, 0.48]");
}

TEST(Verdict, GaussianIntervalIsOnePointNineSixSigma) {
  const auto ci = dv::gaussian_interval(1.0, 0.5);
  EXPECT_NEAR(ci.lo, 1.0 - 0.98, 1e-3);
  EXPECT_NEAR(ci.hi, 1.0 + 0.98, 1e-3);
  EXPECT_TRUE(std::isnan(dv::gaussian_interval(1.0, NAN).lo));
  EXPECT_TRUE(std::isnan(dv::gaussian_interval(NAN, 0.1).hi));
}

TEST(Verdict, JudgeStoresTheIntervalAndSaysWhy) {
  dv::CheckResult r;
  r.detail = "10 runs";
  dv::judge(r, {{"", {0.1, 2.3}, {0.18, 0.48}}});
  EXPECT_EQ(r.status, CheckStatus::inconclusive);
  EXPECT_DOUBLE_EQ(r.ci_lo, 0.1);
  EXPECT_DOUBLE_EQ(r.ci_hi, 2.3);
  EXPECT_DOUBLE_EQ(r.accept_lo, 0.18);
  EXPECT_DOUBLE_EQ(r.accept_hi, 0.48);
  EXPECT_EQ(r.detail, "95 % interval [0.1, 2.3] straddles the accepted range [0.18, 0.48]. 10 runs");

  dv::CheckResult p;
  dv::judge(p, {{"", {0.2, 0.3}, {0.18, 0.48}}});
  EXPECT_EQ(p.status, CheckStatus::pass);
  EXPECT_TRUE(p.detail.empty());
}

TEST(Verdict, ConditionsCombineFailFirstThenInconclusive) {
  dv::CheckResult r;
  dv::judge(r, {{"slope above", {-0.01, 0.01}, {-0.02, 0.02}},
                {"slope below", {-0.01, 0.05}, {0.0, INFINITY}}});
  EXPECT_EQ(r.status, CheckStatus::inconclusive);
  EXPECT_NE(r.detail.find("slope below: 95 % interval [-0.01, 0.05] straddles"), std::string::npos)
      << r.detail;
  EXPECT_EQ(r.detail.find("slope above"), std::string::npos) << r.detail;  // it passed

  dv::CheckResult f;
  dv::judge(f, {{"a", {0.5, 0.6}, {-0.02, 0.02}}, {"b", {-0.01, 0.05}, {0.0, INFINITY}}});
  EXPECT_EQ(f.status, CheckStatus::fail);
  EXPECT_NE(f.detail.find("a: 95 % interval [0.5, 0.6] lies outside"), std::string::npos) << f.detail;

  EXPECT_EQ(dv::combine({CheckStatus::pass, CheckStatus::pass}), CheckStatus::pass);
  EXPECT_EQ(dv::combine({CheckStatus::pass, CheckStatus::inconclusive}), CheckStatus::inconclusive);
  EXPECT_EQ(dv::combine({CheckStatus::inconclusive, CheckStatus::fail}), CheckStatus::fail);
}

TEST(Verdict, MissingIntervalAndTooLittleData) {
  dv::CheckResult r;
  dv::judge(r, {{"", {NAN, NAN}, {0.0, 1.0}}});
  EXPECT_EQ(r.status, CheckStatus::inconclusive);
  EXPECT_NE(r.detail.find("no 95 % interval"), std::string::npos);
  dv::CheckResult s;
  s.status = CheckStatus::pass;
  s.detail = "fit";
  const auto t = dv::inconclusive(s, "only 2 density ratio(s); 3 needed");
  EXPECT_EQ(t.status, CheckStatus::inconclusive);
  EXPECT_EQ(t.detail, "only 2 density ratio(s); 3 needed. fit");
  EXPECT_STREQ(dv::to_string(CheckStatus::inconclusive), "inconclusive");
}
