// The force pass on several threads (force_pass.cpp has the pass itself):
// each thread takes a share of the pair stream with loads and springs of
// its own, joined in thread order, so that a run is reproducible at a fixed
// thread count (docs/design.md §13).
#include <omp.h>

#include <algorithm>
#include <bit>
#include <vector>

#include "rdem/simulation.hpp"
#include "simulation_internal.hpp"

namespace rdem {

// Each thread owns a contiguous share of the pair stream, starting on a
// multiple of 64 (whole words of the touching bits), its own load buffer
// and its own springs. The loads are summed in thread order, so a run is
// reproducible for a given thread count; the springs are joined in it.
void Simulation::pairs_threaded(bool update_history, bool record, int* bad) {
  const auto n = static_cast<std::int64_t>(pos_.size());
  const int nt = cfg_.threads;
  const bool normals = cfg_.law == ContactLaw::yade;
  const auto total = static_cast<std::int64_t>(list_.entries.size());
  thread_loads_.resize(static_cast<std::size_t>(nt));
  thread_records_.resize(static_cast<std::size_t>(nt));
  thread_springs_.resize(static_cast<std::size_t>(nt));
  thread_normals_.resize(static_cast<std::size_t>(nt));
  std::vector<detail::PassShare> outs(static_cast<std::size_t>(nt));
  const auto share = [&](std::int64_t q) { return q == nt ? total : (total * q / nt) & ~std::int64_t{63}; };
  // Counted before any share rewrites its bits. A share starts on a whole
  // word, so its first spring is the count of bits in the words before it:
  // one scan counts them for every share.
  std::vector<std::int64_t> firsts(static_cast<std::size_t>(nt));
  std::int64_t bits = 0;
  std::size_t w = 0;
  for (int t = 0; t < nt; ++t) {
    for (const auto upto = static_cast<std::size_t>(share(t)) >> 6; w < upto; ++w) bits += std::popcount(list_.touching[w]);
    firsts[static_cast<std::size_t>(t)] = bits;
  }
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const auto ut = static_cast<std::size_t>(t);
    auto& buf = thread_loads_[ut];
    buf.assign(static_cast<std::size_t>(n), Load{});
    auto& recs = thread_records_[ut];
    recs.clear();
    const auto pairs_here = static_cast<std::size_t>(share(t + 1) - share(t));
    detail::grow_springs(thread_springs_[ut], pairs_here);
    if (normals) detail::grow_springs(thread_normals_[ut], pairs_here);
    detail::PassShare& out = outs[ut];
    out = {firsts[ut], buf.data(), thread_springs_[ut].data(), thread_normals_[ut].data(), record ? &recs : nullptr};
    pairs(share(t), share(t + 1), update_history, out);
#pragma omp barrier
    std::int64_t at = 0;
    for (int q = 0; q < t; ++q) at += outs[static_cast<std::size_t>(q)].written;
    std::copy_n(thread_springs_[ut].begin(), out.written, shear_out_.begin() + at);
    if (normals) std::copy_n(thread_normals_[ut].begin(), out.written, normal_out_.begin() + at);
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      Load& l = load_[static_cast<std::size_t>(k)];
      clear_contacts(l);
      for (int q = 0; q < nt; ++q)
        accumulate(l, thread_loads_[static_cast<std::size_t>(q)][static_cast<std::size_t>(k)]);
    }
  }
  for (const auto& out : outs) *bad |= out.bad;
  if (record)
    for (const auto& r : thread_records_) contacts_.insert(contacts_.end(), r.begin(), r.end());
}

}  // namespace rdem
