// Issue #14, item 3: every engine applies the gravity mode's accelerations
// of derive() as F_y = -m a during the production, one per kind of free
// particle. An intruder and a bed particle float in the middle of an empty
// cell, touching nothing; their accelerations, fitted from the engine's own
// common trajectory, must be the mode's: g (1 - rho_l/rho_h) on the
// intruder for "modified", g for "intruder_weight" and "full", and g on the
// bed particle for "full" alone.
//
// The fall must also start with the production: no gravity in the
// pre-shear. Every engine integrates a constant force exactly (velocity Verlet in
// reference_dem and LIGGGHTS, leapfrog in YADE: positions on a parabola,
// velocities on a line), so what is left is rounding: the tolerance is
// 1e-9 of g, far below any slip of a factor such as 1 - rho_l/rho_h.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include <Eigen/Dense>

#include "engine_cell.hpp"

namespace dembench::enginetest {
namespace {

constexpr double kTolerance = 1e-9;  // relative to g
constexpr long long kPreshearSteps = 10;
constexpr long long kProductionSteps = 400;
constexpr long long kSampleEvery = 40;

// Least-squares polynomial of degree D through (t, y), by its normal
// equations in u = (t - t0) / scale, centred and scaled so they stay well
// conditioned. Returns the coefficients of u^0..u^D.
template <int D>
Eigen::Matrix<double, D + 1, 1> poly_fit(const std::vector<double>& t, const std::vector<double>& y,
                                         double t0, double scale) {
  Eigen::Matrix<double, D + 1, D + 1> a = Eigen::Matrix<double, D + 1, D + 1>::Zero();
  Eigen::Matrix<double, D + 1, 1> b = Eigen::Matrix<double, D + 1, 1>::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double u = (t[i] - t0) / scale;
    Eigen::Matrix<double, D + 1, 1> powers;
    for (int k = 0; k <= D; ++k) powers(k) = std::pow(u, k);
    a += powers * powers.transpose();
    b += powers * y[i];
  }
  return a.fullPivLu().solve(b);
}

struct Measured {
  double from_positions = 0.0;   // -2 c2 of y(t) = c0 + c1 t + c2 t^2
  double from_velocities = 0.0;  // -dv_y/dt
  double fall_start = 0.0;       // s, the parabola's vertex: when v_y was 0
};

// The downward acceleration of particle `row` over the production frames.
Measured downward_acceleration(const Trajectory& t, std::size_t row) {
  const std::size_t n = t.frames.size();
  if (n < 3) return {};
  std::vector<double> time(n), y(n), vy(n);
  for (std::size_t k = 0; k < n; ++k) {
    time[k] = t.frames[k].time;
    y[k] = t.frames[k].position[row].y();
    vy[k] = t.frames[k].velocity[row].y();
  }
  const double t0 = 0.5 * (time[0] + time[n - 1]);
  const double scale = 0.5 * (time[n - 1] - time[0]);
  Measured m;
  const auto parabola = poly_fit<2>(time, y, t0, scale);
  m.from_positions = -2.0 * parabola(2) / (scale * scale);
  m.from_velocities = -poly_fit<1>(time, vy, t0, scale)(1) / scale;
  m.fall_start = t0 - scale * parabola(1) / (2.0 * parabola(2));
  return m;
}

std::size_t row_of(const Trajectory& t, ParticleKind kind) {
  for (std::size_t i = 0; i < t.particles.size(); ++i)
    if (t.particles.kind[i] == kind) return i;
  ADD_FAILURE() << "the trajectory holds no particle of kind " << to_string(kind);
  return 0;
}

class FreeFall : public ::testing::TestWithParam<std::tuple<std::string, GravityMode>> {};

TEST_P(FreeFall, EachKindFallsAtItsModesAcceleration) {
  const auto& [engine, mode] = GetParam();
  if (const auto why = unavailable(engine); !why.empty()) GTEST_SKIP() << why;
  Case c = empty_cell_case(mode);
  set_steps(c, kPreshearSteps, kProductionSteps, kSampleEvery);
  const CellPlanes p = cell_planes(c);
  const double d = c.shear.geometry.diameter, mid = 0.5 * (p.y_bottom + p.y_top);
  const State s = empty_cell_state(c, {{ParticleKind::intruder, Vec3(1.0 * d, mid, 1.0 * d)},
                                       {ParticleKind::bed, Vec3(3.0 * d, mid, 3.0 * d)}});
  const Trajectory t = run(engine, c, s, to_string(mode));
  ASSERT_GE(t.frames.size(), 5u) << engine << " wrote too few frames to fit";
  const DerivedQuantities q = derive(c);
  const double g = c.shear.gravity.g;
  for (const auto& [kind, expected] : {std::pair{ParticleKind::intruder, q.intruder_gravity},
                                       std::pair{ParticleKind::bed, q.bed_gravity}}) {
    const std::size_t row = row_of(t, kind);
    for (const auto& frame_contacts : t.contacts)
      for (const auto& pair : frame_contacts.pair)
        ASSERT_TRUE(pair[0] != static_cast<std::int64_t>(row) && pair[1] != static_cast<std::int64_t>(row))
            << "the free sphere touched something";
    const Measured m = downward_acceleration(t, row);
    std::printf("%s %s %s: a = %.15g (positions), %.15g (velocities), expected %.15g m/s^2; "
                "fall from t = %.4g dt\n",
                engine.c_str(), to_string(mode), to_string(kind), m.from_positions, m.from_velocities,
                expected, m.fall_start / q.dt);
    EXPECT_NEAR(m.from_positions, expected, kTolerance * g) << engine << " " << to_string(kind);
    EXPECT_NEAR(m.from_velocities, expected, kTolerance * g) << engine << " " << to_string(kind);
    // No gravity before the production, and all of it from its first
    // step: the parabola's vertex is the production's start, in velocity
    // Verlet; YADE's leapfrog kicks from v(t - dt/2), which puts the vertex
    // half a step earlier (adapters/yade/README.md).
    if (expected > 0.0) {
      const double lag = engine == "yade" ? -0.5 : 0.0;
      EXPECT_NEAR(m.fall_start / q.dt, static_cast<double>(kPreshearSteps) + lag, 0.01)
          << engine << " " << to_string(kind) << ": the fall did not start with the production";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Engines, FreeFall,
    ::testing::Combine(::testing::ValuesIn(engine_names()),
                       ::testing::Values(GravityMode::modified, GravityMode::intruder_weight,
                                         GravityMode::full)),
    [](const ::testing::TestParamInfo<FreeFall::ParamType>& p) {
      return std::get<0>(p.param) + "_" + to_string(std::get<1>(p.param));
    });

}  // namespace
}  // namespace dembench::enginetest
