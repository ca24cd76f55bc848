// Conservation laws: energy for e = 1, mu = 0 in a dense box (bounded
// drift), and total momentum to round-off without walls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>

#include "rdem/error.hpp"
#include "dense_block.hpp"
#include "test_support.hpp"

namespace rdem::test {
namespace {

// Kinetic plus elastic energy, the latter (8/15) Y* sqrt(R*) delta^(5/2)
// per contact, recomputed here from positions.
double total_energy(const Simulation& sim) {
  const auto pos = sim.positions();
  const double y = law::effective_youngs(kE, 0.3, kE, 0.3);
  const double lx = sim.config().lx, lz = sim.config().lz;
  double pot = 0.0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    for (std::size_t j = i + 1; j < sim.size(); ++j) {
      if (sim.group(i) != Group::free && sim.group(j) != Group::free) continue;
      double dx = pos[i][0] - pos[j][0], dy = pos[i][1] - pos[j][1], dz = pos[i][2] - pos[j][2];
      dx -= lx * std::round(dx / lx);
      dz -= lz * std::round(dz / lz);
      const double d = sim.radius(i) + sim.radius(j) - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (d > 0)
        pot += 8.0 / 15.0 * y * std::sqrt(law::effective_radius(sim.radius(i), sim.radius(j))) *
               std::pow(d, 2.5);
    }
  return sim.kinetic_energy() + pot;
}

TEST(Conservation, EnergyIsConservedForElasticFrictionlessContacts) {
  Simulation sim(periodic_config(1.0, 0.0), dense_block(true, 4));
  sim.setup();
  const double e0 = total_energy(sim);
  double worst = 0.0;
  for (int block = 0; block < 20; ++block) {
    for (int k = 0; k < 500; ++k) sim.step();
    worst = std::max(worst, std::fabs(total_energy(sim) - e0) / e0);
  }
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(sim.rebuilds(), 5);
}

TEST(Conservation, MomentumIsConservedWithoutWalls) {
  for (const int threads : {1, 2}) {
    Config c = periodic_config(0.7, 0.5);
    c.threads = threads;
    Simulation sim(c, dense_block(false, 5));
    sim.setup();
    const auto p0 = sim.momentum();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.size(); ++i) scale += sim.mass(i);  // |v| ~ 1 m/s
    for (int k = 0; k < 5000; ++k) sim.step();
    const auto p1 = sim.momentum();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p1[static_cast<std::size_t>(a)], p0[static_cast<std::size_t>(a)], 1e-12 * scale);
    EXPECT_GT(sim.rebuilds(), 2);
  }
}

TEST(Conservation, SerialRunsAreBitIdentical) {
  auto run = [] {
    Simulation sim(periodic_config(0.7, 0.5), dense_block(true, 6));
    sim.setup();
    for (int k = 0; k < 2000; ++k) sim.step();
    return std::make_pair(sim.positions(), sim.angular_velocities());
  };
  EXPECT_EQ(run(), run());
}

// At a fixed thread count a run is reproducible to the bit (docs/design.md,
// "Threads and determinism"): the pairs are split among threads statically
// and the per-thread forces summed in thread order. Across thread counts the
// summation order differs, so only statistics agree.
TEST(Conservation, ThreadedRunsAreBitIdenticalAtAFixedThreadCount) {
  auto run = [] {
    Config c = periodic_config(0.7, 0.5);
    c.threads = 2;
    Simulation sim(c, dense_block(true, 6));
    sim.setup();
    for (int k = 0; k < 2000; ++k) sim.step();
    return std::make_pair(sim.positions(), sim.angular_velocities());
  };
  EXPECT_EQ(run(), run());
}

