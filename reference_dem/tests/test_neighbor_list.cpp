// The Verlet list against brute force on random periodic configurations,
// across rebuilds, reorderings and periodic crossings.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

#include "cell_ordered_gas.hpp"
#include "rdem/neighbor_list.hpp"
#include "rdem/particle_records.hpp"
#include "rdem/simulation.hpp"

namespace rdem {
namespace {

using test::CellOrderedGas;
using test::in_cell_order;
using test::random_gas;

std::vector<std::array<std::int32_t, 2>> brute(const Simulation& sim, double skin) {
  const auto pos = sim.positions();
  const auto n = sim.size();
  std::vector<double> x(n), y(n), z(n), r(n);
  std::vector<std::uint8_t> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = pos[i][0];
    y[i] = pos[i][1];
    z[i] = pos[i][2];
    r[i] = sim.radius(i);
    g[i] = static_cast<std::uint8_t>(sim.group(i));
  }
  const ParticleView v{x.data(), y.data(), z.data(), r.data(), g.data(), static_cast<std::int32_t>(n)};
  const Domain d{sim.config().lx, sim.config().lz, sim.config().periodic_x, sim.config().periodic_z};
  std::vector<std::array<std::int32_t, 2>> out;
  for (const auto& [a, b] : brute_force_pairs(v, d, skin)) out.push_back({a, b});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(NeighbourList, EqualsBruteForceAfterEveryRebuild) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Config c;
    c.lx = 0.2;
    c.lz = 0.15;
    c.dt = 1e-3;
    c.skin = 0.004;
    c.restitution = 1.0;
    c.materials = {Material{1e3, 0.3, 0.0}};  // soft and frictionless: a gas
    c.threads = 1;
    c.blowup_overlap_fraction = 100.0;  // random placement overlaps; soft contacts sort it out
    Simulation sim(c, random_gas(600, c.lx, 0.3, c.lz, seed));
    sim.setup();
    EXPECT_EQ(sim.neighbour_pairs(), brute(sim, c.skin));
    long long last = sim.rebuilds();
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      sim.step();
      // Between rebuilds every touching pair must be listed.
      const auto listed = sim.neighbour_pairs();
      for (const auto& pr : brute(sim, 0.0))
        ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), pr)) << "step " << k;
      if (sim.rebuilds() != last) {
        last = sim.rebuilds();
        EXPECT_EQ(listed, brute(sim, c.skin));
        ++checked;
      }
    }
    // Speeds ~0.3 m/s over 0.4 s: many rebuilds and periodic crossings.
    EXPECT_GT(checked, 10);
  }
}

TEST(NeighbourList, SmallPeriodicBoxListsEachPairOnce) {
  // Two cells or fewer across a periodic axis must not duplicate pairs.
  Config c;
  c.lx = 0.05;
  c.lz = 0.07;
  c.dt = 1e-3;
  c.skin = 0.004;
  c.materials = {Material{1e3, 0.3, 0.0}};
  c.blowup_overlap_fraction = 100.0;
  Simulation sim(c, random_gas(30, c.lx, 0.05, c.lz, 9));
  sim.setup();
  const auto listed = sim.neighbour_pairs();
  const std::set<std::array<std::int32_t, 2>> unique(listed.begin(), listed.end());
  EXPECT_EQ(unique.size(), listed.size());
  EXPECT_EQ(listed, brute(sim, c.skin));
}

// Reordering follows the grid instead of re-binning: the result must equal
// a fresh binning of the permuted particles.
TEST(NeighbourList, FollowingTheSortEqualsRebinning) {
  const auto gas = random_gas(500, 0.2, 0.1, 0.15, 11);
  const Domain d{0.2, 0.15, true, true};
  CellGrid grid;
  grid.assign(test::GasArrays(gas).view(), d, 0.025);
  std::vector<ParticleInit> permuted;
  for (const std::int32_t k : grid.sorted()) permuted.push_back(gas[static_cast<std::size_t>(k)]);
  grid.follow_sort();
  CellGrid fresh;
  fresh.assign(test::GasArrays(permuted).view(), d, 0.025);
  EXPECT_EQ(grid.cell_of(), fresh.cell_of());
  EXPECT_EQ(grid.sorted(), fresh.sorted());
  EXPECT_EQ(grid.start(), fresh.start());
}

