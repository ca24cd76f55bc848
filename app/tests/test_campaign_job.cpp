// The automatic pre-shear extension's rule (docs/design.md §7): how far a
// settling run's pre-shear is lengthened, and the case it then runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "campaign_job.hpp"
#include "dembench/case.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

Protocol protocol(double pre, double max, double max_pre) {
  Protocol p;
  p.preshear_strain = pre;
  p.max_strain = max;
  p.max_preshear_strain = max_pre;
  return p;
}

}  // namespace

TEST(Extension, NoBoundMeansNoExtension) {
  EXPECT_EQ(cli::extension_strain(protocol(3.0, 7.0, std::nan(""))), 0.0);
  EXPECT_EQ(cli::extension_strain(protocol(3.0, 7.0, 3.0)), 0.0);
}

TEST(Extension, LengthensByOneProductionUpToTheBound) {
  EXPECT_DOUBLE_EQ(cli::extension_strain(protocol(3.0, 7.0, 20.0)), 4.0);
  EXPECT_DOUBLE_EQ(cli::extension_strain(protocol(3.0, 7.0, 5.0)), 2.0);
  // The second extension from a 7 → 11 case with bound 9: 2 more.
  EXPECT_DOUBLE_EQ(cli::extension_strain(protocol(7.0, 11.0, 9.0)), 2.0);
  EXPECT_EQ(cli::extension_strain(protocol(9.0, 13.0, 9.0)), 0.0);
}

TEST(Extension, TheLengthenedCaseKeepsEverythingElse) {
  const fs::path file = fs::path(DEMBENCH_SOURCE_DIR) / "cases/campaigns/quick_base.toml";
  const Case c = load_case(file);
  const auto& p = c.shear.protocol;
  const std::string text = cli::lengthened_case_text(c.source_text, p, 4.0);
  const Case longer = parse_case(text, "lengthened");
  EXPECT_DOUBLE_EQ(longer.shear.protocol.preshear_strain, p.preshear_strain + 4.0);
  EXPECT_DOUBLE_EQ(longer.shear.protocol.max_strain, p.max_strain + 4.0);
  EXPECT_EQ(longer.shear.protocol.max_preshear_strain, p.max_preshear_strain);
  EXPECT_DOUBLE_EQ(longer.shear.driving.top_velocity, c.shear.driving.top_velocity);
  EXPECT_DOUBLE_EQ(longer.shear.output.frame_interval, c.shear.output.frame_interval);
  EXPECT_EQ(longer.shear.geometry.box_x, c.shear.geometry.box_x);
  EXPECT_NE(longer.sha256(), c.sha256());
}

// An early stop's min_strain (docs/design.md §7) moves with the pre-shear:
// left where it was, it would fall inside the lengthened pre-shear, and the
// lengthened case would be refused.
TEST(Extension, TheEarlyStopsMinStrainMovesWithThePreshear) {
  const Case tiny = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "app/tests/data/tiny_base.toml");
  std::string text = tiny.source_text;
  const std::string key = "max_strain = 4.0\n";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), key + "min_strain = 1.0\ntarget_uncertainty = { mu_eff = 0.05 }\n");
  const Case c = parse_case(text, "tiny_early_stop");
  const std::string longer_text = cli::lengthened_case_text(c.source_text, c.shear.protocol, 2.0);
  const Case longer = parse_case(longer_text, "lengthened");
  EXPECT_DOUBLE_EQ(longer.shear.protocol.min_strain, 3.0);
  EXPECT_DOUBLE_EQ(longer.shear.protocol.target_uncertainty.at("mu_eff"), 0.05);
}
