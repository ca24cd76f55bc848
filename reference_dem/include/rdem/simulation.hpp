#pragma once
// The time-stepping core: packed particle records, a Verlet list built from
// cell lists and carrying the shear history of its contacts, the design §4 force
// kernel in vectorised blocks, velocity-Verlet as LIGGGHTS fix nve/sphere,
// and the shear cell's boundary bodies (frozen bottom wall, rigid top wall).
// Sources: simulation.cpp (set-up, accessors), integrate.cpp, rebuild.cpp,
// force_pass.cpp, force_pass_threaded.cpp, wall_forces.cpp, relaxation.cpp.
#include <array>
#include <cstdint>
#include <vector>

#include "rdem/contact_law.hpp"
#include "rdem/neighbor_list.hpp"
#include "rdem/particle_records.hpp"

namespace rdem {
namespace force {
struct PassData;  // pass_data.hpp
struct Ahead {    // what a pass that took the next step's kick and drift leaves for it
  double worst = 0.0, sum = 0.0;  // its largest squared speed and their sum (NaN-sticky)
  std::int64_t stopped_at = -1;   // the first entry of the block that blew up, where it stopped
};
}  // namespace force
namespace detail {
struct PassShare;  // simulation_internal.hpp
}

enum class Group : std::uint8_t {
  free = 0,      // integrated normally
  frozen = 1,    // never moves (bottom wall, fixed collision partner)
  top_wall = 2,  // part of the rigid top wall
};

// Body accelerations along -y (m/s^2) of the free particles, one per kind:
// each feels F_y = -m a. The caller decides what they are (the suite's net,
// intruder-only or full gravity); walls never feel them.
struct Gravity {
  double bed = 0.0;
  double intruder = 0.0;
};
// The contact law of the force pass (docs/contact_laws.md): the common law
// (LIGGGHTS's hertz + tangential history, rdem/contact_law.hpp) or YADE's
// Hertz-Mindlin (rdem/contact_law_yade.hpp).
enum class ContactLaw : std::uint8_t { liggghts, yade };

enum class TopWallMode {
  free_y,   // constant pressure: v_y from the load P A and the contact forces
  fixed_y,  // constant volume: v_y = 0
};

struct Material {
  double youngs = 0.0;  // Pa, already divided by any stiffness scale
  double poisson = 0.0;
  double friction = 0.0;
};

struct ParticleInit {
  std::array<double, 3> x{};
  std::array<double, 3> v{};
  std::array<double, 3> w{};
  double radius = 0.0;
  double density = 0.0;
  int material = 0;
  Group group = Group::free;
  bool intruder = false;
};

struct Config {
  double lx = 1.0;  // periodic lengths; used only where periodic_* is set
  double lz = 1.0;
  bool periodic_x = true;
  bool periodic_z = true;
  double dt = 0.0;
  double skin = 0.0;
  double restitution = 0.9;
  ContactLaw law = ContactLaw::liggghts;
  std::vector<Material> materials;
  Gravity gravity{};  // none by default
  TopWallMode top_mode = TopWallMode::fixed_y;
  double top_vx = 0.0;    // prescribed x velocity of the top wall
  double top_load = 0.0;  // N, downward, when top_mode == free_y
  double top_mass = 0.0;  // kg; 0: the sum of the top particles' masses
  // Blow-up: an overlap above this fraction of R* stops the run.
  double blowup_overlap_fraction = 0.3;
  int threads = 1;
  bool reorder = true;  // sort particles by cell at each rebuild (locality)
  // Run the force pass eight lanes wide where the CPU has AVX-512 and
  // RDEM_MAX_ISA allows it (wide_vectors_available); the results are the
  // same either way (a unit test holds them to it).
  bool wide_vectors = true;
  // From this many particles on, the force pass prefetches the particle
  // records as far ahead of the row it works on as its pairs reach
  // (neighbor_list.hpp, forward_reach): at 8.5e5 particles that took 28 % off
  // the force pass, and at 1e5 and below it changed nothing measurable
  // (docs/design.md §10). Needs `reorder`. With one thread, the pass then
  // also sums the loads in a window and writes each out once (LoadWindow):
  // 8-10 % off a step at 8.5e5. Timing only: the results are the same
  // either way (unit tests hold them to it).
  std::size_t prefetch_above = 32768;
  // From this many particles on, a periodic middle axis of the cell grid is
  // numbered folded (CellGrid::set_folding), which halves how far ahead the
  // prefetch reaches: 4-5 % off a step at 1e5 and 8.5e5. Below, where the
  // records fit the caches, it cost 1.5 % at 1e4. It changes the order of
  // the sums, so a run's last bits.
  std::size_t fold_above = 32768;
  // From this many particles on, the middle axis of the cell grid is cut
  // into strips of about strip_slice_cells cells per slice
  // (CellGrid::set_strip_slice), so that the prefetch reaches a slice of a
  // strip ahead, not one of the whole axis: 0.923 of the step time at
  // 8.5e5 particles and 0.969 at 1.05e6 with 256 cells (512: 0.955, 128:
  // 1.105), but 1.058 at 9.4e4, where the folded reach still fits L2 and
  // the strips' edges only add far pairs (docs/design.md §10). It changes
  // the order of the sums, so a run's last bits.
  std::size_t strip_above = 131072;
  std::int32_t strip_slice_cells = 256;
  // From this many particles on, each force pass of Simulation::run but
  // its last, where it sums the loads in a window, takes the next step's kick
  // and drift as it writes each load out, while the records are in cache,
  // and no pass before the next one streams them; the next pass moves the
  // top wall's slots as they enter its window (docs/design.md §10). At
  // 8.5e5 particles 0.93 of the step time of the kick and drift at the
  // window's front that it replaced; against the separate pass, 0.93 at
  // 2.6e5, 0.96-0.99 at 9.4e4, but 1.01 at 4.2e4, where that streams from
  // L3. Timing only: the results are the same either way (unit tests hold
  // them to it).
  std::size_t integrate_ahead_above = 65536;
};

// One contact as written to output (indices are input order).
struct ContactRecord {
  std::int32_t i = 0;
  std::int32_t j = 0;
  double overlap = 0.0;
  std::array<double, 3> fn{};  // on i from j
  std::array<double, 3> ft{};
};

struct WallForces {
  std::array<double, 3> top{};     // contact force of the particles on the top wall
  std::array<double, 3> bottom{};  // ... on the frozen particles
};

class Simulation {
 public:
  Simulation(Config config, const std::vector<ParticleInit>& particles);

