// The window the force pass sums the loads in (rdem/neighbor_list.hpp,
// LoadWindow; docs/design.md §10), planned from the list at each rebuild.
#include <algorithm>
#include <bit>
#include <cstdint>

#include "rdem/neighbor_list.hpp"

namespace rdem {

LoadWindow load_window(const NeighborList& list, std::int64_t n, std::int64_t block) {
  // A pair across the slowest axis is most of the grid ahead, every other
  // one a slice and a block at most: half the particles tells them apart.
  const std::vector<NeighborEntry>& ent = list.entries;
  std::int64_t near = 0, far_from = n, far_row = -1;
  for (std::size_t k0 = 0; k0 < ent.size(); k0 += static_cast<std::size_t>(block)) {
    const std::int64_t base = ent[k0].i;
    const std::size_t last = std::min(ent.size(), k0 + static_cast<std::size_t>(block));
    for (std::size_t k = k0; k < last; ++k) {
      const std::int64_t ahead = std::int64_t{ent[k].j} - base;
      if (2 * ahead < n) {
        near = std::max(near, ahead);
      } else {
        far_from = std::min<std::int64_t>(far_from, ent[k].j);
        far_row = std::max<std::int64_t>(far_row, ent[k].i);
      }
    }
  }
  const auto slots = static_cast<std::int64_t>(std::bit_ceil(static_cast<std::uint64_t>(near + 1)));
  // A window of a quarter of the particles or more saves nothing.
  if (4 * slots > n || (far_row >= 0 && far_row + slots > far_from)) return {};
  return {slots, far_from, near + 1};
}

}  // namespace rdem
