// Binary collisions through the whole adapter (deck, real /usr/bin/liggghts,
// converter) against Hertz theory (design §9), the nominal restitution, and —
// when this build's reference engine runs — reference_dem, which implements
// the same law and integrator (design §4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  Vec3 va, vb;             // velocities in the last frame
  double contact_time = 0.0;
  long long contact_frames = 0;
  double max_overlap = 0.0;
  double dt = 0.0;
};

fs::path case_file(const std::string& name) {
  return fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "collisions" / (name + ".toml");
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("dembench_liggghts_collision_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Outcome run(Engine& engine, const Case& c, const State& s, const fs::path& dir) {
  RunOptions o;
  o.work_dir = dir / engine.name();
  o.timeout = std::chrono::seconds(120);
  const auto out = dir / (engine.name() + ".h5");
  engine.run(c, s, out, o);
  TrajectoryReader r(out);
  Outcome res;
  res.dt = r.timing().dt;
  const auto times = r.frame_times();
  EXPECT_GT(times.size(), 10u);
  const double interval = times.size() > 1 ? times[1] - times[0] : 0.0;
  for (std::size_t f = 0; f < r.frame_count(); ++f) {
    const ContactList cl = r.contacts(f);
    bool touching = false;
    for (std::size_t k = 0; k < cl.size(); ++k)
      if (cl.overlap[k] > 0.0) {
        touching = true;
        res.max_overlap = std::max(res.max_overlap, cl.overlap[k]);
      }
    res.contact_frames += touching ? 1 : 0;
  }
  res.contact_time = static_cast<double>(res.contact_frames) * interval;
  const Frame last = r.frame(r.frame_count() - 1);
  res.va = last.velocity[0];
  res.vb = last.velocity[1];
  return res;
}

struct Theory {
  double m_eff, r_eff, y_eff, v, tc, delta_max;
};

Theory hertz(const Case& c, const State& s) {
  const auto& p = s.particles;
  const auto& ma = c.materials.at(p.material_names.at(static_cast<std::size_t>(p.material[0])));
  const auto& mb = c.materials.at(p.material_names.at(static_cast<std::size_t>(p.material[1])));
  Theory t{};
  // A frozen partner (a wall) adds no inertia: m* is the free body's mass.
  t.m_eff = p.kind[1] == ParticleKind::wall_bottom ? p.mass(0)
                                                   : p.mass(0) * p.mass(1) / (p.mass(0) + p.mass(1));
  t.r_eff = p.radius[0] * p.radius[1] / (p.radius[0] + p.radius[1]);
  t.y_eff = effective_youngs(ma, mb, c.contact.stiffness_scale);
  t.v = (s.frames[0].velocity[0] - s.frames[0].velocity[1]).x();
  t.tc = hertz_contact_time(t.m_eff, t.r_eff, t.y_eff, t.v);
  t.delta_max = std::pow(15.0 * t.m_eff * t.v * t.v / (16.0 * t.y_eff * std::sqrt(t.r_eff)), 0.4);
  return t;
}

class LiggghtsCollision : public ::testing::TestWithParam<const char*> {};

TEST_P(LiggghtsCollision, AgreesWithHertzTheoryAndNominalRestitution) {
  auto engine = make_engine("liggghts");
  ASSERT_TRUE(engine->probe().runnable) << engine->probe().reason;
  const Case c = load_case(case_file(GetParam()));
  const State s = make_collision_state(c);
  const auto dir = scratch(GetParam());
  const Outcome o = run(*engine, c, s, dir);
  const Theory t = hertz(c, s);
  const auto& p = s.particles;
  const Vec3 v0a = s.frames[0].velocity[0], v0b = s.frames[0].velocity[1];

  const bool wall = p.kind[1] == ParticleKind::wall_bottom;
  if (wall) {
    // A frozen wall stays put.
    EXPECT_EQ(o.vb.norm(), 0.0);
  } else {
    // Momentum is conserved exactly by a pair force.
    const Vec3 p0 = p.mass(0) * v0a + p.mass(1) * v0b;
    const Vec3 p1 = p.mass(0) * o.va + p.mass(1) * o.vb;
    EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-9 * p0.norm() + 1e-15);
  }
  // Restitution: separation speed / approach speed = nominal e.
  const double e = (o.vb - o.va).x() / t.v;
  EXPECT_NEAR(e, c.contact.restitution, 2e-3 * c.contact.restitution);
  std::printf("%s: e = %.7f (nominal %.3f), t_c = %.5g s = %.5f x Hertz, delta_max = %.5f x Hertz, "
              "dt = %.3g s\n",
              GetParam(), e, c.contact.restitution, o.contact_time, o.contact_time / t.tc,
              o.max_overlap / t.delta_max, o.dt);
  // Contact time: Hertz's for e = 1; LIGGGHTS's unclamped normal force
  // lengthens it by ~1 % at e = 0.9 and ~9 % at e = 0.5.
  if (c.contact.restitution == 1.0) {
    EXPECT_NEAR(o.contact_time, t.tc, 0.01 * t.tc);
    EXPECT_NEAR(o.max_overlap, t.delta_max, 0.01 * t.delta_max);
  } else {
    EXPECT_GT(o.contact_time, t.tc);
    EXPECT_LT(o.contact_time, 1.15 * t.tc);
    EXPECT_LT(o.max_overlap, t.delta_max);
    EXPECT_GT(o.max_overlap, 0.7 * t.delta_max);
  }
  fs::remove_all(dir);
}

TEST_P(LiggghtsCollision, AgreesWithReferenceDem) {
  auto reference = make_engine("reference");
  if (!reference->probe().runnable)
    GTEST_SKIP() << "The reference engine is not runnable in this build: " << reference->probe().reason;
  auto engine = make_engine("liggghts");
  const Case c = load_case(case_file(GetParam()));
  const State s = make_collision_state(c);
  const auto dir = scratch(std::string(GetParam()) + "_vs_reference");
  const Outcome l = run(*engine, c, s, dir);
  const Outcome r = run(*reference, c, s, dir);
  // Same law, same integrator: rebound velocities to 1e-6 relative, contact
  // time within one time step.
  const double scale = std::max(s.frames[0].velocity[0].norm(), s.frames[0].velocity[1].norm());
  std::printf("%s vs reference: rebound velocity differs by %.2e and %.2e of the impact speed; "
              "contact %lld vs %lld steps\n",
              GetParam(), (l.va - r.va).norm() / scale, (l.vb - r.vb).norm() / scale,
              l.contact_frames, r.contact_frames);
  EXPECT_NEAR(l.va.x(), r.va.x(), 1e-6 * scale);
  EXPECT_NEAR(l.vb.x(), r.vb.x(), 1e-6 * scale);
  EXPECT_LE(std::abs(l.contact_frames - r.contact_frames), 1);
  EXPECT_NEAR(l.contact_time, r.contact_time, 1.0001 * l.dt);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, LiggghtsCollision,
                         ::testing::Values("head_on_glass", "head_on_limestone", "dissimilar_e05",
                                           "oblique_wall_glass"));

}  // namespace
}  // namespace dembench
