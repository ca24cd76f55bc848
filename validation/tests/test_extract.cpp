#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/validation/geometry.hpp"
#include "dembench/validation/observables.hpp"
#include "synthetic.hpp"

namespace dv = dembench::validation;
using dv::testing::SyntheticShear;

namespace {
dv::Observables run(const SyntheticShear& s, const dv::ExtractOptions& o = {}) {
  return dv::extract(dv::testing::make_shear_trajectory(s), dv::testing::info_for(s), o);
}
}  // namespace

TEST(Extract, LinearProfileWithNoiseGivesShearRate) {
  SyntheticShear s;
  const auto o = run(s);
  const auto& g = o.at(dv::obs::shear_rate);
  EXPECT_GT(g.uncertainty, 0.0);
  EXPECT_LT(g.uncertainty, 0.01 * s.shear_rate);
  EXPECT_NEAR(g.value, s.shear_rate, 4.0 * g.uncertainty);
  EXPECT_GE(g.blocks, 4);
  EXPECT_TRUE(std::isfinite(g.tau_int_seconds));
  EXPECT_EQ(o.window.frames, static_cast<long long>(s.frames));
  EXPECT_EQ(o.run.n_bed, s.bed_particles);
}

TEST(Extract, StartupTransientIsCutByStationarityTest) {
  SyntheticShear s;
  s.transient_factor = 1.5;
  s.t_transient = 0.3 * static_cast<double>(s.frames) * s.frame_dt;
  const auto o = run(s);
  EXPECT_GE(o.window.t_start, s.t_transient - 1e-12);
  EXPECT_LE(o.window.t_start, s.t_transient + 0.1 * static_cast<double>(s.frames) * s.frame_dt);
  EXPECT_GE(o.window.dropped_blocks, 3);
  const auto& g = o.at(dv::obs::shear_rate);
  EXPECT_NEAR(g.value, s.shear_rate, 4.0 * g.uncertainty);
}

TEST(Extract, WindowStartsAfterPreshear) {
  SyntheticShear s;
  auto info = dv::testing::info_for(s);
  info.preshear_time = 0.5;
  const auto o = dv::extract(dv::testing::make_shear_trajectory(s), info, {});
  EXPECT_GE(o.window.t_start, 0.5);
  EXPECT_EQ(o.window.stage_start, 0.5);
  EXPECT_LT(o.window.frames, static_cast<long long>(s.frames));
}

TEST(Extract, SinkingIntrudersGiveSegregationVelocity) {
  SyntheticShear s;
  s.sink_speed = 0.02;
  const auto o = run(s);
  const auto& v = o.at(dv::obs::segregation_velocity);
  // The answer: the mean of the set per-intruder speeds.
  const auto speeds = dv::testing::intruder_speeds(s);
  double mean = 0.0;
  for (double x : speeds) mean += x;
  mean /= static_cast<double>(speeds.size());
  EXPECT_NEAR(v.value, mean, 1e-3 * mean + 3.0 * v.uncertainty);
  // Sensible: about sd/sqrt(8) of the set speeds, here 0.1 v / sqrt(8).
  const double expected_err = s.sink_spread * s.sink_speed / std::sqrt(8.0);
  EXPECT_GT(v.uncertainty, 0.4 * expected_err);
  EXPECT_LT(v.uncertainty, 2.5 * expected_err);
  EXPECT_NEAR(v.spread, s.sink_spread * s.sink_speed, 0.7 * s.sink_spread * s.sink_speed);
  const auto& vb = o.at(dv::obs::segregation_velocity_dimless);
  EXPECT_NEAR(vb.value, v.value / std::sqrt(9.81 * s.d), 1e-12);
  EXPECT_DOUBLE_EQ(o.value(dv::obs::density_ratio), 2.0);
}

TEST(Extract, WindowEndsWhenAnIntruderNearsTheBottom) {
  SyntheticShear s;
  s.sink_speed = 0.15;  // reaches the bottom within the trajectory
  s.sink_spread = 0.0;
  const auto o = run(s);
  EXPECT_EQ(o.window.end_reason, "intruder near bottom wall");
  EXPECT_LT(o.window.frames, static_cast<long long>(s.frames));
}

