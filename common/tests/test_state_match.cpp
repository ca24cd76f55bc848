// A state run with a case it was not prepared for is an error (issue #17
// item 9: `box_x_d = 20` on a 10 d state ran 85,059 steps to 0 frames, and
// other intruder counts, densities or seeds ran without complaint).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "dembench/campaign.hpp"
#include "dembench/error.hpp"
#include "dembench/state_match.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

const Case& quick() {
  static const Case c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  return c;
}

// What `prepare` writes for the quick case, reduced to what the check reads.
State state_for(const Case& c) {
  State s;
  s.header.case_text = c.source_text;
  s.box.lx = c.shear.geometry.box_x;
  s.box.lz = c.shear.geometry.box_z;
  auto& p = s.particles;
  p.material_names = {"acetate", "steel"};
  const double r = 0.5 * c.shear.geometry.diameter;
  for (int i = 0; i < 20 + c.shear.particles.intruder_count; ++i) {
    const bool intruder = i >= 20;
    p.id.push_back(i);
    p.kind.push_back(intruder ? ParticleKind::intruder : ParticleKind::bed);
    p.radius.push_back(intruder ? r : r * (0.9 + 0.01 * i));
    p.density.push_back(intruder ? 7900.0 : 1300.0);
    p.material.push_back(intruder ? 1 : 0);
  }
  return s;
}

std::string mismatch(const State& s, const Case& c) {
  try {
    check_state_matches_case(s, "state.h5", c);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

Case quick_with(const std::string& key, const std::string& value) {
  return apply_overrides(quick(), {{key, value}}, "shear_quick with " + key);
}

}  // namespace

TEST(StateMatch, TheStateOfACaseMatchesItAndCasesThatShareIt) {
  EXPECT_EQ(mismatch(state_for(quick()), quick()), "");
  // Keys read only after compaction: a campaign shares one state across them.
  EXPECT_EQ(mismatch(state_for(quick()), quick_with("driving.top_velocity", "4.0")), "");
  EXPECT_EQ(mismatch(state_for(quick()), quick_with("gravity.mode", "\"full\"")), "");
  EXPECT_EQ(mismatch(state_for(quick()), quick_with("protocol.max_strain", "9.0")), "");
}

TEST(StateMatch, ABoxIntruderCountDensityOrSeedOfAnotherCaseIsAnError) {
  const State s = state_for(quick());
  EXPECT_NE(mismatch(s, quick_with("geometry.box_x_d", "20.0")).find("box length x"), std::string::npos);
  EXPECT_NE(mismatch(s, quick_with("particles.intruder_count", "4")).find("intruders: 8 in the state, 4 in the case"),
            std::string::npos);
  const auto density = mismatch(s, quick_with("materials.steel.density", "2500.0"));
  EXPECT_NE(density.find("material 'steel'"), std::string::npos) << density;
  EXPECT_NE(mismatch(s, quick_with("protocol.seed", "7")).find("[protocol] seed: 1 in the state, 7 in the case"),
            std::string::npos);
  EXPECT_NE(mismatch(s, quick_with("particles.intruder", "\"acetate\"")).find("asks for 'acetate'"),
            std::string::npos);
  const auto all = mismatch(s, quick_with("geometry.box_x_d", "20.0"));
  EXPECT_NE(all.find("Prepare a state for this case"), std::string::npos) << all;
}

TEST(StateMatch, AStateWithoutItsCaseTextIsCheckedOnItsParticles) {
  State s = state_for(quick());
  s.header.case_text.clear();
  EXPECT_EQ(mismatch(s, quick()), "");
  EXPECT_NE(mismatch(s, quick_with("geometry.diameter", "0.02")).find("radius"), std::string::npos);
}
