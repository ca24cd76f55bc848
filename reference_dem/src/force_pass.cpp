// The design §4 force pass. The Verlet list is one flat stream of pairs,
// processed in blocks of kBlock: (1) a filter tests every pair for overlap
// and packs the block positions of those in contact; (2) a gather copies the
// contacts' geometry, kinematics, coefficients and history into block-local
// arrays; (3) the contact law runs over those arrays in a branch-free loop
// that the compiler vectorises; (4) a scatter adds forces and torques onto
// the particles and stores the updated history. Each contact goes through the
// functions of contact_law.hpp, operation for operation, and adds onto its
// particles in list order, as a scalar loop would.
//
// Stages 1, 2 and 4 (force_stages.hpp) move whole particle records as AVX2
// vectors and transpose them four at a time; a build without AVX2 and FMA
// runs the same stages one pair at a time.
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

#include "force_law_yade.hpp"
#include "force_stages.hpp"
#include "rdem/contact_law.hpp"
#include "rdem/error.hpp"
#include "rdem/simulation.hpp"
#include "simulation_internal.hpp"

namespace rdem {
namespace {

using force::ContactBlock;
using force::kBlock;
using force::PassData;


struct LawConstants {
  double dt, blow;
};

// Stage 3: the contact law over m packed contacts.
template <bool UpdateHistory, bool Record>
[[gnu::always_inline]] inline int contact_law_block(ContactBlock& b, int m, const LawConstants& c) {
  int bad = 0;
  for (int q = 0; q < m; ++q) {
    const force::ContactGeometry g = force::contact_geometry(b, q);
    bad |= g.overlap > c.blow * g.reff ? 1 : 0;
    const double vr[3] = {b.vrx[q], b.vry[q], b.vrz[q]};
    const double wi[3] = {b.wix[q], b.wiy[q], b.wiz[q]};
    const double wj[3] = {b.wjx[q], b.wjy[q], b.wjz[q]};
    const double ci = law::contact_radius(b.ri[q], g.overlap);
    const double cj = law::contact_radius(b.rj[q], g.overlap);
    double vt[3];
    double vn;
    law::contact_tangential_velocity(vr, g.n, wi, wj, ci, cj, vt, &vn);
    const law::HertzCoefficients coef{b.kn[q], b.kt[q], b.damp[q], b.ratio[q]};
    const law::NormalForce nf = law::hertz_normal(coef, g.reff, g.meff, g.overlap, vn);
    double shear[3] = {b.shx[q], b.shy[q], b.shz[q]};
    double ft[3];
    law::tangential_history(shear, g.n, vt, c.dt, nf.kt, nf.gamma_t, b.mu[q], nf.fn, UpdateHistory, ft);
    b.shx[q] = shear[0];
    b.shy[q] = shear[1];
    b.shz[q] = shear[2];
    force::store_contact<Record, false>(b, q, g, nf.fn, ft, ci, cj);
  }
  return bad;
}

// [begin, end) starts on a multiple of 64, so each block owns whole words
// of the touching bits and threads never share one. The springs of [begin,
// end) are read from d.shear_in + first and written from d.shear_out on.
// Returns the count written; ORs the blow-up flag into *bad.
template <bool Yade, bool Record, bool UpdateHistory, bool Windowed>
[[gnu::always_inline]] inline std::int64_t pass_blocks(const PassData& d, std::uint64_t* touching,
                                                       const LawConstants& lc, std::int64_t begin,
                                                       std::int64_t end, std::int64_t first,
                                                       const std::int32_t* input_of_slot,
                                                       std::vector<ContactRecord>* records, int* bad,
                                                       force::Ahead* next) {
  ContactBlock b;
  [[maybe_unused]] std::conditional_t<Yade, force::PreviousNormals, force::NoPreviousNormals> prev;
  std::int64_t out = 0;
  std::int64_t ahead = begin < end ? d.ent[begin].i : 0;  // the next slot to prefetch
  [[maybe_unused]] std::int64_t near = ahead;  // and the next to bring into L1 (prefetch_near)
  [[maybe_unused]] std::int64_t far = 0;       // and the next far pair's (prefetch_far)
  force::WindowCursor window;
  if constexpr (Windowed) window.start(d, begin < end ? d.ent[begin].i : d.n, *next);
  for (std::int64_t k0 = begin; k0 < end; k0 += kBlock) {
    const int nb = static_cast<int>(std::min<std::int64_t>(kBlock, end - k0));
    const int words = (nb + 63) / 64;
    const std::int64_t read = force::load_was(b, touching, k0, nb, first);
    // Through the rows of the block after next: two blocks ahead hide the
    // misses. One ahead took 1-2 % more time at 8.5e5 and 9.4e4 particles
    // (in process, 3 runs of 8 alternating rounds); four, the same.
    if (d.reach >= 0) {
      const std::int64_t last = std::min<std::int64_t>(end, k0 + 3 * kBlock) - 1;
      ahead = force::prefetch_ahead<Windowed>(d, ahead, last);
      if constexpr (Windowed) {
        near = force::prefetch_near(d, near, last);
        far = force::prefetch_far(d, far, last);
      }
    }
    if constexpr (Windowed) window.reach(d, d.ent[k0].i);
    const int m = force::filter(d, k0, nb, b);
    if (m > 0) {
      // Stages 2 and 3 run over whole groups of four: the last contact fills
      // the rest of its group, so those lanes are finite and flag nothing new.
      for (int l = m; l < ((m + 3) & ~3); ++l) b.at[l] = b.at[m - 1];
      force::gather(d, k0, m, b);
      const int lanes = (m + 3) & ~3;
      if constexpr (Yade) {
        force::gather_normals(d, lanes, b, prev);
        *bad |= force::yade_law_block<UpdateHistory, Record>(b, prev, lanes, lc.dt, lc.blow);
      } else {
        *bad |= contact_law_block<UpdateHistory, Record>(b, lanes, lc);
      }
      force::scatter<Windowed>(d, k0, m, out, window.done, b);
      if constexpr (Yade) force::scatter_normals<UpdateHistory>(d, m, out, b, prev);
      if constexpr (Windowed) {
        if (*bad && window.ahead) {
          window.ahead = false;
          next->stopped_at = k0;
        }
      }
    }
    for (int w = 0; w < words; ++w) touching[(k0 >> 6) + w] = b.now[w];
    if constexpr (Windowed) window.rows_done(d, k0 + nb < end ? d.ent[k0 + nb].i : d.n, *next);
    if constexpr (Record) {
      for (int q = 0; q < m; ++q) {
        const NeighborEntry& e = d.ent[k0 + b.at[q]];
        ContactRecord rec;
        rec.i = input_of_slot[static_cast<std::size_t>(e.i)];
        rec.j = input_of_slot[static_cast<std::size_t>(e.j)];
        rec.overlap = b.overlap[q];
        rec.fn = {b.fn[q] * b.nx[q], b.fn[q] * b.ny[q], b.fn[q] * b.nz[q]};
        rec.ft = {b.ftx[q], b.fty[q], b.ftz[q]};
        records->push_back(rec);
      }
    }
    first += read;
    out += m;
  }
  return out;
}

// The same pass compiled twice. Where the CPU has AVX-512 the law runs eight
// lanes wide and every stage has 32 vector registers: 18 % less time per
// step on the paper state (Zen 5, best of 4 runs each). Both copies come
// from the same source with the same operations in each lane; the choice is
// made at run time, so the build still runs on any AVX2 machine. A build
// without FMA would contract differently in the two copies, so it has one.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && RDEM_RECORD_SIMD
template <bool Yade, bool Record, bool UpdateHistory, bool Windowed>
__attribute__((target("arch=x86-64-v4,prefer-vector-width=512"))) std::int64_t pass_blocks_wide(
    const PassData& d, std::uint64_t* touching, const LawConstants& lc, std::int64_t begin,
    std::int64_t end, std::int64_t first, const std::int32_t* input_of_slot,
    std::vector<ContactRecord>* records, int* bad, force::Ahead* next) {
  return pass_blocks<Yade, Record, UpdateHistory, Windowed>(d, touching, lc, begin, end, first, input_of_slot, records,
                                                            bad, next);
}

bool cpu_has_avx512() {
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512cd") && detail::max_isa_allows_avx512();
  return has;
}
#define RDEM_WIDE_PASS 1
#else
#define RDEM_WIDE_PASS 0
#endif

template <bool Yade, bool Record, bool UpdateHistory, bool Windowed>
std::int64_t pass_blocks_narrow(const PassData& d, std::uint64_t* touching, const LawConstants& lc,
                                std::int64_t begin, std::int64_t end, std::int64_t first,
                                const std::int32_t* input_of_slot, std::vector<ContactRecord>* records,
                                int* bad, force::Ahead* next) {
  return pass_blocks<Yade, Record, UpdateHistory, Windowed>(d, touching, lc, begin, end, first, input_of_slot, records,
                                                            bad, next);
}

#if RDEM_INJECT_SCALING_REGRESSION
// The scaling gate's test regression (DEMBENCH_INJECT_SCALING_REGRESSION): a
// dependent chain of N^1.5 / 2 multiply-adds, which the compiler cannot
// drop, about as long as the whole step at 1e3 particles and three times it at 1e5.
void injected_superlinear_cost(std::size_t n) {
  const auto count = static_cast<long long>(0.5 * static_cast<double>(n) * std::sqrt(static_cast<double>(n)));
  double x = 1.0;
  for (long long k = 0; k < count; ++k) {
    x = x * 0.999999 + 1e-6;
    asm volatile("" : "+x"(x));  // the compiler may neither drop nor shorten the chain
  }
}
#endif

}  // namespace

std::int64_t Simulation::force_block_pairs() { return kBlock; }

// RDEM_MAX_ISA, read where the copy is chosen: as MKL_ENABLE_INSTRUCTIONS
// does for MKL, it lets one AVX-512 machine time the AVX2 copy too, which
// is what runs on AVX2-only CPUs (bench/README.md).
bool detail::max_isa_allows_avx512() {
  const char* v = std::getenv("RDEM_MAX_ISA");
  const std::string_view isa = v == nullptr ? "" : v;
  if (isa.empty() || isa == "avx512") return true;
  if (isa == "avx2") return false;
  throw Error("rdem: the environment variable RDEM_MAX_ISA is '" + std::string(isa) +
              "'; it takes avx2 (the force pass's AVX2 copy only) or avx512 (no cap, the default).");
}

const char* Simulation::vector_isa() {
  // Read in every build, so that a value it does not know is refused even
  // where there is no AVX-512 copy to cap.
  if (detail::max_isa_allows_avx512() && wide_vectors_available()) return "avx512";
  return RDEM_RECORD_SIMD ? "avx2" : "scalar";
}

bool Simulation::wide_vectors_available() {
#if RDEM_WIDE_PASS
  return cpu_has_avx512();
#else
  return false;
#endif
}

template <bool Yade, bool Record, bool UpdateHistory>
void Simulation::force_pairs(std::int64_t begin, std::int64_t end, detail::PassShare& out) {
  const bool windowed = out.ring != nullptr;
  const PassData d{pos_.data(),
                   mot_.data(),
                   mat_.data(),
                   pair_coef_.data(),
                   pair_mu_.data(),
                   static_cast<std::size_t>(nmat_),
                   list_.entries.data(),
                   list_.shear.data(),
                   out.springs,
                   list_.normal_prev.data(),
                   out.normals,
                   out.loads,
                   out.ring,
                   window_.slots - 1,
                   window_.slots,
                   far_loads_.data(),
                   window_.far.data(),
                   static_cast<std::int64_t>(window_.far_particles()),
                   window_.far_index.data(),
                   window_.far_reads.data(),
                   inverse_.data(),
                   detail::Periodic(cfg_),
                   static_cast<std::int64_t>(pos_.size()),
                   prefetch_reach_,
                   group_.data(),
                   cfg_.dt,
                   windowed && out.ahead,
                   windowed && out.top,
                   cfg_.top_vx,
                   top_vy_,
                   window_.span};
  // The window is a copy of the pass of its own (a steady step's alone), so
  // that the pass adding in place pays nothing for it: indexing through the
  // window cost 3 % of a step at 1e4 particles.
  if constexpr (!Record && UpdateHistory) {
    if (windowed) {
      run_pass<Yade, Record, UpdateHistory, true>(d, begin, end, out);
      return;
    }
  }
  run_pass<Yade, Record, UpdateHistory, false>(d, begin, end, out);
}

template <bool Yade, bool Record, bool UpdateHistory, bool Windowed>
void Simulation::run_pass(const force::PassData& d, std::int64_t begin, std::int64_t end, detail::PassShare& out) {
  const LawConstants lc{cfg_.dt, cfg_.blowup_overlap_fraction};
  std::uint64_t* touching = list_.touching.data();
  const std::int32_t* input = input_of_slot_.data();
#if RDEM_WIDE_PASS
  if (cfg_.wide_vectors && cpu_has_avx512()) {
    out.written = pass_blocks_wide<Yade, Record, UpdateHistory, Windowed>(d, touching, lc, begin, end, out.first,
                                                                          input, out.records, &out.bad, &out.next);
    return;
  }
#endif
  out.written = pass_blocks_narrow<Yade, Record, UpdateHistory, Windowed>(d, touching, lc, begin, end, out.first,
                                                                          input, out.records, &out.bad, &out.next);
}

void Simulation::pairs(std::int64_t begin, std::int64_t end, bool update_history, detail::PassShare& out) {
  if (cfg_.law == ContactLaw::yade)
    pairs_of_law<true>(begin, end, update_history, out);
  else
    pairs_of_law<false>(begin, end, update_history, out);
}

template <bool Yade>
void Simulation::pairs_of_law(std::int64_t begin, std::int64_t end, bool update_history,
                              detail::PassShare& out) {
  if (out.records) {
    if (update_history)
      force_pairs<Yade, true, true>(begin, end, out);
    else
      force_pairs<Yade, true, false>(begin, end, out);
  } else if (update_history) {
    force_pairs<Yade, false, true>(begin, end, out);
  } else {
    force_pairs<Yade, false, false>(begin, end, out);
  }
}

void Simulation::compute_forces(bool update_history, bool record, bool kicked, bool ahead) {
  if (!kicked) complete_kick();  // it needs the loads about to be written
  if (record) contacts_.clear();
  const bool normals = cfg_.law == ContactLaw::yade;
  const auto total = static_cast<std::int64_t>(list_.entries.size());
  detail::grow_springs(shear_out_, list_.entries.size());
  if (normals) detail::grow_springs(normal_out_, list_.entries.size());
  int bad = 0;
  if (cfg_.threads == 1) {
    detail::PassShare out{0, load_.data(), shear_out_.data(), normal_out_.data(), record ? &contacts_ : nullptr};
    if (windowed_pass(update_history, record)) {
      // Every slot's window entry starts at zero, as a far particle's does.
      // (Zeroing each far load as the window took it, instead, measured
      // 0.944 of the old step time at 8.5e5 particles against 0.921.)
      std::fill(load_ring_.begin(), load_ring_.end(), Load{});
      std::fill(far_loads_.begin(), far_loads_.end(), Load{});
      out.ring = load_ring_.data();
      out.ahead = ahead && RDEM_RECORD_SIMD && ahead_pays();
      out.top = top_wall_waits_;
    } else if (!loads_cleared_) {  // the integration did not
      for (Load& l : load_) clear_contacts(l);
    }
    pairs(0, total, update_history, out);
#if RDEM_RECORD_SIMD
    _mm_sfence();  // the streamed loads are seen before anything after the pass
#endif
    bad = out.bad;
    integrated_ahead_ = out.ahead;
    ahead_ = out.next;
  } else {
    integrated_ahead_ = false;
    pairs_threaded(update_history, record, &bad);
  }
  loads_cleared_ = false;
  // This pass's springs are the list's now; the last ones are room for the next.
  list_.shear.swap(shear_out_);
  if (normals) list_.normal_prev.swap(normal_out_);
  if (bad) report_blow_up(integrated_ahead_ ? ahead_.stopped_at : 0);
#if RDEM_INJECT_SCALING_REGRESSION
  injected_superlinear_cost(pos_.size());
#endif
}

void Simulation::report_blow_up(std::int64_t from) {
  const detail::Periodic box(cfg_);
  double worst = -1.0;
  std::int32_t wa = -1, wb = -1;
  double wov = 0.0;
  for (auto k = static_cast<std::size_t>(from); k < list_.entries.size(); ++k) {
    const NeighborEntry& e = list_.entries[k];
    const PosRad& a = pos_[static_cast<std::size_t>(e.i)];
    const PosRad& c = pos_[static_cast<std::size_t>(e.j)];
    const detail::Separation sep = detail::separation(a, c, box);
    const double ov = sep.radsum - std::sqrt(sep.rsq);
    const double ratio = ov / law::effective_radius(a.r, c.r);
    if (ratio > worst) {
      worst = ratio;
      wa = input_of_slot_[static_cast<std::size_t>(e.i)];
      wb = input_of_slot_[static_cast<std::size_t>(e.j)];
      wov = ov;
    }
  }
  std::ostringstream msg;
  msg << "rdem: the simulation blew up at step " << step_ + 1 << " (t = " << time_ + cfg_.dt
      << " s): particles " << wa << " and " << wb << " overlap by " << wov << " m, "
      << worst << " x R*, above the limit of " << cfg_.blowup_overlap_fraction
      << " x R*. Reduce the time step or check the initial state.";
  throw BlowUpError(msg.str(), step_ + 1, wa, wb, wov);
}

}  // namespace rdem