TEST(Extract, WallForcesGivePressureStressAndFriction) {
  SyntheticShear s;
  const auto o = run(s);
  const auto& p = o.at(dv::obs::pressure);
  const auto& tt = o.at(dv::obs::shear_stress_top);
  const auto& tb = o.at(dv::obs::shear_stress_bottom);
  const auto& mu = o.at(dv::obs::mu_eff);
  EXPECT_NEAR(p.value, s.pressure, 4 * p.uncertainty + 1e-9);
  EXPECT_NEAR(tt.value, s.tau_top, 4 * tt.uncertainty + 1e-9);
  EXPECT_NEAR(tb.value, s.tau_bottom, 4 * tb.uncertainty + 1e-9);
  EXPECT_LT(p.uncertainty, 0.01 * s.pressure);
  const double mu_true = 0.5 * (s.tau_top + s.tau_bottom) / s.pressure;
  EXPECT_NEAR(mu.value, mu_true, 4 * mu.uncertainty);
  EXPECT_GT(mu.uncertainty, 0.0);
  // I = gamma_dot d sqrt(rho/P) from the measured values.
  const auto& i = o.at(dv::obs::inertia_number);
  EXPECT_NEAR(i.value, o.value(dv::obs::shear_rate) * s.d * std::sqrt(s.rho_light / p.value), 1e-12);
}

TEST(Extract, ExactWallForcesAreRecoveredExactly) {
  SyntheticShear s;
  s.force_noise = 0.0;
  const auto o = run(s);
  EXPECT_NEAR(o.value(dv::obs::pressure), s.pressure, 1e-9 * s.pressure);
  EXPECT_NEAR(o.value(dv::obs::mu_eff), 29.0 / 78.0, 1e-9);
}

TEST(Extract, KnownContactSetGivesCoordinationNumber) {
  SyntheticShear s;
  s.contacts = true;
  s.frames = 40;
  const auto o = run(s);
  EXPECT_DOUBLE_EQ(o.value(dv::obs::coordination_number), 3.0);
}

TEST(Extract, PackingFractionIsTheExactSlabVolume) {
  SyntheticShear s;
  s.frames = 20;
  const auto t = dv::testing::make_shear_trajectory(s);
  const auto o = dv::extract(t, dv::testing::info_for(s), {});
  // Independent expectation: walls' surfaces at 0 and h by construction.
  const double h = s.bed_height_d * s.d, a = 2 * s.d, b = h - 2 * s.d;
  std::vector<double> y, r;
  for (std::size_t i = 0; i < t.particles.size(); ++i) {
    y.push_back(t.frames[0].position[i].y());
    r.push_back(t.particles.radius[i]);
  }
  // Intruders move, so compare the bed alone plus the intruders' mean share.
  const double phi0 = dv::slab_packing_fraction(y, r, a, b, t.box.lx, t.box.lz);
  EXPECT_NEAR(o.value(dv::obs::packing_fraction), phi0, 1e-3);
}

TEST(Extract, FullGravityUsesTheLocalShearRate) {
  SyntheticShear s;
  auto info = dv::testing::info_for(s);
  info.full_gravity = true;
  const auto o = dv::extract(dv::testing::make_shear_trajectory(s), info, {});
  const auto& l = o.at(dv::obs::shear_rate_local);
  EXPECT_NEAR(l.value, s.shear_rate, 4 * l.uncertainty + 0.02 * s.shear_rate);
  const auto& i = o.at(dv::obs::inertia_number);
  EXPECT_NEAR(i.value, l.value * s.d * std::sqrt(s.rho_light / o.value(dv::obs::pressure)), 1e-12);
}

TEST(Extract, LocalShearRateFollowsTheIntrudersBand) {
  SyntheticShear s;
  s.upper_shear_rate = 40.0;  // twice the lower half's 20 /s
  auto info = dv::testing::info_for(s);
  info.full_gravity = true;
  const auto o = dv::extract(dv::testing::make_shear_trajectory(s), info, {});
  const auto& l = o.at(dv::obs::shear_rate_local);
  EXPECT_NEAR(l.value, 40.0, 4 * l.uncertainty + 0.02 * 40.0);
  // The global fit averages the two halves.
  EXPECT_LT(o.value(dv::obs::shear_rate), 35.0);
  EXPECT_GT(o.value(dv::obs::shear_rate), 25.0);
  EXPECT_NEAR(o.value(dv::obs::shear_rate_dimless), l.value * std::sqrt(s.d / 9.81), 1e-12);
}

