// One test suite run against every registered engine (OpenMM-style): the
// same collision cases through each, checked against Hertz theory with the
// tolerances of conformance.toml.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

const fs::path kSource = DEMBENCH_SOURCE_DIR;

struct Tolerances {
  double restitution_rel = 0;
  std::array<double, 2> t_e1{}, t_e05{};
  double overlap_rel = 0;
};

Tolerances tolerances_for(const std::string& engine) {
  const auto t = toml::parse_file((kSource / "adapters/tests/conformance.toml").string());
  auto num = [&](const char* key) {
    if (auto v = t[engine][key].value<double>()) return *v;
    return t["default"][key].value<double>().value();
  };
  auto range = [&](const char* key) {
    const toml::array* a = t[engine][key].as_array();
    if (a == nullptr) a = t["default"][key].as_array();
    return std::array<double, 2>{a->get(0)->value<double>().value(), a->get(1)->value<double>().value()};
  };
  return {num("restitution_rel"), range("contact_time_ratio_e1"), range("contact_time_ratio_e05"),
          num("max_overlap_rel")};
}

struct Measured {
  double restitution = 0;    // -(relative normal velocity after)/(before)
  double contact_time = 0;   // s, frames with a contact x output interval
  double max_overlap = 0;    // m
};

Measured collide(const std::string& engine_name, const Case& c) {
  const auto engine = make_engine(engine_name);
  const fs::path dir = fs::temp_directory_path() / "dembench_conformance" / engine_name / c.name;
  fs::remove_all(dir);
  RunOptions opt;
  opt.work_dir = dir / "work";
  opt.timeout = std::chrono::seconds(120);
  const auto state = make_collision_state(c);
  const auto result = engine->run(c, state, dir / "traj.h5", opt);
  const auto t = read_trajectory(result.trajectory);
  EXPECT_GE(t.frames.size(), 10u);
  const auto& first = t.frames.front();
  const auto& last = t.frames.back();
  const double before = first.velocity[0].x() - first.velocity[1].x();
  const double after = last.velocity[0].x() - last.velocity[1].x();
  Measured m;
  m.restitution = -after / before;
  // Output every step: a frame "in contact" stands for one dt of contact.
  const double dt = t.timing.dt;
  for (const auto& cl : t.contacts)
    for (double o : cl.overlap)
      if (o > 0) {
        m.contact_time += dt;
        m.max_overlap = std::max(m.max_overlap, o);
      }
  return m;
}

class Conformance : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const auto a = make_engine(GetParam())->probe();
    ASSERT_TRUE(a.found) << a.reason;
    ASSERT_TRUE(a.runnable) << GetParam() << " is found but its adapter cannot run cases yet.";
  }
};

}  // namespace

TEST_P(Conformance, ElasticHeadOnImpactIsHertz) {
  const auto c = load_case(kSource / "cases/collisions/head_on_glass.toml");
  const auto q = derive(c);
  const auto tol = tolerances_for(GetParam());
  const auto m = collide(GetParam(), c);
  EXPECT_NEAR(m.restitution, 1.0, tol.restitution_rel);
  EXPECT_GE(m.contact_time / q.hertz_contact_time, tol.t_e1[0]);
  EXPECT_LE(m.contact_time / q.hertz_contact_time, tol.t_e1[1]);
  // delta_max for two identical spheres at relative speed v (SPEC §9).
  const double r = 0.01, mass = 2800 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double delta = std::pow(15 * (mass / 2) * 400.0 / (16 * q.effective_modulus_bed * std::sqrt(r / 2)), 0.4);
  EXPECT_NEAR(m.max_overlap, delta, tol.overlap_rel * delta);
}

TEST_P(Conformance, DissimilarPairReturnsNominalRestitution) {
  const auto c = load_case(kSource / "cases/collisions/dissimilar_e05.toml");
  const auto q = derive(c);
  const auto tol = tolerances_for(GetParam());
  const auto m = collide(GetParam(), c);
  EXPECT_NEAR(m.restitution, 0.5, tol.restitution_rel * 0.5);
  EXPECT_GE(m.contact_time / q.hertz_contact_time, tol.t_e05[0]);
  EXPECT_LE(m.contact_time / q.hertz_contact_time, tol.t_e05[1]);
}

INSTANTIATE_TEST_SUITE_P(Engines, Conformance, ::testing::Values("reference", "liggghts", "yade"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
