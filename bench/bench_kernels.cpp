// Per-step cost of reference_dem (design §10) on the shear cell: one compacted
// 10 d x 6 d x 15 d cell (acetate, E/100, P = 78 Pa), tiled periodically in
// x and z to reach ~1e4, ~1e5 and ~8.5e5 particles, then sheared at U = 1 m/s from a
// linear profile. Reported as particle-steps per second (counter
// "particle_steps/s"). Threads: RDEM_BENCH_THREADS (default 1).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

#include "rdem/contact_law.hpp"
#include "rdem/shear_cell.hpp"

namespace {

constexpr double kD = 0.009;
constexpr double kLx = 10 * kD, kLz = 6 * kD, kH = 15 * kD;
constexpr double kP = 78.0, kG = 9.81, kU = 1.0;

int bench_threads() {
  const char* s = std::getenv("RDEM_BENCH_THREADS");
  return s ? std::max(1, std::atoi(s)) : 1;
}

rdem::Config config(double lx, double lz, rdem::ContactLaw law = rdem::ContactLaw::liggghts) {
  rdem::Config c;
  c.law = law;
  c.lx = lx;
  c.lz = lz;
  c.materials = {rdem::Material{2.9e9 / 100.0, 0.43, 0.3}};
  c.restitution = 0.9;
  // dt = t_c / 50 at U for acetate pairs, as a case would derive it
  const double r = kD / 2, m = 4.0 / 3.0 * rdem::law::kPi * r * r * r * 1300.0;
  const double y = rdem::law::effective_youngs(2.9e7, 0.43, 2.9e7, 0.43);
  c.dt = 2.87 * std::pow((m / 2) * (m / 2) / ((r / 2) * y * y * kU), 0.2) / 50.0;
  c.skin = 0.1 * kD;
  c.top_mode = rdem::TopWallMode::free_y;
  c.top_load = kP * lx * lz;
  c.top_mass = kP * lx * lz / kG;
  c.threads = bench_threads();
  return c;
}

// The compacted base cell, built once per process.
const std::vector<rdem::ParticleInit>& base_cell() {
  static const std::vector<rdem::ParticleInit> cell = [] {
    rdem::ShearCellSpec s;
    s.lx = kLx;
    s.lz = kLz;
    s.mean_radius = kD / 2;
    s.bed_height = kH;
    s.wall_radius = kD / 2;
    s.fin_spacing = 5 * kD;
    s.bed_count = rdem::bed_count_for(kLx, kLz, kH, kD / 2, 0.1, 0.6);
    s.bed_density = s.intruder_density = s.wall_density = 1300.0;
    s.seed = 7;
    auto loose = rdem::build_loose_shear_cell(s);
    rdem::Simulation sim(config(kLx, kLz), loose);
    rdem::CompactionSpec cs;
    cs.load = kP * kLx * kLz;
    cs.wall_mass = cs.load / kG;
    // As the cases compact (cases/SCHEMA.md): a shorter compaction left a
    // bed with 0.4 contacts per particle where the suite's states have 1.6,
    // and timed a force pass with almost nothing to do.
    cs.max_time = 2.0;
    cs.ke_threshold = 1e-6 * cs.load * kD;
    cs.min_time = 0.5;
    rdem::compact(sim, cs, rdem::Hooks{});
    const auto pos = sim.positions();
    for (std::size_t i = 0; i < loose.size(); ++i) {
      loose[i].x = pos[i];
      loose[i].v = {0, 0, 0};
    }
    return loose;
  }();
  return cell;
}

// k x k tiles of the base cell, sheared for a few hundred steps. Each
// benchmark steps its own copy: sharing one let the state a benchmark timed
// depend on how many iterations the ones before it ran.
const rdem::Simulation& sheared(int k, rdem::ContactLaw law = rdem::ContactLaw::liggghts) {
  static std::map<std::pair<int, rdem::ContactLaw>, std::unique_ptr<rdem::Simulation>> cache;
  auto& slot = cache[{k, law}];
  if (!slot) {
    std::vector<rdem::ParticleInit> all;
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b)
        for (auto p : base_cell()) {
          p.x[0] += a * kLx;
          p.x[2] += b * kLz;
          all.push_back(p);
        }
    slot = std::make_unique<rdem::Simulation>(config(k * kLx, k * kLz, law), all);
    rdem::ShearRunSpec spec;
    spec.top_velocity = kU;
    spec.max_steps = 300;
    rdem::run_shear(*slot, spec, rdem::Hooks{});
  }
  return *slot;
}

