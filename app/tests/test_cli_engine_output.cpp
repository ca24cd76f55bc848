// No command prints an engine's raw output unless asked (issue #18, part
// 5): a short LIGGGHTS collision through `dembench run` writes its summary
// line alone to stdout, and LIGGGHTS's own output only with --verbose.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Output {
  int status = -1;
  std::string out, err;
};

Output run_collision(const fs::path& dir, const std::string& extra) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = std::string("'") + DEMBENCH_EXE + "' run '" + DEMBENCH_SOURCE_DIR +
                          "/cases/collisions/head_on_glass.toml' --engine liggghts -o '" +
                          (dir / "traj.h5").string() + "' " + extra + " > '" + (dir / "out.txt").string() +
                          "' 2> '" + (dir / "err.txt").string() + "'";
  Output o;
  o.status = std::system(cmd.c_str());
  o.out = read(dir / "out.txt");
  o.err = read(dir / "err.txt");
  return o;
}

}  // namespace

TEST(CliEngineOutput, LiggghtsOutputStaysInItsLogUnlessVerbose) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / ("cli_engine_output_" + std::to_string(::getpid()));
  const Output quiet = run_collision(dir / "quiet", "");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  // The summary line alone: "TRAJ: N steps of DT s on liggghts (...)".
  EXPECT_EQ(quiet.out.find('\n'), quiet.out.size() - 1) << quiet.out;
  EXPECT_NE(quiet.out.find("steps of"), std::string::npos) << quiet.out;
  for (const auto* text : {&quiet.out, &quiet.err})
    EXPECT_EQ(text->find("LIGGGHTS"), std::string::npos) << *text;
  const Output verbose = run_collision(dir / "verbose", "--verbose");
  ASSERT_EQ(verbose.status, 0) << verbose.err;
  EXPECT_NE(verbose.out.find("LIGGGHTS"), std::string::npos) << verbose.out;
  fs::remove_all(dir);
}
