// The windowed force pass and the steps Simulation::run takes ahead
// (docs/design.md §10) are timing only: they must not change a bit of a
// run, nor what a blow-up reports.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <tuple>

#include "dense_block.hpp"
#include "rdem/error.hpp"

namespace rdem::test {
namespace {

// The dense block tiled eight times along x, under gravity: long enough in
// x for a window and for pairs wrapped across it (a block alone has too
// few slices). `top`: its upper frozen layer is a free, sheared top wall.
// `strips`: tiled four times along x and twice along z, and its cell grid
// cut into strips two or three cells wide, so that many particles are far
// ones, across a strip's edge.
struct TiledBed {
  Config config;
  std::vector<ParticleInit> particles;
};
TiledBed tiled_bed(ContactLaw law, bool top, bool strips = false) {
  TiledBed bed{periodic_config(0.7, 0.5, law), {}};
  Config& c = bed.config;
  const int tiles = 8, along_z = strips ? 2 : 1, along_x = tiles / along_z;
  c.lx = along_x * kLx;
  c.lz = along_z * kLz;
  c.strip_above = strips ? 0 : static_cast<std::size_t>(-1);
  c.strip_slice_cells = 12;
  c.gravity = Gravity{9.81, 9.81};
  if (top) {
    c.top_mode = TopWallMode::free_y;
    c.top_vx = 0.5;
    c.top_load = 0.05;  // N: about the weight of the eight blocks
  }
  for (int t = 0; t < tiles; ++t)
    for (ParticleInit p : dense_block(true, 11 + static_cast<std::uint64_t>(t))) {
      p.x[0] += (t % along_x) * kLx;
      p.x[2] += (t / along_x) * kLz;
      if (top && p.group == Group::frozen && p.x[1] > 0.5 * kLx) {
        p.group = Group::top_wall;
        // In strips, half a spacing along z and a little lower, so that
        // the wall touches free particles across a strip's edge: its far
        // slots then move before the window reaches them.
        if (strips) {
          p.x[1] -= 0.0015;
          p.x[2] += 0.005;
        }
      }
      bed.particles.push_back(p);
    }
  return bed;
}

struct Pass {
  bool windowed = false;  // Config::prefetch_above from the first particle (the window comes with it)
  bool ahead = false;     // Config::integrate_ahead_above likewise
  bool wide = false;      // the AVX-512 copy
  bool run = false;       // Simulation::run in chunks of 100, else step() alone
};

struct Seen {
  std::int64_t slots = 0;
  std::size_t far = 0;
  std::int32_t strip = 0;
  long long ahead = 0;
};

struct Bed {
  ContactLaw law = ContactLaw::liggghts;
  bool top = false;
  bool strips = false;
};

// 1500 steps of the tiled bed, contacts recorded every 100th.
auto tiled_run(const Bed& kind, const Pass& pass, Seen* seen) {
  TiledBed bed = tiled_bed(kind.law, kind.top, kind.strips);
  bed.config.prefetch_above = pass.windowed ? 0 : static_cast<std::size_t>(-1);
  bed.config.integrate_ahead_above = pass.ahead ? 0 : static_cast<std::size_t>(-1);
  bed.config.wide_vectors = pass.wide;
  Simulation sim(bed.config, bed.particles);
  sim.setup();
  for (int chunk = 0; chunk < 15; ++chunk) {
    if (pass.run) {
      sim.run(100, true);
    } else {
      for (int k = 0; k < 100; ++k) sim.step(k == 99);
    }
  }
  *seen = {sim.load_window_slots(), sim.load_window_far(), sim.cell_strip_width(), sim.steps_ahead()};
  return std::make_tuple(sim.positions(), sim.velocities(), sim.angular_velocities(), sim.rebuilds(),
                         sim.top_wall_position(), sim.top_wall_velocity_y());
}

void windowed_pass_changes_no_bit(const Bed& bed) {
  Seen seen;
  const auto reference = tiled_run(bed, Pass{}, &seen);
  EXPECT_EQ(seen.slots, 0);
  EXPECT_GT(std::get<3>(reference), 2);  // the history crossed rebuilds
  EXPECT_EQ(tiled_run(bed, Pass{.windowed = true}, &seen), reference);
  EXPECT_GT(seen.slots, 0) << "the tiled bed should be summed in a window";
  EXPECT_GT(seen.far, 0U) << "some pairs wrap across x";
  if (bed.strips) {
    EXPECT_GE(seen.strip, 2);
    // The wrap across x alone makes at most a slice of its 22 far.
    EXPECT_GT(16 * seen.far, 2304U) << "a strip's edge should make far particles";
  } else {
    EXPECT_EQ(seen.strip, 0);
  }
  EXPECT_EQ(tiled_run(bed, Pass{.windowed = true, .run = true}, &seen), reference);
  EXPECT_EQ(seen.ahead, 0) << "below Config::integrate_ahead_above";
  EXPECT_EQ(tiled_run(bed, Pass{.ahead = true, .run = true}, &seen), reference);
  EXPECT_EQ(seen.ahead, 0) << "no window, nothing ahead";
  EXPECT_EQ(tiled_run(bed, Pass{.windowed = true, .ahead = true}, &seen), reference);
  EXPECT_EQ(seen.ahead, 0) << "step() alone never takes the next step";
  EXPECT_EQ(tiled_run(bed, Pass{.windowed = true, .ahead = true, .run = true}, &seen), reference);
  if (std::string(Simulation::vector_isa()) == "scalar") {
    EXPECT_EQ(seen.ahead, 0) << "taking the next step needs the vector build";
  } else {
    // Every step of a chunk of run() but its first, whose pass before
    // recorded, unless a rebuild left no window.
    EXPECT_GT(seen.ahead, 1400) << "most steps should be taken ahead";
    EXPECT_LE(seen.ahead, 15 * 99);
  }
  if (Simulation::wide_vectors_available()) {
    EXPECT_EQ(tiled_run(bed, Pass{.windowed = true, .ahead = true, .wide = true, .run = true}, &seen), reference);
  }
}

// Summing the loads in a window and writing each out once (LoadWindow,
// with the prefetch) changes no bit: every contact still adds onto its
// particles in list order, from zero, the far particles of the pairs
// wrapped across the slowest axis included. Nor does the kick and drift
// of the next step taken as each load is written out (Simulation::run),
// across rebuilds and recorded steps, with a free, sheared top wall.
TEST(WindowedPass, ChangesNoBit) {
  for (const ContactLaw law : {ContactLaw::liggghts, ContactLaw::yade})
    for (const bool top : {false, true}) {
      SCOPED_TRACE(law == ContactLaw::yade ? "YADE's law" : "the common law");
      SCOPED_TRACE(top ? "a free top wall" : "frozen walls");
      windowed_pass_changes_no_bit(Bed{law, top});
    }
}

// Nor with the grid cut into strips, where the far particles, those across
// a strip's edge among them, are spread through the slots and the top
// wall's far slots move before the window reaches them.
TEST(WindowedPass, ChangesNoBitWithStrips) {
  for (const bool top : {false, true}) {
    SCOPED_TRACE(top ? "a free top wall" : "frozen walls");
    windowed_pass_changes_no_bit(Bed{ContactLaw::liggghts, top, true});
  }
}

// The blow-up report names the pair and the overlap a run of single steps
// names: a pass that has taken the next step for some slots stops at the
// block that blew up, and the report looks at the pairs from there on.
TEST(WindowedPass, ABlowUpAheadReportsWhatStepsReport) {
  auto blow_up = [](bool run) {
    TiledBed bed = tiled_bed(ContactLaw::liggghts, false);
    bed.config.prefetch_above = 0;
    bed.config.integrate_ahead_above = 0;
    Simulation sim(bed.config, bed.particles);
    sim.setup();
    sim.run(200);
    // A free particle of the fourth block (216 free and 72 frozen each),
    // thrown down into the bed at about a radius per step.
    sim.set_velocity(3 * 288 + 100, {0.0, -2000.0, 0.0}, {0.0, 0.0, 0.0});
    try {
      if (run) {
        sim.run(100);
      } else {
        for (int k = 0; k < 100; ++k) sim.step();
      }
    } catch (const BlowUpError& e) {
      return std::string(e.what());
    }
    return std::string("no blow-up");
  };
  const std::string stepped = blow_up(false);
  EXPECT_NE(stepped.find("overlap by"), std::string::npos) << stepped;
  EXPECT_EQ(blow_up(true), stepped);
}

}  // namespace
}  // namespace rdem::test
