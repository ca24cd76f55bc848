// [protocol] target_uncertainty, min_strain and check_interval_strain
// (cases/SCHEMA.md, docs/design.md §7): what the reader gives a valid case.
// The refused forms are fixtures in invalid_cases/ (target_uncertainty_*,
// min_strain_*).
#include <gtest/gtest.h>

#include <filesystem>

#include "dembench/case.hpp"

namespace dembench {
namespace {

std::string with_protocol(const std::string& lines) {
  const Case base = load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  std::string text = base.source_text;
  const auto at = text.find("[protocol]\n");
  if (at == std::string::npos) return text + "\n[protocol]\n" + lines;
  return text.insert(at + std::string("[protocol]\n").size(), lines);
}

TEST(CaseEarlyStop, AbsentMeansNoTargets) {
  const Case c = parse_case(with_protocol(""), "quick.toml");
  EXPECT_TRUE(c.shear.protocol.target_uncertainty.empty());
}

TEST(CaseEarlyStop, TargetsAndDefaults) {
  const Case c = parse_case(
      with_protocol("target_uncertainty = { segregation_velocity = 0.05, mu_eff = 0.1 }\n"), "quick.toml");
  const Protocol& p = c.shear.protocol;
  ASSERT_EQ(p.target_uncertainty.size(), 2u);
  EXPECT_DOUBLE_EQ(p.target_uncertainty.at("segregation_velocity"), 0.05);
  EXPECT_DOUBLE_EQ(p.target_uncertainty.at("mu_eff"), 0.1);
  // A quarter of the production after the pre-shear.
  EXPECT_DOUBLE_EQ(p.min_strain, p.preshear_strain + 0.25 * (p.max_strain - p.preshear_strain));
  EXPECT_DOUBLE_EQ(p.check_interval_strain, 0.5);
}

TEST(CaseEarlyStop, ExplicitStrains) {
  const Case c = parse_case(with_protocol("target_uncertainty = { packing_fraction = 0.01 }\n"
                                          "check_interval_strain = 0.25\n"),
                            "quick.toml");
  EXPECT_DOUBLE_EQ(c.shear.protocol.check_interval_strain, 0.25);
}

}  // namespace
}  // namespace dembench
