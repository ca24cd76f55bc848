#pragma once
// Pieces shared by the Simulation's source files; not part of the API.
#include <omp.h>

#include <cstdint>

#include "rdem/simulation.hpp"

namespace rdem::detail {

constexpr std::uint8_t kFree = static_cast<std::uint8_t>(Group::free);
constexpr std::uint8_t kFrozen = static_cast<std::uint8_t>(Group::frozen);
constexpr std::uint8_t kTop = static_cast<std::uint8_t>(Group::top_wall);

// f(lo, hi) over a contiguous share of [0, n) per thread.
template <class F>
void over_slots(int threads, std::int64_t n, F&& f) {
  if (threads <= 1) {
    f(std::int64_t{0}, n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    f(n * t / nt, n * (t + 1) / nt);
  }
}

}  // namespace rdem::detail