// The threads write their contacts' springs apart and join them in thread
// order (force_pass.cpp): a spring joined at the wrong place would give a
// pair another pair's history. Across thread counts only the summation order
// of the loads differs, so a short run agrees with the serial one far more
// closely than any misplaced history would allow: 4e-13 of the largest
// history here, and a join one place off gave an error of the order of it.
TEST(Conservation, ThreadsKeepEveryContactsHistory) {
  auto run = [](int threads) {
    Config c = periodic_config(0.7, 0.5);
    c.threads = threads;
    Simulation sim(c, dense_block(true, 8));
    sim.setup();
    for (int k = 0; k < 400; ++k) sim.step();
    return sim;
  };
  const Simulation serial = run(1), threaded = run(2);
  ASSERT_GT(serial.neighbour_count(), 256U) << "too few pairs to split among two threads";
  EXPECT_GT(serial.rebuilds(), 1);
  double largest = 0.0, worst = 0.0;
  std::size_t sliding = 0;
  for (const auto& [a, b] : serial.neighbour_pairs()) {
    const auto sa = serial.shear_history(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
    const auto sb = threaded.shear_history(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
    for (std::size_t q = 0; q < 3; ++q) {
      largest = std::max(largest, std::fabs(sa[q]));
      worst = std::max(worst, std::fabs(sa[q] - sb[q]));
    }
    sliding += sa[0] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(sliding, 50U) << "too few contacts carry a history";
  EXPECT_LT(worst, 1e-6 * largest);
}

// 2000 steps of a dense block (contacts recorded every 100) under `c`: what
// a change that must not touch the numbers is compared on.
auto dense_run(const Config& c) {
  Simulation sim(c, dense_block(true, 7));
  sim.setup();
  for (int k = 0; k < 2000; ++k) sim.step(k % 100 == 0);
  return std::make_tuple(sim.positions(), sim.velocities(), sim.angular_velocities(), sim.rebuilds());
}

// The AVX-512 copy of the force pass must not change a single bit.
TEST(Conservation, WideVectorsGiveTheSameNumbers) {
  if (!Simulation::wide_vectors_available()) GTEST_SKIP() << "this CPU or build has no AVX-512 pass";
  auto run = [](bool wide) {
    Config c = periodic_config(0.7, 0.5);
    c.wide_vectors = wide;
    return dense_run(c);
  };
  EXPECT_EQ(run(true), run(false));
}

// RDEM_MAX_ISA caps the copy of the pass (Simulation::wide_vectors_available);
// a value it does not know fails the constructor, naming the variable, and
// not the first pass.
TEST(Conservation, AnUnknownMaxIsaIsRefused) {
  ::setenv("RDEM_MAX_ISA", "avx3", 1);
  try {
    Simulation sim(periodic_config(0.7, 0.5), {});
    ADD_FAILURE() << "RDEM_MAX_ISA=avx3 was accepted";
  } catch (const rdem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("RDEM_MAX_ISA is 'avx3'"), std::string::npos) << e.what();
  }
  ::unsetenv("RDEM_MAX_ISA");
  EXPECT_NO_THROW(Simulation(periodic_config(0.7, 0.5), {}));
}

// Prefetching the records a pair reach ahead (Config::prefetch_above) is
// timing only: with it on from the first particle or never, in either copy of the
// pass, a dense block moves the same to the bit, rebuilds included.
TEST(Conservation, PrefetchingChangesNoBit) {
  auto run = [](bool prefetch, bool wide) {
    Config c = periodic_config(0.7, 0.5);
    c.prefetch_above = prefetch ? 0 : static_cast<std::size_t>(-1);
    c.wide_vectors = wide;
    return dense_run(c);
  };
  const auto reference = run(false, false);
  EXPECT_GT(std::get<3>(reference), 2);  // the history crossed rebuilds
  EXPECT_EQ(run(true, false), reference);
  if (Simulation::wide_vectors_available()) {
    EXPECT_EQ(run(true, true), reference);
  }
}

// The same guarantees under YADE's law: e = 1 and mu = 0 leave its normal
// force conservative (no damping, so no clamp), and its pass has the same
// reproducibility.
TEST(Conservation, YadeLawConservesEnergyAndMomentumAndRepeats) {
  {
    Simulation sim(periodic_config(1.0, 0.0, ContactLaw::yade), dense_block(true, 4));
    sim.setup();
    const double e0 = total_energy(sim);
    for (int k = 0; k < 5000; ++k) sim.step();
    EXPECT_NEAR(total_energy(sim), e0, 2e-3 * e0);
  }
  {
    Config c = periodic_config(0.7, 0.5, ContactLaw::yade);
    c.threads = 2;
    Simulation sim(c, dense_block(false, 5));
    sim.setup();
    const auto p0 = sim.momentum();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.size(); ++i) scale += sim.mass(i);
    for (int k = 0; k < 1500; ++k) sim.step();
    const auto p1 = sim.momentum();
    for (std::size_t q = 0; q < 3; ++q) EXPECT_NEAR(p1[q], p0[q], 1e-12 * scale);
  }
  auto run = [](bool wide) {
    Config c = periodic_config(0.7, 0.5, ContactLaw::yade);
    c.wide_vectors = wide;
    Simulation sim(c, dense_block(true, 7));
    sim.setup();
    for (int k = 0; k < 2000; ++k) sim.step(k % 100 == 0);
    return std::make_tuple(sim.positions(), sim.velocities(), sim.angular_velocities());
  };
  EXPECT_EQ(run(false), run(false));
  if (Simulation::wide_vectors_available()) {
    EXPECT_EQ(run(true), run(false));
  }
}

}  // namespace
}  // namespace rdem::test