  // Computes the initial forces (no history update), as LIGGGHTS's setup.
  void setup();
  // One velocity-Verlet step. If record_contacts, contacts() holds this step's.
  void step(bool record_contacts = false);
  // n steps, to the bit as n calls of step() (the last recording, if
  // asked). Nothing sees the state between them, so a force pass may take
  // the next step's kick and drift as it writes each load out
  // (Config::integrate_ahead_above). After an exception from it, the state
  // is no step's.
  void run(long long n, bool record_last = false);

  [[nodiscard]] std::size_t size() const { return pos_.size(); }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long long steps() const { return step_; }
  [[nodiscard]] const Config& config() const { return cfg_; }
  [[nodiscard]] long long rebuilds() const { return rebuilds_; }

  // Settings the shear protocol switches between stages.
  void set_gravity(const Gravity& gravity);
  void set_top_wall(TopWallMode mode, double vx);
  void set_top_load(double load) { cfg_.top_load = load; }
  void set_time(double t) { time_ = t; }
  // For the damped relaxation of a compacted bed (relaxation.cpp): scale
  // every free particle's velocities and the free top wall's v_y by
  // `factor` in [0, 1]; change the time step between steps.
  void damp_motion(double factor);
  void set_time_step(double dt);

  // Per-particle state in input order.
  [[nodiscard]] std::vector<std::array<double, 3>> positions() const;
  [[nodiscard]] std::vector<std::array<double, 3>> velocities() const;
  [[nodiscard]] std::vector<std::array<double, 3>> angular_velocities() const;
  void set_velocity(std::size_t input_index, const std::array<double, 3>& v,
                    const std::array<double, 3>& w);
  [[nodiscard]] double radius(std::size_t input_index) const;
  [[nodiscard]] double mass(std::size_t input_index) const;
  [[nodiscard]] Group group(std::size_t input_index) const;
  [[nodiscard]] bool intruder(std::size_t input_index) const;

  [[nodiscard]] const std::vector<ContactRecord>& contacts() const { return contacts_; }
  // This step's contact forces on the walls.
  [[nodiscard]] WallForces wall_forces() const;
  // The mean of wall_forces() over the steps since restart_wall_mean(),
  // accumulated only while set_wall_averaging(true): recording one step's
  // force would sample a force that fluctuates from step to step.
  void set_wall_averaging(bool on);
  void restart_wall_mean();
  [[nodiscard]] WallForces wall_force_mean() const;  // zero before any step
  [[nodiscard]] long long wall_mean_steps() const { return wall_sum_steps_; }
  [[nodiscard]] std::array<double, 3> top_wall_position() const { return top_pos_; }
  [[nodiscard]] double top_wall_velocity_y() const { return top_vy_; }
  [[nodiscard]] double top_wall_mass() const { return top_mass_; }
  // Kinetic energy (translation + rotation) of the free particles.
  [[nodiscard]] double kinetic_energy() const;
  [[nodiscard]] std::array<double, 3> momentum() const;
  [[nodiscard]] long long free_count() const { return free_count_; }

