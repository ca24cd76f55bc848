// The early stop (docs/design.md §7) on reference_dem, the engine that
// declares Capabilities::stops_early: a stopped run is the run cut at that
// step, frame for frame and observable for observable; targets it cannot
// meet leave it running to max_strain; it never stops before min_strain.
// The tiny cell of app/tests/data keeps each run to about a second.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/run_plan.hpp"
#include "dembench/validation/early_stop.hpp"

namespace dembench {
namespace {

namespace fs = std::filesystem;
namespace dv = dembench::validation;

Case tiny_case() {
  Case c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "app/tests/data/tiny_base.toml");
  auto& sc = c.shear;
  const double strain_time = sc.geometry.bed_height / sc.driving.top_velocity;
  sc.output.frame_interval = 0.05 * strain_time;
  sc.output.wall_interval = 0.01 * strain_time;
  sc.protocol.stop_intruder_distance = 0.0;  // nothing but the early stop may end it
  sc.protocol.check_interval_strain = 0.25;
  sc.protocol.min_strain = 1.5;
  return c;
}

const State& tiny_state() {
  static const State s = prepare_shear_state(tiny_case(), {});
  return s;
}

// The tiny cell's walls are too few to hold the load within the default
// health tolerances; the early stop is the point here, not its health. No
// intruder may end the window either: the run's end must be the stop's.
dv::ExtractOptions loose_health(bool stationarity = true) {
  dv::ExtractOptions o;
  o.health_pressure_tolerance = 10.0;
  o.health_gap_drift_max = 10.0;
  o.stop_intruder_distance_d = 0.0;
  o.stationarity_test = stationarity;
  return o;
}

struct Outcome {
  Trajectory t;
  std::shared_ptr<dv::EarlyStopMonitor> monitor;
};

fs::path scratch(const std::string& tag) {
  return fs::temp_directory_path() / ("dembench_early_stop_" + tag + "_" + std::to_string(::getpid()));
}

Outcome run(const Case& c, const std::string& tag, bool stop, bool stationarity = true, bool keep = false) {
  const fs::path dir = scratch(tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto engine = make_engine("reference");
  RunOptions o;
  o.work_dir = dir / "run";
  Outcome r;
  if (stop) {
    r.monitor = std::make_shared<dv::EarlyStopMonitor>(c, loose_health(stationarity));
    o.stop_check = r.monitor;
  }
  engine->run(c, tiny_state(), dir / "t.h5", o);
  r.t = read_trajectory(dir / "t.h5");
  if (!keep) fs::remove_all(dir);
  return r;
}

Case with_targets(Case c, std::map<std::string, double> targets) {
  c.shear.protocol.target_uncertainty = std::move(targets);
  return c;
}

double stop_strain(const Case& c, const Trajectory& t) { return t.frames.back().time * dv::strain_rate(c); }

void expect_same_values(const dv::Observables& a, const dv::Observables& b) {
  ASSERT_EQ(a.values.size(), b.values.size());
  for (const auto& [name, m] : a.values) {
    SCOPED_TRACE(name);
    const auto& n = b.values.at(name);
    EXPECT_EQ(std::isnan(m.value), std::isnan(n.value));
    if (!std::isnan(m.value)) {
      EXPECT_EQ(m.value, n.value);
    }
    if (!std::isnan(m.uncertainty)) {
      EXPECT_EQ(m.uncertainty, n.uncertainty);
    }
  }
  EXPECT_EQ(a.window.t_start, b.window.t_start);
  EXPECT_EQ(a.window.t_end, b.window.t_end);
  EXPECT_EQ(a.window.frames, b.window.frames);
  EXPECT_EQ(a.health.healthy, b.health.healthy);
}

TEST(EarlyStop, ReferenceDeclaresIt) { EXPECT_TRUE(engine_capabilities("reference").stops_early); }

TEST(EarlyStop, StoppedRunIsTheRunCutAtTheSameStep) {
  const Case c = with_targets(tiny_case(), {{"packing_fraction", 0.05}, {"coordination_number", 0.2}});
  const Outcome stopped = run(c, "stopped", true);
  const RunPlan plan = make_run_plan(c, tiny_state());
  ASSERT_LT(stopped.t.timing.steps, plan.total_steps()) << stopped.monitor->reason();
  EXPECT_NE(stopped.t.timing.end_reason.find("every target_uncertainty met"), std::string::npos);
  std::cout << stopped.t.timing.end_reason << ": " << stopped.t.timing.steps << " of " << plan.total_steps()
            << " steps, " << stopped.t.frames.size() << " frames\n";
  // The same case, its max_strain ending the production at that step.
  Case cut = tiny_case();
  const long long production = stopped.t.timing.steps - plan.preshear_steps;
  cut.shear.protocol.max_strain =
      cut.shear.protocol.preshear_strain + static_cast<double>(production) * plan.dt * plan.shear_rate;
  ASSERT_EQ(make_run_plan(cut, tiny_state()).production_steps, production);
  const Outcome full = run(cut, "cut", false);
  ASSERT_EQ(stopped.t.frames.size(), full.t.frames.size());
  for (std::size_t i = 0; i < full.t.frames.size(); ++i) {
    EXPECT_EQ(stopped.t.frames[i].time, full.t.frames[i].time);
    EXPECT_EQ(stopped.t.frames[i].position, full.t.frames[i].position) << "frame " << i;
    EXPECT_EQ(stopped.t.frames[i].velocity, full.t.frames[i].velocity) << "frame " << i;
    EXPECT_EQ(stopped.t.contacts[i].overlap, full.t.contacts[i].overlap) << "frame " << i;
  }
  ASSERT_EQ(stopped.t.walls.size(), full.t.walls.size());
  for (std::size_t k = 0; k < full.t.walls.size(); ++k) EXPECT_EQ(stopped.t.walls[k].top_force, full.t.walls[k].top_force);
  const dv::Observables a = dv::extract(stopped.t, loose_health());
  const dv::Observables b = dv::extract(full.t, loose_health());
  expect_same_values(a, b);
  // The decision was taken on those very numbers.
  expect_same_values(stopped.monitor->observables(), b);
  EXPECT_EQ(a.window.end_reason, stopped.t.timing.end_reason);
  EXPECT_EQ(b.window.end_reason, "end of trajectory");
}

TEST(EarlyStop, UnreachableTargetsRunToMaxStrain) {
  const Case c = with_targets(tiny_case(), {{"packing_fraction", 1e-9}});
  const Outcome r = run(c, "unreachable", true);
  EXPECT_EQ(r.t.timing.steps, make_run_plan(c, tiny_state()).total_steps());
  EXPECT_TRUE(r.t.timing.end_reason.empty());
  EXPECT_FALSE(r.monitor->last_decision().stop);
  const auto& unmet = r.monitor->last_decision().unmet;
  EXPECT_TRUE(std::any_of(unmet.begin(), unmet.end(),
                          [](const std::string& u) { return u.find("packing_fraction") != std::string::npos; }))
      << r.monitor->reason();
}

TEST(EarlyStop, NeverBeforeMinStrain) {
  Case early = with_targets(tiny_case(), {{"packing_fraction", 0.5}});
  early.shear.protocol.min_strain = 1.0;
  // Without the stationarity test the loose target and health hold at the
  // first check: min_strain alone sets the stop.
  const Outcome a = run(early, "min_early", true, false);
  Case late = early;
  late.shear.protocol.min_strain = 2.5;
  const Outcome b = run(late, "min_late", true, false);
  ASSERT_FALSE(a.t.timing.end_reason.empty()) << a.monitor->reason();
  ASSERT_FALSE(b.t.timing.end_reason.empty()) << b.monitor->reason();
  EXPECT_LT(stop_strain(early, a.t), 2.5);
  EXPECT_GE(stop_strain(late, b.t), 2.5);
  EXPECT_LT(stop_strain(late, b.t), 2.5 + late.shear.protocol.check_interval_strain + 0.06);
}

// `dembench early-stop` replays the rule on a finished run: it must find the
// stop the run itself took, and the observables it had there.
TEST(EarlyStop, ReplayOnTheFullRunFindsTheSameStop) {
  const Case c = with_targets(tiny_case(), {{"packing_fraction", 0.05}, {"coordination_number", 0.2}});
  const Outcome stopped = run(c, "replay_stopped", true);
  const Outcome full = run(tiny_case(), "replay_full", false, true, true);
  const dv::EarlyStopReplay r = dv::replay_early_stop(scratch("replay_full") / "t.h5", c, loose_health());
  fs::remove_all(scratch("replay_full"));
  ASSERT_TRUE(r.stopped) << r.reason;
  EXPECT_EQ(r.stop_time, stopped.t.frames.back().time);
  expect_same_values(r.early, stopped.monitor->observables());
  expect_same_values(r.full, dv::extract(full.t, loose_health()));
  EXPECT_GT(r.saved_production, 0.0);
  EXPECT_LT(r.saved_production, 1.0);
}

}  // namespace
}  // namespace dembench