// forward_runs builds its runs per column where the fastest axis does not
// wrap; whatever the path, they must expand to exactly the sorted
// neighbouring cells from the cell on. Boxes of one to eight cells per
// axis, periodic or not, folded or not, put every axis fastest in turn.
TEST(NeighbourList, ForwardRunsAreTheSortedNeighboursFromTheCell) {
  int grids = 0, striped = 0;
  for (const double lx : {0.025, 0.05, 0.075, 0.2})
    for (const double ly : {0.03, 0.08, 0.2})
      for (const double lz : {0.05, 0.1, 0.2})
        for (const bool periodic : {true, false})
          for (const int layout : {0, 1, 2}) {  // folded, plain, in strips
            const bool folding = layout == 0;
            auto gas = random_gas(300, lx, ly, lz, 3);
            gas[0].x = {0.0, 0.0, 0.0};  // the grid spans the whole box
            gas[1].x = {lx * 0.999, ly, lz * 0.999};
            CellGrid grid;
            grid.set_folding(folding);
            grid.set_strip_slice(layout == 2 ? 2 : 0);
            grid.assign(test::GasArrays(gas).view(), Domain{lx, lz, periodic, periodic}, 0.025);
            std::vector<std::int32_t> cells, scratch;
            std::vector<std::array<std::int32_t, 2>> runs;
            for (std::int32_t c = 0; c < grid.cell_count(); ++c) {
              grid.neighbours(c, cells);
              std::erase_if(cells, [c](std::int32_t nc) { return nc < c; });
              std::sort(cells.begin(), cells.end());
              grid.forward_runs(c, scratch, runs);
              std::vector<std::int32_t> expanded;
              for (const auto& [lo, hi] : runs)
                for (std::int32_t k = lo; k <= hi; ++k) expanded.push_back(k);
              ASSERT_EQ(expanded, cells) << "cell " << c << " of a " << lx << " x " << ly << " x " << lz
                                         << " box, periodic " << periodic << ", layout " << layout;
            }
            ++grids;
            striped += grid.strip_width() > 0 ? 1 : 0;
          }
  EXPECT_EQ(grids, 4 * 3 * 3 * 2 * 3);
  EXPECT_GE(striped, 4) << "some grids should be cut into strips";
}

// Over packed {x, y, z, r} records (the engine's layout) the candidate loop
// tests four slots at a time; over plain arrays, one. Both must give the same
// entries in the same order, frozen-frozen exclusions and periodic images
// included, on a gas dense enough that many pairs sit near the cut.
TEST(NeighbourList, PackedRecordsGiveTheScalarLoopsList) {
  const double lx = 0.2, ly = 0.1, lz = 0.15;
  auto gas = random_gas(4000, lx, ly, lz, 17);
  CellGrid grid;
  const Domain d{lx, lz, true, true};
  const auto n = static_cast<std::int32_t>(gas.size());
  grid.assign(test::GasArrays(gas, true).view(), d, 0.025);
  // Into cell order, as the engine keeps its particles.
  std::vector<ParticleInit> sorted;
  std::vector<PosRad> packed;
  for (const std::int32_t k : grid.sorted()) {
    const ParticleInit& q = gas[static_cast<std::size_t>(k)];
    sorted.push_back(q);
    packed.push_back({q.x[0], q.x[1], q.x[2], q.radius});
  }
  grid.follow_sort();
  const test::GasArrays plain(sorted, true);
  NeighborList four, one;
  build_neighbor_list(ParticleView{&packed[0].x, &packed[0].y, &packed[0].z, &packed[0].r, plain.g.data(), n, 4}, d,
                      grid, 0.004, four);
  build_neighbor_list(plain.view(), d, grid, 0.004, one);
  ASSERT_EQ(four.entries.size(), one.entries.size());
  ASSERT_GT(one.entries.size(), gas.size());
  for (std::size_t k = 0; k < one.entries.size(); ++k) {
    ASSERT_EQ(four.entries[k].i, one.entries[k].i) << "entry " << k;
    ASSERT_EQ(four.entries[k].j, one.entries[k].j) << "entry " << k;
  }
  EXPECT_EQ(four.offset, one.offset);
}