TEST(Extract, JsonRoundTripKeepsEveryValue) {
  SyntheticShear s;
  s.contacts = true;
  s.frames = 40;
  const auto o = run(s);
  const auto dir = std::filesystem::path(DEMBENCH_BINARY_DIR) / ("validation_test_tmp_extract_" + std::to_string(::getpid()));
  const auto file = dir / "obs.json";
  dv::write_observables(file, o);
  const auto back = dv::read_observables(file);
  ASSERT_EQ(back.values.size(), o.values.size());
  for (const auto& [name, m] : o.values) {
    EXPECT_DOUBLE_EQ(back.at(name).value, m.value) << name;
    EXPECT_EQ(back.at(name).blocks, m.blocks) << name;
  }
  EXPECT_EQ(back.window.frames, o.window.frames);
  EXPECT_EQ(back.run.n_bed, o.run.n_bed);
  EXPECT_FALSE(dv::format_table(o).empty());
  std::filesystem::remove_all(dir);
}

TEST(Extract, RejectsTrajectoryWithoutProductionFrames) {
  SyntheticShear s;
  s.frames = 10;
  auto info = dv::testing::info_for(s);
  info.preshear_time = 100.0;
  EXPECT_THROW(dv::extract(dv::testing::make_shear_trajectory(s), info, {}), dembench::Error);
}

// Through the file format and the case text: the case's stages decide the
// window, its materials the densities (cases/shear_quick.toml matches the
// synthetic geometry: 10 d x 6 d x 15 d, d = 9 mm).
TEST(Extract, TrajectoryFileWithCaseText) {
  const auto case_file = std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml";
  const dembench::Case c = dembench::load_case(case_file);
  const double preshear = dembench::derive(c).preshear_time;
  SyntheticShear s;
  s.t0 = preshear - 0.2;  // the first 0.2 s are still pre-shear
  s.rho_heavy = 7900.0;
  s.contacts = true;
  s.frames = 80;
  s.frame_dt = 0.01;
  auto t = dv::testing::make_shear_trajectory(s);
  t.header.case_text = c.source_text;
  t.header.case_name = c.name;
  t.header.case_sha256 = c.sha256();
  t.header.engine_version = "test";
  const auto dir = std::filesystem::path(DEMBENCH_BINARY_DIR) / ("validation_test_tmp_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "traj.h5";
  dembench::write_trajectory(file, t);
  const auto back = dembench::read_trajectory(file);
  const auto o = dv::extract(back);
  EXPECT_NEAR(o.window.stage_start, preshear, 1e-12);
  EXPECT_GE(o.window.t_start, preshear - 1e-9);
  EXPECT_LE(o.window.frames, 61);
  EXPECT_EQ(o.run.case_sha256, c.sha256());
  EXPECT_DOUBLE_EQ(o.value(dv::obs::density_ratio), 7900.0 / 1300.0);
  EXPECT_GT(o.run.rigidity_kappa, 0.0);
  EXPECT_EQ(o.run.stiffness_scale, 100.0);
  const auto& g = o.at(dv::obs::shear_rate);
  EXPECT_NEAR(g.value, s.shear_rate, 4 * g.uncertainty);
  EXPECT_DOUBLE_EQ(o.value(dv::obs::coordination_number), 3.0);
  std::filesystem::remove_all(dir);
}

TEST(Extract, EmptyContactListsMeanNoCoordinationNumber) {
  SyntheticShear s;
  s.frames = 20;
  auto t = dv::testing::make_shear_trajectory(s);
  t.contacts.assign(t.frames.size(), dembench::ContactList{});
  const auto o = dv::extract(t, dv::testing::info_for(s), {});
  EXPECT_EQ(o.values.count(dv::obs::coordination_number), 0U);
}
