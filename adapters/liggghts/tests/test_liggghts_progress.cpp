// The progress relayed from a running LIGGGHTS: the last thermo row of its
// log, counted from the production marker, on log text shaped as LIGGGHTS
// 3.8 writes it (echoed commands, thermo rows, run summaries).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "liggghts_progress.hpp"

namespace dembench::liggghts {
namespace {

const std::string kPreshear = R"(# pre-shear: no gravity
run 25511
Setting up run at Thu Dec 17 10:04:56 2026

Memory usage per processor = 9.04462 Mbytes
    Step    Atoms         KinEng 
       0     6270      9.1097606 
     313     6270      9.1513345 
     626     6270      9.1102763 
)";

const std::string kProduction = R"(# production
reset_timestep 0
run 313
Setting up run at Thu Dec 17 10:05:17 2026

    Step    Atoms         KinEng 
       0     6270       8.491842 
     313     6270      8.4910648 
Loop time of 0.139922 on 1 procs for 313 steps with 6270 atoms, finish time Thu Dec 17 10:05:17 2026

Pair  time (%) = 0.0349052 (24.9462)
run 313 pre no
    Step    Atoms         KinEng 
     313     6270      8.4910648 
     626     6270      8.4811648 
)";

TEST(LiggghtsProgress, TheLastThermoRowOfTheCurrentStage) {
  EXPECT_FALSE(parse_log_progress("LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\n", false).has_value());
  const auto pre = parse_log_progress(kPreshear, false);
  ASSERT_TRUE(pre.has_value());
  EXPECT_FALSE(pre->production);
  EXPECT_EQ(pre->step, 626);
  const auto prod = parse_log_progress(kPreshear + kProduction, false);
  ASSERT_TRUE(prod.has_value());
  EXPECT_TRUE(prod->production);
  EXPECT_EQ(prod->step, 626);  // "Loop time ... for 313 steps" and "(%)" lines are not rows
}

TEST(LiggghtsProgress, TheProductionMarkerIsRememberedWhenItLeavesTheTail) {
  const auto dir = std::filesystem::temp_directory_path() / ("dembench_liggghts_progress_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto log = dir / "log.liggghts";
  std::ofstream(log) << kPreshear << kProduction;
  // A tail too short to hold the marker: only the rows after it remain.
  const auto forgot = read_log_progress(log, false, 80);
  const auto kept = read_log_progress(log, true, 80);
  ASSERT_TRUE(forgot.has_value());
  ASSERT_TRUE(kept.has_value());
  EXPECT_FALSE(forgot->production);
  EXPECT_TRUE(kept->production);
  EXPECT_EQ(kept->step, 626);
  EXPECT_FALSE(read_log_progress(dir / "absent.log", false).has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dembench::liggghts
