// Every case and campaign shipped in cases/ must load cleanly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dembench/campaign.hpp"
#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {
std::vector<fs::path> shipped_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(DEMBENCH_SOURCE_DIR) / "cases"))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(ShippedCases, EveryFileLoads) {
  const auto files = shipped_files();
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      if (is_campaign_file(f)) {
        const auto c = load_campaign(f);
        EXPECT_FALSE(c.jobs.empty());
      } else {
        const auto c = load_case(f);
        const auto d = derive(c);
        EXPECT_GT(d.dt, 0.0);
        EXPECT_LE(d.dt, d.dt_stability_bound * (1 + 1e-12));
      }
    } catch (const CaseError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(ShippedCases, QuickCaseHasTheDocumentedGeometry) {
  const auto c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  const double d = c.shear.geometry.diameter;
  EXPECT_DOUBLE_EQ(d, 0.009);
  EXPECT_NEAR(c.shear.geometry.box_x / d, 10.0, 1e-12);
  EXPECT_NEAR(c.shear.geometry.box_z / d, 6.0, 1e-12);
  EXPECT_NEAR(c.shear.geometry.bed_height / d, 15.0, 1e-12);
  EXPECT_EQ(c.shear.particles.intruder_count, 8);
  EXPECT_EQ(c.shear.gravity.mode, GravityMode::modified);
  EXPECT_EQ(c.sha256().size(), 64u);
}

// Issue #14: the three gravity modes by name, "modified" when none is given.
TEST(ShippedCases, GravityModesParseByName) {
  std::ifstream in(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const auto at = text.find("mode = \"modified\"");
  ASSERT_NE(at, std::string::npos) << "cases/shear_quick.toml no longer names its gravity mode";
  const auto with = [&](const std::string& line) {
    std::string t = text;
    t.replace(at, std::string("mode = \"modified\"").size(), line);
    return parse_case(t, "quick with " + line).shear.gravity.mode;
  };
  EXPECT_EQ(with("mode = \"modified\""), GravityMode::modified);
  EXPECT_EQ(with("mode = \"intruder_weight\""), GravityMode::intruder_weight);
  EXPECT_EQ(with("mode = \"full\""), GravityMode::full);
  EXPECT_EQ(with(""), GravityMode::modified);
  EXPECT_THROW(with("mode = \"net\""), CaseError);
}
