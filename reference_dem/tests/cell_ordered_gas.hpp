#pragma once
// Random periodic gases for the neighbour-list tests, and a gas renumbered
// in the grid's cell order as a rebuild of the engine renumbers it.
#include <cstdint>
#include <random>
#include <vector>

#include "rdem/neighbor_list.hpp"
#include "rdem/simulation.hpp"

namespace rdem::test {

inline std::vector<ParticleInit> random_gas(int n, double lx, double ly, double lz, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<ParticleInit> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    q.x = {u(gen) * lx, u(gen) * ly, u(gen) * lz};
    q.v = {u(gen) - 0.5, u(gen) - 0.5, u(gen) - 0.5};
    q.radius = 0.01 * (0.8 + 0.4 * u(gen));
    q.density = 1000.0;
    // a few frozen particles to exercise the wall-wall exclusion
    q.group = u(gen) < 0.1 ? Group::frozen : Group::free;
  }
  return p;
}

// A gas as the plain arrays a ParticleView reads. `groups`: the particles'
// own (pairs of two walls are excluded); else every one free.
struct GasArrays {
  std::vector<double> x, y, z, r;
  std::vector<std::uint8_t> g;
  explicit GasArrays(const std::vector<ParticleInit>& gas, bool groups = false) {
    for (const auto& q : gas) {
      x.push_back(q.x[0]), y.push_back(q.x[1]), z.push_back(q.x[2]), r.push_back(q.radius);
      g.push_back(groups && q.group != Group::free ? 1 : 0);
    }
  }
  [[nodiscard]] ParticleView view() const {
    return ParticleView{x.data(), y.data(), z.data(), r.data(), g.data(), static_cast<std::int32_t>(x.size())};
  }
};

// A gas renumbered in the grid's cell order, as a rebuild of the engine
// does, with its list; `input_order` is the list before the renumbering.
struct CellOrderedGas {
  std::vector<ParticleInit> gas;
  CellGrid grid;
  NeighborList list, input_order;
};
inline CellOrderedGas in_cell_order(const std::vector<ParticleInit>& input, const Domain& d, double cell,
                                    double skin, std::int32_t strip_slice = 0) {
  CellOrderedGas out;
  out.grid.set_strip_slice(strip_slice);
  const GasArrays in(input);
  out.grid.assign(in.view(), d, cell);
  build_neighbor_list(in.view(), d, out.grid, skin, out.input_order);
  for (const std::int32_t k : out.grid.sorted()) out.gas.push_back(input[static_cast<std::size_t>(k)]);
  out.grid.follow_sort();
  build_neighbor_list(GasArrays(out.gas).view(), d, out.grid, skin, out.list);
  return out;
}

}  // namespace rdem::test