// The force pass prefetches each row's records `forward_reach` slots ahead
// (design §10), which holds only if, with the particles in cell order, every
// pair points forward and every pair but those wrapped across the slowest
// axis's periodic boundary lies within the reach. Boxes long in x, in z and
// in y (the gap axis) put each axis slowest in turn.
// The springs are kept one per contact, in entry order: entry k's is the one
// after as many as there are set bits before it, across words.
TEST(NeighbourList, SpringsAreKeptPerContactInEntryOrder) {
  NeighborList list;
  list.entries.resize(200);
  list.touching.assign(200 / 64 + 1, 0);
  const std::vector<std::size_t> touching{0, 3, 63, 64, 65, 130, 199};
  for (std::size_t r = 0; r < touching.size(); ++r) {
    const std::size_t k = touching[r];
    list.touching[k >> 6] |= std::uint64_t{1} << (k & 63);
    list.shear.push_back(ShearSpring{1.0 * static_cast<double>(k), 0.5, -0.5, 0.0});
  }
  std::vector<std::size_t> visited;
  list.for_each_contact([&](std::size_t k, std::size_t r) {
    EXPECT_EQ(r, visited.size()) << "entry " << k;
    visited.push_back(k);
  });
  EXPECT_EQ(visited, touching);
  for (std::size_t k = 0; k < 200; ++k) {
    const auto it = std::find(touching.begin(), touching.end(), k);
    const auto before = static_cast<std::size_t>(std::count_if(touching.begin(), touching.end(),
                                                               [k](std::size_t t) { return t < k; }));
    EXPECT_EQ(list.rank(k), before) << "entry " << k;
    const auto h = list.history(k);
    if (it == touching.end()) {
      EXPECT_EQ(h, (std::array<double, 3>{0.0, 0.0, 0.0})) << "entry " << k;
    } else {
      EXPECT_EQ(h, (std::array<double, 3>{static_cast<double>(k), 0.5, -0.5})) << "entry " << k;
    }
  }
}

TEST(NeighbourList, PairsPointForwardWithinTheReach) {
  struct Box {
    double lx, ly, lz;
    int slowest;  // the axis with the most cells
  };
  for (const Box box : {Box{0.6, 0.1, 0.15, 0}, Box{0.12, 0.1, 0.5, 2}, Box{0.15, 0.6, 0.12, 1}}) {
    const CellOrderedGas sorted =
        in_cell_order(random_gas(3000, box.lx, box.ly, box.lz, 5), Domain{box.lx, box.lz, true, true}, 0.025, 0.004);
    const std::vector<ParticleInit>& gas = sorted.gas;
    const CellGrid& grid = sorted.grid;
    const NeighborList& list = sorted.list;
    const auto n = static_cast<std::int32_t>(gas.size());
    const std::int64_t reach = forward_reach(list, grid);
    const double length[3] = {box.lx, box.ly, box.lz};
    std::size_t beyond = 0;
    for (const NeighborEntry& e : list.entries) {
      ASSERT_GT(e.j, e.i) << "a pair points backwards";
      if (e.j - e.i <= reach) continue;
      ++beyond;
      const auto& a = gas[static_cast<std::size_t>(e.i)].x;
      const auto& b = gas[static_cast<std::size_t>(e.j)].x;
      EXPECT_GT(std::abs(a[box.slowest] - b[box.slowest]), 0.5 * length[box.slowest])
          << "a pair beyond the reach that does not wrap across axis " << box.slowest;
    }
    // Only the wrapped pairs fall outside, a few per cent of the list, and the
    // reach is far shorter than the list: the prefetch runs a slice ahead,
    // not the whole grid.
    EXPECT_LT(beyond, list.entries.size() / 5);
    EXPECT_LT(reach, n / 2);
    // The periodic middle axis is numbered folded, so its wrapped pairs are
    // two columns apart like the others, not up to a slice: no pair but those
    // across the slowest axis reaches past the next slice's third column
    // (two along the folded axis, and a wrap along the fastest).
    const auto& cell = grid.cell_of();
    const std::int32_t bound = grid.slice_cells() + 3 * grid.column_cells();
    for (const NeighborEntry& e : list.entries) {
      const auto& a = gas[static_cast<std::size_t>(e.i)].x;
      const auto& b = gas[static_cast<std::size_t>(e.j)].x;
      if (std::abs(a[box.slowest] - b[box.slowest]) > 0.5 * length[box.slowest]) continue;
      ASSERT_LE(cell[static_cast<std::size_t>(e.j)] - cell[static_cast<std::size_t>(e.i)], bound)
          << "a pair reaches further than the folded numbering allows";
    }
    if (box.slowest == 1) {
      EXPECT_EQ(beyond, 0U);  // y is not periodic
    }
  }
}

}  // namespace
}  // namespace rdem
