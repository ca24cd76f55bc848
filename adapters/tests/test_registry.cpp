// The registry holds the three engines; discovery is real: the external
// engines installed by scripts/setup.sh must be found with their versions.
#include <gtest/gtest.h>

#include <regex>

#include "dembench/engine.hpp"
#include "dembench/error.hpp"

using namespace dembench;

TEST(Registry, HoldsReferenceLiggghtsAndYade) {
  std::vector<std::string> names;
  for (const auto& e : engine_registry()) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"reference", "liggghts", "yade", "lammps"}));
  EXPECT_THROW((void)make_engine("gromacs"), EngineError);
}

TEST(Registry, ReferenceIsAlwaysAvailable) {
  const auto a = make_engine("reference")->probe();
  EXPECT_TRUE(a.found);
  EXPECT_FALSE(a.version.empty());
}

TEST(Registry, FindsLiggghtsWithItsVersion) {
  const auto a = make_engine("liggghts")->probe();
  ASSERT_TRUE(a.found) << a.reason;
  EXPECT_TRUE(std::regex_match(a.version, std::regex(R"(3\.[0-9]+\.[0-9]+)"))) << a.version;
  EXPECT_EQ(a.debian_package, "liggghts");
}

TEST(Registry, FindsYadeWithItsVersion) {
  const auto a = make_engine("yade")->probe();
  ASSERT_TRUE(a.found) << a.reason;
  EXPECT_TRUE(std::regex_search(a.version, std::regex(R"(^20[0-9]{2}\.)"))) << a.version;
  EXPECT_EQ(a.debian_package, "yade");
}

TEST(Registry, FindsLammpsWithItsVersion) {
  const auto a = make_engine("lammps")->probe();
  ASSERT_TRUE(a.found) << a.reason;
  EXPECT_TRUE(a.runnable) << a.reason;  // the GRANULAR package is in the build
  EXPECT_TRUE(std::regex_search(a.version, std::regex(R"(20[0-9]{2})"))) << a.version;
  EXPECT_EQ(a.debian_package, "lammps");
}

// Every engine declares what it can do under its own name; callers ask this,
// never the name (issue #15).
TEST(Registry, EveryEngineDeclaresItsCapabilities) {
  int baselines = 0;
  for (const auto& info : engine_registry()) {
    const Capabilities caps = info.factory()->capabilities();
    EXPECT_EQ(caps.engine, info.name);
    EXPECT_GE(caps.max_ranks, 1) << info.name;
    EXPECT_GE(caps.max_threads, 1) << info.name;
    EXPECT_TRUE(caps.supports(CaseKind::shear)) << info.name;
    EXPECT_TRUE(caps.supports(CaseKind::collision)) << info.name;
    EXPECT_FALSE(caps.contact_laws.empty()) << info.name;
    baselines += caps.reference_baseline ? 1 : 0;
  }
  EXPECT_EQ(baselines, 1);
  EXPECT_EQ(reference_engine_name(), "reference");
  EXPECT_GT(engine_capabilities("liggghts").max_ranks, 1);  // MPI
  EXPECT_EQ(engine_capabilities("yade").max_ranks, 1);
  EXPECT_THROW((void)engine_capabilities("gromacs"), EngineError);
}

TEST(Registry, ARunOnMoreRanksThanTheEngineHasIsRefusedBeforeItStarts) {
  const Case c = load_case(std::string(DEMBENCH_SOURCE_DIR) + "/cases/verification/test1_glass.toml");
  RunOptions o;
  o.ranks = 2;
  try {
    (void)make_engine("reference")->run(c, make_collision_state(c), "/nonexistent/t.h5", o);
    ADD_FAILURE() << "reference_dem accepted two MPI ranks";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("'reference'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 MPI ranks"), std::string::npos) << e.what();
  }
}

// A case that names a contact law the engine does not run is refused before
// the run, and the message names the laws it has (docs/contact_laws.md).
TEST(Registry, ACaseAskingForALawTheEngineLacksIsRefusedNamingItsLaws) {
  Case c;
  c.name = "law_check";
  c.kind = CaseKind::collision;
  for (const auto& info : engine_registry()) {
    const Capabilities caps = info.factory()->capabilities();
    EXPECT_TRUE(caps.runs_law("")) << info.name << " runs its own law when the case names none";
    EXPECT_EQ(caps.own_law(), caps.contact_laws.front());
    for (const auto& law : known_contact_laws()) {
      c.contact.law = law;
      if (caps.runs_law(law)) {
        EXPECT_NO_THROW(check_supported(caps, c)) << info.name << " " << law;
        continue;
      }
      try {
        check_supported(caps, c);
        ADD_FAILURE() << info.name << " accepted law " << law;
      } catch (const EngineError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("contact.law"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'" + law + "'"), std::string::npos) << msg;
        for (const auto& have : caps.contact_laws) EXPECT_NE(msg.find("'" + have + "'"), std::string::npos) << msg;
      }
    }
  }
  // reference_dem runs both laws; YADE runs only its own.
  EXPECT_TRUE(engine_capabilities("reference").runs_law("yade"));
  EXPECT_FALSE(engine_capabilities("yade").runs_law("liggghts"));
}
