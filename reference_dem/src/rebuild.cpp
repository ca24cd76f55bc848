// Neighbour-list rebuild: wrap into the primary cell, reorder the slots by
// cell for locality, build the Verlet list, and carry every contact's shear
// history across (keyed by input index, so it survives both the new pair
// order and the new slot order).
#include <array>
#include <cmath>
#include <cstdlib>

#include "rdem/simulation.hpp"
#include "simulation_internal.hpp"

namespace rdem {
namespace {

// v[k] = v[order[k]] for any vector type, through a buffer kept by the
// caller: after the swap it holds v's old storage, ready for the next call.
template <class V>
void apply_order(V& v, const std::vector<std::int32_t>& order, V& tmp) {
  tmp.resize(v.size());
  auto* dst = tmp.data();
  const auto* src = v.data();
  for (std::size_t k = 0; k < order.size(); ++k) dst[k] = src[static_cast<std::size_t>(order[k])];
  v.swap(tmp);
}

double wrap(double v, double l) {
  v -= l * std::floor(v / l);
  return v >= l ? v - l : v;
}

}  // namespace

void Simulation::permute(const std::vector<std::int32_t>& order) {
  RebuildScratch& t = scratch_;
  apply_order(pos_, order, t.pos);
  apply_order(mot_, order, t.mot);
  apply_order(load_, order, t.load);
  apply_order(mass_, order, t.real);
  apply_order(mat_, order, t.byte);
  apply_order(group_, order, t.byte);
  apply_order(intruder_, order, t.byte);
  apply_order(input_of_slot_, order, t.index);
  for (std::size_t k = 0; k < order.size(); ++k)
    slot_of_input_[static_cast<std::size_t>(input_of_slot_[k])] = static_cast<std::int32_t>(k);
  refresh_derived_arrays();
}

void Simulation::rebuild() {
  const auto n = static_cast<std::int32_t>(pos_.size());
  const Domain dom{cfg_.lx, cfg_.lz, cfg_.periodic_x, cfg_.periodic_z};
  // Forces use the minimum image, so wrapping moves nothing physically; it
  // lets the periodic grid cover every particle.
  for (PosRad& p : pos_) {
    if (cfg_.periodic_x) p.x = wrap(p.x, cfg_.lx);
    if (cfg_.periodic_z) p.z = wrap(p.z, cfg_.lz);
  }
  const bool normals = cfg_.law == ContactLaw::yade;
  std::vector<CarriedContact>& carried = scratch_.carried;
  carried.clear();
  if (list_.offset.size() == pos_.size() + 1) {
    detail::reserve_room(carried, list_.rank(list_.entries.size()));
    list_.for_each_contact([&](std::size_t k, std::size_t r) {
      const NeighborEntry& e = list_.entries[k];
      const ShearSpring& s = list_.shear[r];
      carried.push_back({input_of_slot_[static_cast<std::size_t>(e.i)],
                         input_of_slot_[static_cast<std::size_t>(e.j)], {s.x, s.y, s.z},
                         normals ? list_.normal_prev[r] : ShearSpring{}});
    });
  }
  const double cell = 2.0 * rmax_ + cfg_.skin;
  auto view = [&] {
    return ParticleView{&pos_[0].x, &pos_[0].y, &pos_[0].z, &pos_[0].r, group_.data(), n, 4};
  };
  if (n == 0) {
    list_.offset.assign(1, 0);
    list_.entries.clear();
    list_.shear.clear();
    list_.normal_prev.clear();
    list_.touching.assign(1, 0);
    drift_bound_ = 0.0;
    ++rebuilds_;
    return;
  }
  grid_.set_folding(pos_.size() >= cfg_.fold_above);
  grid_.set_strip_slice(pos_.size() >= cfg_.strip_above ? cfg_.strip_slice_cells : 0);
  grid_.assign(view(), dom, cell);
  if (cfg_.reorder) {
    permute(grid_.sorted());
    grid_.follow_sort();
  }
  build_neighbor_list(view(), dom, grid_, cfg_.skin, list_);
  prefetch_reach_ = cfg_.reorder && pos_.size() >= cfg_.prefetch_above ? forward_reach(list_, grid_) : -1;
  plan_load_window();
  carry_history(carried, normals);
  drift_bound_ = 0.0;
  ++rebuilds_;
}

// Where the records stream from memory (the prefetch's condition), one
// thread sums the loads in a window and writes each out once; at 1e4
// particles, where they stay in cache, the streaming stores would only push
// them out of it.
void Simulation::plan_load_window() {
  if (prefetch_reach_ >= 0 && cfg_.threads == 1)
    rdem::plan_load_window(list_, static_cast<std::int64_t>(pos_.size()), force_block_pairs(), prefetch_reach_, window_);
  else
    window_ = LoadWindow{};
  const std::size_t far = window_.far_particles();
  detail::reserve_room(load_ring_, static_cast<std::size_t>(window_.slots));
  load_ring_.resize(static_cast<std::size_t>(window_.slots));
  detail::reserve_room(far_loads_, far);
  far_loads_.resize(far);
}

// The carried contacts come in the old list's order. Each is set at its new
// entry, then packed along the bits, so that the springs are in entry order.
void Simulation::carry_history(const std::vector<CarriedContact>& carried, bool normals) {
  const std::size_t pairs = list_.entries.size();
  detail::grow_springs(list_.shear, pairs);
  if (normals) detail::grow_springs(list_.normal_prev, pairs);
  else list_.normal_prev.clear();
  // Per entry, the carried contact that lands there, +1, negative where the
  // pair's row changed; only the entries whose bit is set are read.
  std::vector<std::int32_t>& at = scratch_.carried_at;
  detail::make_room(at, pairs);
  for (std::size_t c = 0; c < carried.size(); ++c) {
    double sign = 1.0;
    const std::int64_t k = list_.find(slot_of_input_[static_cast<std::size_t>(carried[c].a)],
                                      slot_of_input_[static_cast<std::size_t>(carried[c].b)], sign);
    if (k < 0) continue;
    const auto e = static_cast<std::size_t>(k);
    at[e] = static_cast<std::int32_t>(c + 1) * (sign > 0.0 ? 1 : -1);
    list_.touching[e >> 6] |= std::uint64_t{1} << (e & 63);
  }
  list_.for_each_contact([&](std::size_t k, std::size_t r) {
    const std::int32_t code = at[k];
    const CarriedContact& c = carried[static_cast<std::size_t>(std::abs(code) - 1)];
    // History is the row particle's relative to the other's, and so is the
    // normal (from the other towards it): both change sign with the row.
    const double sign = code > 0 ? 1.0 : -1.0;
    list_.shear[r] = ShearSpring{sign * c.s[0], sign * c.s[1], sign * c.s[2], 0.0};
    if (normals) list_.normal_prev[r] = ShearSpring{sign * c.n.x, sign * c.n.y, sign * c.n.z, 0.0};
  });
}

}  // namespace rdem
