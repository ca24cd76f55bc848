#pragma once
// Pieces shared by the Simulation's source files; not part of the API.
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "rdem/simulation.hpp"

namespace rdem::detail {

// |v|^2 with simd::squared_norm's operations, so that the integration's
// vector loop and scalar tail, the top wall and the force pass that takes
// the next step's drift agree to the bit on the speed that bounds it.
inline double squared_speed(double vx, double vy, double vz) { return std::fma(vz, vz, std::fma(vy, vy, vx * vx)); }

constexpr std::uint8_t kFree = static_cast<std::uint8_t>(Group::free);
constexpr std::uint8_t kFrozen = static_cast<std::uint8_t>(Group::frozen);
constexpr std::uint8_t kTop = static_cast<std::uint8_t>(Group::top_wall);

// Separation of two particles under the minimum image. A non-periodic axis
// gets inverse length 0, which makes the image a no-op without a branch.
struct Periodic {
  double lx, inv_lx, lz, inv_lz;
  explicit Periodic(const Config& c)
      : lx(c.lx), inv_lx(c.periodic_x ? 1.0 / c.lx : 0.0), lz(c.lz), inv_lz(c.periodic_z ? 1.0 / c.lz : 0.0) {}
};

struct Separation {
  double dx, dy, dz, rsq, radsum;
  [[nodiscard]] bool touching() const { return rsq < radsum * radsum; }
};

inline Separation separation(const PosRad& a, const PosRad& c, const Periodic& box) {
  Separation s;
  s.dx = minimum_image(a.x - c.x, box.lx, box.inv_lx);
  s.dy = a.y - c.y;
  s.dz = minimum_image(a.z - c.z, box.lz, box.inv_lz);
  s.rsq = s.dx * s.dx + s.dy * s.dy + s.dz * s.dz;
  s.radsum = a.r + c.r;
  return s;
}

// Whether RDEM_MAX_ISA lets the force pass run its AVX-512 copy (unset or
// avx512: yes; avx2: no); throws Error naming any other value
// (force_pass.cpp). The Simulation's constructor calls it, so that a bad
// value fails there and not in the middle of a pass.
bool max_isa_allows_avx512();

// One share of the force pass: where its springs start in the list, the
// loads it adds onto, and where its contacts' springs (and, for YADE's law,
// normals) go, in entry order.
struct PassShare {
  std::int64_t first = 0;  // NeighborList::rank of the share's first entry
  Load* loads = nullptr;
  ShearSpring* springs = nullptr;
  ShearSpring* normals = nullptr;
  std::vector<ContactRecord>* records = nullptr;  // when recording
  Load* ring = nullptr;  // the window the loads are summed in, if any (LoadWindow)
  std::int64_t written = 0;  // contacts, so springs, written
  int bad = 0;               // the blow-up flag
  bool ahead = false;        // the windowed pass takes the next step's kick and drift
  bool top = false;          // ... and this step's for the top wall (Simulation::top_wall_waits_)
  force::Ahead next{};       // ... and leaves this for it
};

// Room for n elements whose old contents are no longer needed:
// reserve_room gives the capacity, make_room also the size. A vector
// grown past its capacity doubles and copies, and its new pages fault on
// first touch: at 8.5e5 particles the spring buffers' doubling at the
// second rebuild cost 1.3 s, 35 steps' worth (docs/design.md §10). So the old
// buffer goes first, the new one keeps a quarter to spare, and a rebuild
// that finds a few more pairs than the last reallocates nothing.
template <class T>
void reserve_room(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T>().swap(v);
  v.reserve(n + n / 4);
}
template <class T>
void make_room(std::vector<T>& v, std::size_t n) {
  reserve_room(v, n);
  if (v.size() < n) v.resize(n);
}

// Springs for a pass over `pairs` entries: one per pair at most, and four
// more, since the last group of four lanes may read one past the last.
inline void grow_springs(std::vector<ShearSpring>& v, std::size_t pairs) { make_room(v, pairs + 4); }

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
