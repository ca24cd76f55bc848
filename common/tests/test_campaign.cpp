#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <unistd.h>

#include "dembench/campaign.hpp"
#include "dembench/error.hpp"

namespace fs = std::filesystem;
using namespace dembench;

TEST(Campaign, PaperMatrixExpandsToTheFullSweep) {
  const auto c = load_campaign(fs::path(DEMBENCH_SOURCE_DIR) / "cases/campaigns/paper.toml");
  std::map<std::string, int> per_sweep;
  for (const auto& j : c.jobs) per_sweep[j.sweep]++;
  EXPECT_EQ(per_sweep["pressure"], 3 * 6 * 3);
  EXPECT_EQ(per_sweep["volume"], 6 * 3);
  EXPECT_EQ(per_sweep["diameter"], 5 * 3);
  EXPECT_EQ(per_sweep["gravity"], 4 * 3);
  EXPECT_EQ(per_sweep["restitution"], 2);
  EXPECT_EQ(c.jobs.size(), 54u + 18u + 15u + 12u + 2u);
  std::set<std::string> names, hashes;
  std::set<std::tuple<double, double, std::string>> pressure_points;
  for (const auto& j : c.jobs) {
    names.insert(j.name);
    hashes.insert(j.spec.sha256());
    if (j.sweep == "pressure")
      pressure_points.emplace(j.spec.shear.driving.pressure, j.spec.shear.driving.top_velocity,
                              j.spec.shear.particles.intruder_material);
    if (j.sweep == "volume") {
      EXPECT_EQ(j.spec.shear.driving.boundary, Boundary::constant_volume);
    }
    if (j.sweep == "gravity") {
      EXPECT_EQ(j.spec.shear.gravity.mode, GravityMode::full);
    }
    if (j.sweep == "restitution") {
      EXPECT_DOUBLE_EQ(j.spec.contact.restitution, 0.7);
      EXPECT_EQ(j.spec.shear.particles.intruder_material, "steel");
    }
  }
  EXPECT_EQ(names.size(), c.jobs.size());
  EXPECT_EQ(hashes.size(), c.jobs.size());
  EXPECT_EQ(pressure_points.size(), 54u);
  EXPECT_TRUE(pressure_points.count({117.0, 3.0, "heavy_glass"}));
}

TEST(Campaign, DiameterSweepScalesLengthsGivenInDiameters) {
  const auto c = load_campaign(fs::path(DEMBENCH_SOURCE_DIR) / "cases/campaigns/paper.toml");
  for (const auto& j : c.jobs)
    if (j.sweep == "diameter") {
      const auto& g = j.spec.shear.geometry;
      EXPECT_NEAR(g.box_x / g.diameter, 20.0, 1e-9);
      EXPECT_NEAR(g.bed_height / g.diameter, 15.0, 1e-9);
    }
}

TEST(Campaign, AJobWithABadOverrideNamesTheCampaignAndJob) {
  const fs::path dir = fs::temp_directory_path() / "dembench_campaign_test";
  fs::create_directories(dir);
  fs::copy_file(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml", dir / "base.toml",
                fs::copy_options::overwrite_existing);
  {
    std::ofstream f(dir / "bad.toml");
    f << "[campaign]\nname = \"bad\"\nbase = \"base.toml\"\n[[sweep]]\nname = \"s\"\n"
         "[sweep.vary]\n\"driving.top_velocity\" = [1.0, -2.0]\n";
  }
  try {
    (void)load_campaign(dir / "bad.toml");
    FAIL();
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("job s-001"), std::string::npos) << m;
    EXPECT_NE(m.find("top_velocity must be positive"), std::string::npos) << m;
  }
}

// A sweep's declared engines: its jobs run on those alone.
TEST(Campaign, ReproductionSubsetIsDeclaredPerSweep) {
  const auto c = load_campaign(fs::path(DEMBENCH_SOURCE_DIR) / "cases/campaigns/reproduce.toml");
  std::map<std::string, int> on;
  for (const auto& j : c.jobs)
    for (const char* e : {"reference", "liggghts", "yade"})
      if (j.runs_on(e)) on[e]++;
  EXPECT_EQ(on["reference"], static_cast<int>(c.jobs.size()));
  EXPECT_EQ(on["liggghts"], 6);  // four rates spanning I_c with steel, three densities at U = 2
  EXPECT_EQ(on["yade"], 6);
  std::set<double> steel_rates;
  for (const auto& j : c.jobs)
    if (j.runs_on("yade") && j.spec.shear.particles.intruder_material == "steel")
      steel_rates.insert(j.spec.shear.driving.top_velocity);
  EXPECT_EQ(steel_rates.size(), 4u);
}

TEST(Campaign, SweepEnginesMustBeANonEmptyListOfNames) {
  const auto dir = fs::temp_directory_path() / ("dembench-sweep-engines-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(DEMBENCH_SOURCE_DIR) / "cases/campaigns/quick_base.toml", dir / "base.toml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "c.toml") << "[campaign]\nname = \"c\"\nbase = \"base.toml\"\n"
                                   "[[sweep]]\nname = \"s\"\nengines = []\n"
                                   "[sweep.vary]\n\"driving.top_velocity\" = [1.0]\n";
  try {
    (void)load_campaign(dir / "c.toml");
    ADD_FAILURE() << "an empty engines list was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.s.engines"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
