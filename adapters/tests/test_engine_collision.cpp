// The binary-collision claims every engine must meet, written once and run on
// each registered engine for every case in cases/collisions/ (OpenMM's
// model), with tolerances from data/conformance.toml: momentum is conserved,
// the rebound has the nominal restitution, the contact follows Hertz (design
// §9), and reference_dem running the engine's own contact law rebounds as
// the engine does. Engine-specific law checks stay beside each adapter
// (e.g. the clamped normal force in adapters/yade/tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "conformance.hpp"
#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"
#include "engine_cell.hpp"

namespace dembench::enginetest {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> collision_cases() {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(data_root() / "cases" / "collisions"))
    if (f.path().extension() == ".toml") names.push_back(f.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Case collision_case(const std::string& name) {
  return load_case(data_root() / "cases" / "collisions" / (name + ".toml"));
}

struct Outcome {
  Vec3 va, vb;                  // velocities in the last frame
  Vec3 wa, wb;                  // angular velocities in the last frame
  long long contact_frames = 0; // frames in which the spheres overlap
  double contact_time = 0.0;
  double max_overlap = 0.0;
  double dt = 0.0;
};

Outcome measure(const Trajectory& t) {
  Outcome o;
  o.dt = t.timing.dt;
  EXPECT_GT(t.frames.size(), 10u);
  const double interval = t.frames.size() > 1 ? t.frames[1].time - t.frames[0].time : 0.0;
  for (const auto& cl : t.contacts) {
    bool touching = false;
    for (std::size_t k = 0; k < cl.size(); ++k)
      if (cl.overlap[k] > 0.0) {
        touching = true;
        o.max_overlap = std::max(o.max_overlap, cl.overlap[k]);
      }
    o.contact_frames += touching ? 1 : 0;
  }
  o.contact_time = static_cast<double>(o.contact_frames) * interval;
  o.va = t.frames.back().velocity[0];
  o.vb = t.frames.back().velocity[1];
  o.wa = t.frames.back().angular_velocity[0];
  o.wb = t.frames.back().angular_velocity[1];
  return o;
}

Outcome run_case(const std::string& engine, const std::string& name) {
  const Case c = collision_case(name);
  return measure(run(engine, c, make_collision_state(c), "collision_" + name));
}

struct Hertz {
  double tc = 0.0, delta_max = 0.0, approach = 0.0;
};

Hertz hertz(const Case& c, const State& s) {
  const auto& p = s.particles;
  const auto& ma = c.materials.at(p.material_names.at(static_cast<std::size_t>(p.material[0])));
  const auto& mb = c.materials.at(p.material_names.at(static_cast<std::size_t>(p.material[1])));
  // A frozen partner (a wall) adds no inertia: m* is the free body's mass.
  const double m_eff = p.kind[1] == ParticleKind::wall_bottom ? p.mass(0)
                                                               : p.mass(0) * p.mass(1) / (p.mass(0) + p.mass(1));
  const double r_eff = p.radius[0] * p.radius[1] / (p.radius[0] + p.radius[1]);
  const double y_eff = effective_youngs(ma, mb, c.contact.stiffness_scale);
  Hertz h;
  h.approach = (s.frames[0].velocity[0] - s.frames[0].velocity[1]).x();
  h.tc = hertz_contact_time(m_eff, r_eff, y_eff, h.approach);
  h.delta_max = std::pow(15.0 * m_eff * h.approach * h.approach / (16.0 * y_eff * std::sqrt(r_eff)), 0.4);
  return h;
}

using Param = std::tuple<std::string, std::string>;  // engine, case

class Collision : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    engine_ = std::get<0>(GetParam());
    name_ = std::get<1>(GetParam());
    if (const auto why = unavailable(engine_); !why.empty()) GTEST_SKIP() << why;
    case_ = collision_case(name_);
    state_ = make_collision_state(case_);
  }
  [[nodiscard]] double tol(const std::string& name) const { return tolerance("collision", name, engine_); }
  void explain(const std::string& name) const {
    std::printf("  %s: %s\n", name.c_str(), rationale("collision", name, engine_).c_str());
  }
  std::string engine_, name_;
  Case case_;
  State state_;

  void conserves_momentum(const Outcome& o) const;
  void rebounds_with_the_nominal_restitution(const Outcome& o) const;
  void touches_and_overlaps_as_hertz_allows(const Outcome& o) const;
  void matches_reference_dem_where_the_law_is_the_same(const Outcome& o) const;
};

void Collision::conserves_momentum(const Outcome& o) const {
  const auto& p = state_.particles;
  const Vec3 v0a = state_.frames[0].velocity[0], v0b = state_.frames[0].velocity[1];
  if (p.kind[1] == ParticleKind::wall_bottom) {
    EXPECT_EQ(o.vb.norm(), 0.0) << "a frozen wall stays put";
    return;
  }
  const Vec3 p0 = p.mass(0) * v0a + p.mass(1) * v0b;
  const Vec3 p1 = p.mass(0) * o.va + p.mass(1) * o.vb;
  explain("momentum");
  EXPECT_LE((p1 - p0).norm(), tol("momentum") * p0.norm() + 1e-15);
}

