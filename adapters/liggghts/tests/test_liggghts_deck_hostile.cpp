// Issue #17: a case name with a newline and form feeds once made LIGGGHTS
// run `touch` (its parser splits on any whitespace, \f included, and a
// newline ends the deck's comment). The deck and data-file emitters refuse
// any name outside the safe set, the free-text description never reaches
// them, and the real engine, run in a folder whose path is hostile, runs
// nothing but its deck.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "liggghts_deck.hpp"
#include "liggghts_input.hpp"

namespace dembench {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kHostile = {"x\nshell\ftouch\fPWNED\n#", "x\fshell touch PWNED", "a\rb",
                                           "$(touch PWNED)", "`touch PWNED`", "a&b", "a#b", "${x}", "a b",
                                           "a'b", "", "-x"};

Case glass() {
  return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "collisions" / "head_on_glass.toml");
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("dembench_liggghts_hostile_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> markers_under(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().rfind("PWNED", 0) == 0) found.push_back(e.path().string());
  return found;
}

TEST(LiggghtsDeckHostile, TheDeckAndDataFileEmittersRefuseAnUnsafeName) {
  Case c = glass();
  const State s = make_collision_state(c);
  std::vector<liggghts::AtomType> types;
  const auto type_of = liggghts::deck::assign_types(s.particles, types);
  const auto& f = s.frames.front();
  for (const auto& v : kHostile) {
    c.name = v;
    EXPECT_THROW((void)liggghts::make_deck(c, s, RunOptions{}), EngineError) << printable(v);
    EXPECT_THROW((void)liggghts::deck::data_file(c, s.particles, type_of, types.size(), {}, f.position,
                                                 f.velocity, f.angular_velocity),
                 EngineError)
        << printable(v);
  }
}

TEST(LiggghtsDeckHostile, TheDescriptionNeverReachesTheDeck) {
  Case c = glass();
  c.description = "$(touch PWNED) `touch PWNED` & # ${PWNED}";
  const auto d = liggghts::make_deck(c, make_collision_state(c), RunOptions{});
  EXPECT_EQ(d.deck.find("PWNED"), std::string::npos) << d.deck;
  EXPECT_EQ(d.data.find("PWNED"), std::string::npos);
  EXPECT_NE(d.deck.find("case 'head_on_glass'"), std::string::npos) << d.deck;
}

// On the real LIGGGHTS: the injection of issue #17 is refused before the
// engine starts, and a valid case run in a folder whose path holds every
// shell and LIGGGHTS special character runs and creates nothing else.
TEST(LiggghtsDeckHostile, TheRealEngineRunsNoCommandFromAHostileNameOrFolder) {
  auto engine = make_engine("liggghts");
  ASSERT_TRUE(engine->probe().runnable) << "LIGGGHTS is installed on every test machine";
  const fs::path top = scratch("run");
  RunOptions o;
  o.work_dir = top / "w ;touch PWNED1;$(touch PWNED2)`touch PWNED3`&touch PWNED4& 'q' \"d\" #x";
  o.timeout = std::chrono::seconds(60);
  Case c = glass();
  c.name = "x\nshell\ftouch\fPWNED0\n#";
  EXPECT_THROW((void)engine->run(c, make_collision_state(c), top / "bad.h5", o), EngineError);
  EXPECT_FALSE(fs::exists(o.work_dir / liggghts::kDeckFile));
  c = glass();
  const RunResult r = engine->run(c, make_collision_state(c), top / "t.h5", o);
  EXPECT_TRUE(fs::exists(r.trajectory));
  EXPECT_TRUE(markers_under(top).empty()) << markers_under(top).front();
  EXPECT_TRUE(markers_under(fs::current_path()).empty());
  fs::remove_all(top);
}

}  // namespace
}  // namespace dembench
