// The generated deck: every type pair's contact law written out (this
// LAMMPS build mixes cross-type coefficients wrongly), damping per pair.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "lammps_damping.hpp"
#include "lammps_input.hpp"

namespace dembench::lammps {
namespace {

namespace fs = std::filesystem;

Deck collision_deck(const std::string& name) {
  const Case c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "collisions" / (name + ".toml"));
  return make_deck(c, make_collision_state(c), {});
}

int count(const std::string& text, const std::regex& re) {
  return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

TEST(LammpsDeck, EveryTypePairHasItsOwnPairCoeff) {
  const Deck d = collision_deck("dissimilar_e05");
  ASSERT_EQ(d.types.size(), 2u);
  EXPECT_EQ(count(d.deck, std::regex(R"(\npair_coeff 1 1 hertz/material )")), 1);
  EXPECT_EQ(count(d.deck, std::regex(R"(\npair_coeff 1 2 hertz/material )")), 1);
  EXPECT_EQ(count(d.deck, std::regex(R"(\npair_coeff 2 2 hertz/material )")), 1);
  EXPECT_EQ(d.deck.find("pair_coeff *"), std::string::npos) << "no wildcard: cross-type mixing is broken";
  EXPECT_EQ(d.deck.find("limit_damping"), std::string::npos) << "design §4 does not clamp F_n";
  EXPECT_EQ(count(d.deck, std::regex(R"(damping tsuji tangential mindlin )")), 3);
}

TEST(LammpsDeck, DampingArgumentIsTheMappedRestitution) {
  const Deck d = collision_deck("dissimilar_e05");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(d.deck, m, std::regex(R"(pair_coeff 1 2 hertz/material (\S+) (\S+) (\S+) )")));
  EXPECT_DOUBLE_EQ(std::stod(m[2].str()), tsuji_input(0.5));
}

TEST(LammpsDeck, AnElasticCaseRunsUndamped) {
  const Deck d = collision_deck("head_on_glass");
  EXPECT_NE(d.deck.find("hertz/material 48000000000 0 0.2"), std::string::npos) << d.deck;
  EXPECT_NE(d.deck.find("damping velocity tangential mindlin"), std::string::npos) << d.deck;
  EXPECT_EQ(d.deck.find("tsuji"), std::string::npos);
}

}  // namespace
}  // namespace dembench::lammps