  // Contact history of the pair of input indices (a, b): the shear
  // displacement of a relative to b, zero if none. For tests.
  [[nodiscard]] std::array<double, 3> shear_history(std::size_t a, std::size_t b) const;
  // Neighbour pairs (input indices, a < b) currently in the list. For tests.
  [[nodiscard]] std::vector<std::array<std::int32_t, 2>> neighbour_pairs() const;
  // Forces rebuild of the neighbour list (and reordering) now. For tests
  // and benchmarks.
  void rebuild();
  // One force evaluation (contacts, history update, gravity) without moving
  // anything. For benchmarks of the contact kernel.
  void evaluate_forces() { compute_forces(true, false); }
  [[nodiscard]] std::size_t neighbour_count() const { return list_.pairs(); }
  // Pairs in the list that overlap now. For benchmarks: the force pass's
  // work is set by this as much as by the pair count.
  [[nodiscard]] std::size_t contact_count() const;
  // Whether this build and CPU can run the force pass eight lanes wide and
  // the environment lets it: RDEM_MAX_ISA=avx2 holds the pass to its AVX2
  // copy, what AVX2-only CPUs run, so that an AVX-512 machine times both.
  // Unset or avx512: no cap; any other value: the constructor throws Error.
  [[nodiscard]] static bool wide_vectors_available();
  // The copy of the force pass a default Config runs here: "avx512", "avx2",
  // or "scalar" (a build without AVX2 and FMA).
  [[nodiscard]] static const char* vector_isa();
  // The window the force pass sums the loads in since the last rebuild
  // (LoadWindow; 0: none, the loads are added in place). For tests.
  [[nodiscard]] std::int64_t load_window_slots() const { return window_.slots; }
  // The far particles of that window, and the strips of the cell grid
  // (CellGrid::strip_width; 0: none). For tests.
  [[nodiscard]] std::size_t load_window_far() const { return window_.far_particles(); }
  [[nodiscard]] std::int32_t cell_strip_width() const { return grid_.strip_width(); }
  // Steps whose kick and drift the force pass before took (Config::integrate_ahead_above). For tests.
  [[nodiscard]] long long steps_ahead() const { return steps_ahead_; }

 private:
  // The top wall's half kick (its particles' squared speed) and their new
  // velocity, then the particles' kick (contact and body forces) and drift,
  // which returns the largest squared speed (NaN-sticky through `sum`), and
  // the bookkeeping after a drift, either way.
  double kick_top_wall();
  void set_top_wall_velocities();
  double integrate_particles(double& sum);
  void finish_drift();
  void final_integrate();
  void accumulate_wall_forces();  // adds this step's wall forces to wall_sum_
  // The second half kick of a step is left pending and done in the same
  // pass as the next step's first half kick (the two use the same loads, and
  // the arithmetic is unchanged: v + a + a); readers see completed values.
  [[nodiscard]] Motion motion(std::size_t slot) const;
  void complete_kick();
  // Writes every particle's contact load, whole; `kicked`: the pending half
  // kick, which needs the last loads, is done. `ahead`: another step
  // follows unseen, so a windowed pass may take its kick and drift
  // (integrated_ahead_).
  void compute_forces(bool update_history, bool record, bool kicked = false, bool ahead = false);
  void advance(bool record, bool next_follows);  // step() and run()
  void finish_step_ahead(double top_speed2, bool record);
  void check_finite(double sum);  // throws BlowUpError naming a non-finite particle
  void permute(const std::vector<std::int32_t>& order);
  // The worst overlap of the entries from `from` on: a pass that stopped
  // integrating ahead at a blow-up flagged none before where it stopped.
  [[noreturn]] void report_blow_up(std::int64_t from);
  void refresh_derived_arrays();  // after construction, permutation, gravity change
  void plan_load_window();        // after a rebuild
  // Whether the next force pass adds onto cleared loads in place (one
  // thread, no window); the integration then clears them as it streams them.
  [[nodiscard]] bool adds_loads_in_place() const { return cfg_.threads == 1 && window_.slots == 0; }
  // Whether the next force pass sums its loads in the window (LoadWindow).
  [[nodiscard]] bool windowed_pass(bool update_history, bool record) const {
    return cfg_.threads == 1 && window_.slots > 0 && update_history && !record;
  }
  [[nodiscard]] bool ahead_pays() const { return pos_.size() >= cfg_.integrate_ahead_above; }
  static std::int64_t force_block_pairs();  // the pass's block of entries
  // The force pass over the entries [begin, end) (force_pass.cpp).
  template <bool Yade, bool Record, bool UpdateHistory>
  void force_pairs(std::int64_t begin, std::int64_t end, detail::PassShare& out);
  template <bool Yade, bool Record, bool UpdateHistory, bool Windowed>
  void run_pass(const force::PassData& d, std::int64_t begin, std::int64_t end, detail::PassShare& out);
  template <bool Yade>
  void pairs_of_law(std::int64_t begin, std::int64_t end, bool update_history, detail::PassShare& out);
  void pairs(std::int64_t begin, std::int64_t end, bool update_history, detail::PassShare& out);
  void pairs_threaded(bool update_history, bool record, int* bad);

