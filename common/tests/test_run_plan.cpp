// The run plan (issue #15): one gap, one rounding rule, the start profile,
// the load and the per-pair contacts, computed once for every engine; and
// the capability check that refuses a case before its run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/run_plan.hpp"

using namespace dembench;

namespace {

namespace fs = std::filesystem;

Case quick_case() { return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml"); }

void add(State& s, ParticleKind kind, std::int32_t material, double radius, const Vec3& x) {
  auto& p = s.particles;
  p.id.push_back(static_cast<std::int64_t>(p.id.size()));
  p.kind.push_back(kind);
  p.radius.push_back(radius);
  p.density.push_back(1300.0);
  p.material.push_back(material);
  s.frames.front().position.push_back(x);
  s.frames.front().velocity.push_back(Vec3(0.0, 0.3, 0.0));
  s.frames.front().angular_velocity.push_back(Vec3::Zero());
}

// Walls of spheres of radius 0.0045 with the lowest bottom centre at 0.004
// and the highest top centre at 0.15 (a lower top-wall sphere, as a fin,
// must not count): y_bottom = 0.0085, y_top = 0.1455.
State small_shear_state(const Case& c) {
  State s;
  s.particles.material_names = {"acetate", "steel"};
  s.frames.emplace_back();
  s.box.lx = c.shear.geometry.box_x;
  s.box.lz = c.shear.geometry.box_z;
  s.box.y_min = 0.0;
  s.box.y_max = 0.16;
  add(s, ParticleKind::wall_bottom, 0, 0.0045, Vec3(0.0, 0.004, 0.0));
  add(s, ParticleKind::wall_bottom, 0, 0.0045, Vec3(0.009, 0.006, 0.0));
  add(s, ParticleKind::wall_top, 0, 0.0045, Vec3(0.0, 0.15, 0.0));
  add(s, ParticleKind::wall_top, 0, 0.0045, Vec3(0.009, 0.14, 0.0));
  add(s, ParticleKind::bed, 0, 0.0045, Vec3(0.02, 0.05, 0.01));
  add(s, ParticleKind::intruder, 1, 0.0045, Vec3(0.03, 0.12, 0.02));
  return s;
}

}  // namespace

TEST(RunPlan, OneRoundingRuleForEveryDuration) {
  EXPECT_EQ(steps_for(0.0, 1e-3), 0);
  EXPECT_EQ(steps_for(-1.0, 1e-3), 0);
  EXPECT_EQ(steps_for(1e-5, 1e-3), 1);      // a positive duration runs at least one step
  EXPECT_EQ(steps_for(1.0, 1e-3), 1000);    // exact multiples stay exact
  EXPECT_EQ(steps_for(1.0004, 1e-3), 1000); // nearest, not up
  EXPECT_EQ(steps_for(1.0006, 1e-3), 1001);
}

TEST(RunPlan, MeasuresTheGapBetweenTheWallSurfaces) {
  const Case c = quick_case();
  const State s = small_shear_state(c);
  const WallPlanes w = measure_wall_planes(s);
  EXPECT_DOUBLE_EQ(w.y_bottom, 0.004 + 0.0045);
  EXPECT_DOUBLE_EQ(w.y_top, 0.15 - 0.0045);
  EXPECT_DOUBLE_EQ(w.gap(), w.y_top - w.y_bottom);
  State no_top = s;
  no_top.particles.kind[2] = no_top.particles.kind[3] = ParticleKind::bed;
  EXPECT_THROW((void)measure_wall_planes(no_top), EngineError);
}

TEST(RunPlan, ShearStagesProfileAndLoadComeFromTheStateAndDerive) {
  const Case c = quick_case();
  const State s = small_shear_state(c);
  const DerivedQuantities q = derive(c);
  const RunPlan p = make_run_plan(c, s);
  const double h = 0.1455 - 0.0085;
  EXPECT_DOUBLE_EQ(p.dt, q.dt);
  EXPECT_DOUBLE_EQ(p.gap, h);
  EXPECT_DOUBLE_EQ(p.shear_rate, 1.0 / h);
  EXPECT_EQ(p.preshear_steps, std::llround(5.0 * h / q.dt));
  EXPECT_EQ(p.production_steps, std::llround(15.0 * h / q.dt));
  EXPECT_EQ(p.frame_every, std::llround(c.shear.output.frame_interval / q.dt));
  EXPECT_EQ(p.wall_every, std::llround(c.shear.output.wall_interval / q.dt));
  EXPECT_TRUE(p.write_output);
  EXPECT_FALSE(p.capped);
  EXPECT_DOUBLE_EQ(p.load, q.load);
  EXPECT_DOUBLE_EQ(p.top_wall_mass, q.top_wall_mass);
  EXPECT_DOUBLE_EQ(p.intruder_gravity, q.intruder_gravity);
  EXPECT_DOUBLE_EQ(p.bed_gravity, 0.0);
  ASSERT_TRUE(p.stop_height.has_value());
  EXPECT_DOUBLE_EQ(*p.stop_height, 0.0085 + 2.0 * 0.009);
  EXPECT_DOUBLE_EQ(p.skin, 0.1 * 0.009);
  // Linear profile for the free bodies, U for the top wall, rest for the bottom.
  ASSERT_EQ(p.velocity.size(), s.particles.size());
  EXPECT_EQ(p.velocity[0], Vec3::Zero());
  EXPECT_EQ(p.velocity[2], Vec3(1.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(p.velocity[4].x(), (0.05 - 0.0085) / h);
  EXPECT_DOUBLE_EQ(p.velocity[4].y(), 0.0);
  EXPECT_DOUBLE_EQ(p.angular_velocity[5].z(), -0.5 / h);
}

TEST(RunPlan, MaterialsArePerStateOrderAndPairsFollowTheMixingRules) {
  Case c = quick_case();
  c.materials.at("steel").friction = 0.2;
  const RunPlan p = make_run_plan(c, small_shear_state(c));
  ASSERT_EQ(p.materials.size(), 2u);
  EXPECT_EQ(p.materials[1].name, "steel");
  EXPECT_DOUBLE_EQ(p.materials[0].youngs, 2.9e9 / 100.0);
  const auto& ab = p.pairs[0][1];
  EXPECT_DOUBLE_EQ(ab.youngs, effective_youngs(c.materials.at("acetate"), c.materials.at("steel"), 100.0));
  EXPECT_DOUBLE_EQ(ab.shear, effective_shear(c.materials.at("acetate"), c.materials.at("steel"), 100.0));
  EXPECT_DOUBLE_EQ(ab.friction, 0.2);
  EXPECT_DOUBLE_EQ(p.pairs[0][0].friction, 0.3);
  EXPECT_DOUBLE_EQ(ab.restitution, 0.9);
}

TEST(RunPlan, SkinFallsBackOnce) {
  Case c = quick_case();
  c.shear.time.skin = 0.0;
  EXPECT_DOUBLE_EQ(shear_skin(c), kDefaultSkinFraction * 0.009);
  EXPECT_DOUBLE_EQ(make_run_plan(c, small_shear_state(c)).skin, kDefaultSkinFraction * 0.009);
  c.shear.time.skin = 0.002;
  EXPECT_DOUBLE_EQ(make_run_plan(c, small_shear_state(c)).skin, 0.002);
}

TEST(RunPlan, AStepCapCutsTheStagesInOrderAndTurnsOutputOff) {
  const Case c = quick_case();
  const State s = small_shear_state(c);
  const RunPlan full = make_run_plan(c, s);
  RunOptions o;
  o.max_steps = full.preshear_steps + 7;
  const RunPlan p = make_run_plan(c, s, o);
  EXPECT_EQ(p.preshear_steps, full.preshear_steps);
  EXPECT_EQ(p.production_steps, 7);
  EXPECT_TRUE(p.capped);
  EXPECT_FALSE(p.write_output);
  o.max_steps = 3;
  const RunPlan q = make_run_plan(c, s, o);
  EXPECT_EQ(q.preshear_steps, 3);
  EXPECT_EQ(q.production_steps, 0);
}

TEST(RunPlan, RefusesAStateItCannotRunFrom) {
  const Case c = quick_case();
  State s = small_shear_state(c);
  s.box.lx = 0.0;
  EXPECT_THROW((void)make_run_plan(c, s), EngineError);
  State unknown = small_shear_state(c);
  unknown.particles.material_names[1] = "unobtainium";
  try {
    (void)make_run_plan(c, unknown);
    ADD_FAILURE() << "an unknown material was accepted";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("unobtainium"), std::string::npos) << e.what();
  }
  State two = small_shear_state(c);
  two.frames.push_back(two.frames.front());
  EXPECT_THROW((void)make_run_plan(c, two), EngineError);
}

TEST(RunPlan, CollisionRunsItsDurationWithOneRule) {
  const Case c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "verification" / "test1_glass.toml");
  const State s = make_collision_state(c);
  const DerivedQuantities q = derive(c);
  const RunPlan p = make_run_plan(c, s);
  EXPECT_EQ(p.kind, CaseKind::collision);
  EXPECT_EQ(p.preshear_steps, 0);
  EXPECT_EQ(p.production_steps, steps_for(q.collision_duration, q.dt));
  EXPECT_TRUE(p.initial_frame);
  EXPECT_TRUE(p.contacts);
  EXPECT_GE(p.frame_every, 1);
  EXPECT_EQ(p.velocity, s.frames.front().velocity);
  const double rmin = std::min(s.particles.radius[0], s.particles.radius[1]);
  EXPECT_DOUBLE_EQ(p.skin, kDefaultSkinFraction * rmin);
}

namespace {

Capabilities shear_only_engine() {
  Capabilities caps;
  caps.engine = "toy";
  caps.case_kinds = {CaseKind::shear};
  caps.gravity_modes = {GravityMode::modified};
  caps.boundaries = {Boundary::constant_pressure};
  return caps;
}

std::string refusal(const Capabilities& caps, const Case& c, const RunOptions& o = {}) {
  try {
    check_supported(caps, c, o);
  } catch (const EngineError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(Capabilities, ASupportedCasePasses) {
  EXPECT_EQ(refusal(shear_only_engine(), quick_case()), "");
}

TEST(Capabilities, RefusalsNameEngineKeyAndValue) {
  Case c = quick_case();
  c.shear.driving.boundary = Boundary::constant_volume;
  const std::string b = refusal(shear_only_engine(), c);
  EXPECT_NE(b.find("'toy'"), std::string::npos) << b;
  EXPECT_NE(b.find("driving.boundary"), std::string::npos) << b;
  EXPECT_NE(b.find("'constant_volume'"), std::string::npos) << b;
  EXPECT_NE(b.find("'constant_pressure'"), std::string::npos) << b;  // what it supports

  c = quick_case();
  c.shear.gravity.mode = GravityMode::full;
  const std::string g = refusal(shear_only_engine(), c);
  EXPECT_NE(g.find("gravity.mode"), std::string::npos) << g;
  EXPECT_NE(g.find("'full'"), std::string::npos) << g;

  c = quick_case();
  c.kind = CaseKind::collision;
  const std::string k = refusal(shear_only_engine(), c);
  EXPECT_NE(k.find("case.kind"), std::string::npos) << k;
  EXPECT_NE(k.find("'collision'"), std::string::npos) << k;
}

TEST(Capabilities, RanksBeyondTheEnginesAreRefusedAndClamped) {
  Capabilities caps = shear_only_engine();
  RunOptions o;
  o.ranks = 4;
  const std::string r = refusal(caps, quick_case(), o);
  EXPECT_NE(r.find("4 MPI ranks"), std::string::npos) << r;
  EXPECT_EQ(caps.ranks_for(4), 1);
  caps.max_ranks = 64;
  EXPECT_EQ(refusal(caps, quick_case(), o), "");
  EXPECT_EQ(caps.ranks_for(4), 4);
  EXPECT_EQ(caps.ranks_for(0), 1);
}