void Collision::rebounds_with_the_nominal_restitution(const Outcome& o) const {
  const double e = (o.vb - o.va).x() / hertz(case_, state_).approach;
  const double nominal = case_.contact.restitution;
  std::printf("%s %s: e = %.7f (nominal %.3f)\n", engine_.c_str(), name_.c_str(), e, nominal);
  explain("restitution");
  EXPECT_NEAR(e, nominal, tol("restitution") * nominal);
}

void Collision::touches_and_overlaps_as_hertz_allows(const Outcome& o) const {
  const Hertz h = hertz(case_, state_);
  const double t_ratio = o.contact_time / h.tc, d_ratio = o.max_overlap / h.delta_max;
  std::printf("%s %s: overlap lasts %.5f x Hertz t_c, delta_max %.5f x Hertz (dt = %.3g s)\n", engine_.c_str(),
              name_.c_str(), t_ratio, d_ratio, o.dt);
  if (case_.contact.restitution == 1.0) {
    explain("elastic_contact_time");
    explain("elastic_overlap");
    EXPECT_NEAR(t_ratio, 1.0, tol("elastic_contact_time"));
    EXPECT_NEAR(d_ratio, 1.0, tol("elastic_overlap"));
    return;
  }
  explain("damped_contact_time_max");
  explain("damped_overlap_min");
  EXPECT_GT(t_ratio, tol("damped_contact_time_min"));
  EXPECT_LT(t_ratio, tol("damped_contact_time_max"));
  EXPECT_GT(d_ratio, tol("damped_overlap_min"));
  EXPECT_LT(d_ratio, tol("damped_overlap_max"));
}

// reference_dem runs the engine's own law where it has it (the common law
// for LIGGGHTS, its emulation of YADE's for YADE: docs/contact_laws.md), and
// then the two must rebound alike: what remains is the integration.
void Collision::matches_reference_dem_where_the_law_is_the_same(const Outcome& l) const {
  const std::string reference = "reference";
  const std::string law = engine_capabilities(engine_).own_law();
  if (engine_ == reference || !unavailable(reference).empty() || !engine_capabilities(reference).runs_law(law)) {
    std::printf("%s %s: not compared with reference_dem (%s; law: %s)\n", engine_.c_str(), name_.c_str(),
                engine_ == reference ? "it is the reference" : "a law it does not run, or none to compare",
                law.c_str());
    return;
  }
  Case as_engine = case_;
  as_engine.contact.law = law;
  const Outcome r = measure(run(reference, as_engine, state_, "collision_" + name_ + "_law_" + law));
  const double scale = std::max(state_.frames[0].velocity[0].norm(), state_.frames[0].velocity[1].norm());
  const double ra = state_.particles.radius[0], rb = state_.particles.radius[1];
  std::printf("%s vs reference with law '%s', %s: rebound differs by %.2e and %.2e, spin (x R) by %.2e and "
              "%.2e of the impact speed; contact %lld vs %lld steps\n",
              engine_.c_str(), law.c_str(), name_.c_str(), (l.va - r.va).norm() / scale,
              (l.vb - r.vb).norm() / scale, ra * (l.wa - r.wa).norm() / scale, rb * (l.wb - r.wb).norm() / scale,
              l.contact_frames, r.contact_frames);
  explain("same_law_velocity");
  EXPECT_LE((l.va - r.va).norm(), tol("same_law_velocity") * scale);
  EXPECT_LE((l.vb - r.vb).norm(), tol("same_law_velocity") * scale);
  EXPECT_LE(ra * (l.wa - r.wa).norm(), tol("same_law_velocity") * scale);
  EXPECT_LE(rb * (l.wb - r.wb).norm(), tol("same_law_velocity") * scale);
  EXPECT_LE(std::abs(l.contact_frames - r.contact_frames), static_cast<long long>(tol("same_law_steps")));
}

TEST_P(Collision, MeetsTheCollisionClaims) {
  const Outcome o = run_case(engine_, name_);
  {
    SCOPED_TRACE("momentum is conserved");
    conserves_momentum(o);
  }
  {
    SCOPED_TRACE("the rebound has the nominal restitution");
    rebounds_with_the_nominal_restitution(o);
  }
  {
    SCOPED_TRACE("the contact follows Hertz");
    touches_and_overlaps_as_hertz_allows(o);
  }
  {
    SCOPED_TRACE("the same law rebounds as reference_dem does");
    matches_reference_dem_where_the_law_is_the_same(o);
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, Collision,
                         ::testing::Combine(::testing::ValuesIn(engine_names()), ::testing::ValuesIn(collision_cases())),
                         [](const auto& p) { return std::get<0>(p.param) + "_" + std::get<1>(p.param); });

}  // namespace
}  // namespace dembench::enginetest