  Config cfg_;
  // Records in slot order (slots are permuted by reordering).
  std::vector<PosRad> pos_;
  std::vector<Motion> mot_;
  std::vector<Load> load_;
  std::vector<Inverse> inverse_;
  std::vector<double> mass_;
  // Derived per slot (refresh_derived_arrays): the integration inverses, in
  // Load and for the window apart, the body force and the contact inverse
  // mass in Motion (0 for frozen: m* = the other's mass, as LIGGGHTS).
  std::vector<std::int32_t> top_slots_, bottom_slots_;
  std::vector<law::HertzCoefficients> pair_coef_;
  // Sum over the steps since the last rebuild of dt max|v|: no particle has
  // moved farther, so no pair has closed by more than twice this.
  double drift_bound_ = 0.0;
  std::vector<std::uint8_t> mat_, group_, intruder_;
  std::vector<std::int32_t> input_of_slot_, slot_of_input_;
  NeighborList list_;
  CellGrid grid_;  // kept between rebuilds to reuse its buffers
  std::int64_t prefetch_reach_ = -1;  // forward_reach of the list, or -1: no prefetch
  // The window the one-thread pass sums the loads in, where one pays
  // (load_window; with the prefetch), and its entries and far loads.
  LoadWindow window_;
  std::vector<Load> load_ring_, far_loads_;
  bool loads_cleared_ = false;  // by the integration, for the next pass
  // Whether the last pass took the next step's kick and drift for every
  // slot but the top wall's (Simulation::run), and what it measured of them.
  bool integrated_ahead_ = false;
  force::Ahead ahead_;
  // Whether the top wall's slots wait for this step's windowed pass to move
  // them (finish_step_ahead).
  bool top_wall_waits_ = false;
  long long steps_ahead_ = 0;
  std::vector<double> pair_yeff_, pair_geff_, pair_mu_;  // per material pair
  int nmat_ = 0;
  double beta_ = 0.0;
  double rmax_ = 0.0;
  double time_ = 0.0;
  long long step_ = 0;
  long long rebuilds_ = 0;
  long long free_count_ = 0;
  bool kick_pending_ = false;
  double top_vy_ = 0.0;
  double top_mass_ = 0.0;
  double top_fy_ = 0.0;  // contact force on the top wall in y, last evaluation
  std::array<double, 3> top_pos_{};
  bool wall_averaging_ = false;
  WallForces wall_sum_;
  long long wall_sum_steps_ = 0;
  // A contact's history across a rebuild, keyed by input indices.
  struct CarriedContact {
    std::int32_t a, b;
    std::array<double, 3> s;
    ShearSpring n;  // the last normal, where the law keeps it
  };
  void carry_history(const std::vector<CarriedContact>& carried, bool normals);
  // Buffers a rebuild permutes through and carries history in, kept between
  // rebuilds: fresh ones are new mappings above malloc's mmap threshold, and
  // at 1e6 particles their page faults doubled the rebuild's cost.
  struct RebuildScratch {
    std::vector<PosRad> pos;
    std::vector<Motion> mot;
    std::vector<Load> load;
    std::vector<double> real;
    std::vector<std::uint8_t> byte;
    std::vector<std::int32_t> index;
    std::vector<CarriedContact> carried;
    std::vector<std::int32_t> carried_at;  // per entry, the carried contact there
  } scratch_;
  // The force pass writes its contacts' springs (and normals) here, in entry
  // order, and then swaps them into the list: it reads the last ones as it goes.
  std::vector<ShearSpring> shear_out_, normal_out_;
  std::vector<ContactRecord> contacts_;
  std::vector<std::vector<Load>> thread_loads_;
  std::vector<std::vector<ContactRecord>> thread_records_;
  std::vector<std::vector<ShearSpring>> thread_springs_, thread_normals_;
};

}  // namespace rdem
