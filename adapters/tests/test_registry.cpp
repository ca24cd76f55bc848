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
  EXPECT_EQ(names, (std::vector<std::string>{"reference", "liggghts", "yade"}));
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