void report(benchmark::State& st, const rdem::Simulation& sim) {
  st.counters["N"] = static_cast<double>(sim.size());
  st.counters["particle_steps/s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * static_cast<double>(sim.size()), benchmark::Counter::kIsRate);
  st.counters["pairs/particle"] = static_cast<double>(sim.neighbour_count()) / static_cast<double>(sim.size());
  st.counters["contacts/particle"] = static_cast<double>(sim.contact_count()) / static_cast<double>(sim.size());
}

// Steps in runs of kRun, as the shear protocol takes them (Simulation::run):
// each pass but a run's last may take the next step's kick and drift.
constexpr benchmark::IterationCount kRun = 16;

void BM_FullStep(benchmark::State& st) {
  rdem::Simulation sim = sheared(static_cast<int>(st.range(0)));
  const long long r0 = sim.rebuilds();
  while (st.KeepRunningBatch(kRun)) sim.run(kRun);
  report(st, sim);
  st.counters["steps/rebuild"] =
      static_cast<double>(st.iterations()) / static_cast<double>(std::max(1LL, sim.rebuilds() - r0));
}

void BM_ContactKernel(benchmark::State& st) {
  rdem::Simulation sim = sheared(static_cast<int>(st.range(0)));
  for (auto _ : st) sim.evaluate_forces();
  report(st, sim);
}

// The same two benchmarks under YADE's law (docs/contact_laws.md): its
// force pass is the default law's blocked pass with another law stage and the
// last normals moved in and out, so the ratio to the two above is its cost.
void BM_FullStepYadeLaw(benchmark::State& st) {
  rdem::Simulation sim = sheared(static_cast<int>(st.range(0)), rdem::ContactLaw::yade);
  while (st.KeepRunningBatch(kRun)) sim.run(kRun);
  report(st, sim);
}

void BM_ContactKernelYadeLaw(benchmark::State& st) {
  rdem::Simulation sim = sheared(static_cast<int>(st.range(0)), rdem::ContactLaw::yade);
  for (auto _ : st) sim.evaluate_forces();
  report(st, sim);
}

void BM_NeighbourRebuild(benchmark::State& st) {
  rdem::Simulation sim = sheared(static_cast<int>(st.range(0)));
  for (auto _ : st) sim.rebuild();
  report(st, sim);
}

// Tiles 1, 3, 9: about 1.2e3, 1.1e4 and 1.0e5 particles.
// A fixed 1000 steps: left to Google Benchmark, small N ran tens of
// thousands and timed a bed sheared into dilation (0.3 contacts per
// particle instead of 1.5).
BENCHMARK(BM_FullStep)->Arg(1)->Arg(3)->Arg(9)->Iterations(1000)->Unit(benchmark::kMicrosecond);
// Tiles 27 (about 8.5e5 particles): the size at which the working set is
// far outside the last-level cache. 100 steps keep it to seconds.
BENCHMARK(BM_FullStep)->Arg(27)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactKernel)->Arg(1)->Arg(3)->Arg(9)->Arg(27)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NeighbourRebuild)->Arg(1)->Arg(3)->Arg(9)->Arg(27)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullStepYadeLaw)->Arg(1)->Arg(3)->Arg(9)->Iterations(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContactKernelYadeLaw)->Arg(1)->Arg(3)->Arg(9)->Unit(benchmark::kMicrosecond);

}  // namespace
