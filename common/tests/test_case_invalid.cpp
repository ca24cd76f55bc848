// One bad case file per validation rule (cases/SCHEMA.md, "Validation"); the
// expected message is the file's first line, "# expect: ...".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace fs = std::filesystem;
using namespace dembench;

TEST(InvalidCases, EachFixtureFailsWithItsMessage) {
  const fs::path dir = fs::path(DEMBENCH_SOURCE_DIR) / "common/tests/invalid_cases";
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(e.path().filename().string());
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(first.rfind(prefix, 0), 0u) << "fixture lacks its '# expect:' line";
    const std::string expected = first.substr(prefix.size());
    try {
      (void)load_case(e.path());
      ADD_FAILURE() << "loaded without error";
    } catch (const CaseError& err) {
      const std::string msg = err.what();
      EXPECT_NE(msg.find(expected), std::string::npos) << "message was:\n" << msg;
      EXPECT_NE(msg.find(e.path().string()), std::string::npos) << "message must name the file";
      ASSERT_FALSE(err.issues().empty());
    }
  }
  EXPECT_GE(count, 14);
}

TEST(InvalidCases, ErrorsCarryTheLineOfTheKey) {
  const std::string text = "[case]\nname = \"x\"\nkind = \"shear\"\n[materials.a]\ndensity = -1.0\n"
                           "youngs_modulus = 1e9\npoisson_ratio = 0.3\nfriction = 0.3\n"
                           "[particles]\nbed = \"a\"\nintruder = \"a\"\n[driving]\ntop_velocity = 1.0\npressure = 78.0\n";
  try {
    (void)parse_case(text, "inline.toml");
    FAIL();
  } catch (const CaseError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].line, 5);
    EXPECT_EQ(e.issues()[0].key, "materials.a.density");
    EXPECT_NE(std::string(e.what()).find("inline.toml:5"), std::string::npos);
  }
}

TEST(InvalidCases, AllProblemsAreReportedTogether) {
  const std::string text = "[case]\nname = \"x\"\nkind = \"shear\"\ncolour = 1\n[materials.a]\ndensity = -1.0\n"
                           "youngs_modulus = 1e9\npoisson_ratio = 0.7\nfriction = 0.3\n"
                           "[particles]\nbed = \"a\"\nintruder = \"a\"\n[driving]\ntop_velocity = 1.0\n";
  try {
    (void)parse_case(text, "inline.toml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_EQ(e.issues().size(), 4u) << e.what();  // colour, density, poisson, pressure
  }
}
