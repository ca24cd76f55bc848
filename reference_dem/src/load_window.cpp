// The window the force pass sums the loads in (rdem/neighbor_list.hpp,
// LoadWindow; docs/design.md §10), planned from the list at each rebuild.
#include <algorithm>
#include <bit>
#include <cstdint>

#include "rdem/neighbor_list.hpp"

namespace rdem {

namespace {

// f(k, base) for every entry k, base the first row of its block.
template <class F>
void for_each_in_blocks(const std::vector<NeighborEntry>& ent, std::int64_t block, F&& f) {
  const auto step = static_cast<std::size_t>(block);
  for (std::size_t k0 = 0; k0 < ent.size(); k0 += step) {
    const std::int64_t base = ent[k0].i;
    for (std::size_t k = k0; k < std::min(ent.size(), k0 + step); ++k) f(k, base);
  }
}

}  // namespace

void plan_load_window(const NeighborList& list, std::int64_t n, std::int64_t block, std::int64_t reach,
                      LoadWindow& w) {
  const std::vector<NeighborEntry>& ent = list.entries;
  // The window holds every pair within the reach, and every row: a row's
  // load is summed in the window whatever its pairs.
  std::int64_t near = 0;
  for_each_in_blocks(ent, block, [&](std::size_t k, std::int64_t base) {
    const NeighborEntry& e = ent[k];
    near = std::max<std::int64_t>(near, e.i - base);
    if (std::int64_t{e.j} - e.i <= reach) near = std::max<std::int64_t>(near, e.j - base);
  });
  w.slots = static_cast<std::int64_t>(std::bit_ceil(static_cast<std::uint64_t>(near + 1)));
  w.far.clear();
  w.far_reads.clear();
  // A window of a quarter of the particles or more saves nothing.
  if (4 * w.slots > n) {
    w = LoadWindow{};
    return;
  }
  // The pairs further than the reach but inside the window stay in it:
  // which pairs wait apart is decided by the window, as the pass decides.
  w.span = near + 1;
  for_each_in_blocks(ent, block, [&](std::size_t k, std::int64_t base) {
    const std::int64_t ahead = std::int64_t{ent[k].j} - base;
    if (ahead < w.slots) {
      w.span = std::max(w.span, ahead + 1);
    } else {
      w.far_reads.push_back({static_cast<std::int32_t>(k), ent[k].j});
      w.far.push_back(ent[k].j);
    }
  });
  std::sort(w.far.begin(), w.far.end());
  w.far.erase(std::unique(w.far.begin(), w.far.end()), w.far.end());
  w.far_index.resize(static_cast<std::size_t>(n));
  for (std::size_t f = 0; f < w.far.size(); ++f) w.far_index[static_cast<std::size_t>(w.far[f])] = static_cast<std::int32_t>(f);
  w.far.push_back(LoadWindow::kFarEnd);
  w.far_reads.push_back({LoadWindow::kFarEnd, 0});
}

LoadWindow load_window(const NeighborList& list, std::int64_t n, std::int64_t block, std::int64_t reach) {
  LoadWindow w;
  plan_load_window(list, n, block, reach, w);
  return w;
}

}  // namespace rdem
