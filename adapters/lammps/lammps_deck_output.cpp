// Output statements and the stage loop: particle and contact dumps, the wall
// file, thermo, pre-shear and production.
#include <fmt/format.h>

#include <algorithm>

#include "lammps_deck.hpp"

namespace dembench::lammps::deck {

std::string dumps(const Deck& deck) {
  std::string d;
  if (deck.frame_every <= 0) return d;
  d += fmt::format("dump dp all custom {} {} id x y z vx vy vz omegax omegay omegaz\n", deck.frame_every,
                   kParticleDump);
  d += "dump_modify dp format float %.17g\n";
  if (deck.contacts) {
    // pair/local lists every neighbour pair within the cutoff, touching or
    // not (the converter keeps those that overlap): the two ids, the centre
    // distance, the normal force on the first (fx fy fz) and its tangential
    // force (pair granular's single(): p1 p2 p3).
    d += "compute cpl all pair/local dist fx fy fz p1 p2 p3\n";
    d += "compute cpi all property/local patom1 patom2\n";
    d += fmt::format("dump dc all local {} {} c_cpi[1] c_cpi[2] c_cpl[1] c_cpl[2] c_cpl[3] c_cpl[4] c_cpl[5] "
                     "c_cpl[6] c_cpl[7]\n",
                     deck.frame_every, kContactDump);
    d += "dump_modify dc format float %.17g\n";
  }
  return d;
}

// Wall forces as interval means (docs/trajectory_schema.md, force_sampling):
// store/force keeps each wall particle's contact force, reduce sums it per
// wall every step, and ave/time averages the sums over the N steps ending
// at each sample. The print comes after ave/time, whose end_of_step has to
// run first on a sample step for its values to be current there.
std::string wall_output(const Deck& deck) {
  if (!deck.walls) return {};
  const long long every = deck.wall_every;
  std::string d;
  d += "compute ftop top reduce sum f_wallf[1] f_wallf[2] f_wallf[3]\n";
  d += "compute fbot bottom reduce sum f_wallf[1] f_wallf[2] f_wallf[3]\n";
  d += fmt::format("fix wall_mean all ave/time 1 {0} {0} c_ftop[1] c_ftop[2] c_ftop[3] c_fbot[1] "
                   "c_fbot[2] c_fbot[3]\n",
                   every);
  d += "compute tcom top com\n";
  d += "variable w_step equal step\n";
  const char* names[] = {"tx", "ty", "tz", "ftx", "fty", "ftz", "fbx", "fby", "fbz"};
  const char* srcs[] = {"c_tcom[1]",      "c_tcom[2]",      "c_tcom[3]",
                        "f_wall_mean[1]", "f_wall_mean[2]", "f_wall_mean[3]",
                        "f_wall_mean[4]", "f_wall_mean[5]", "f_wall_mean[6]"};
  std::string line = "${w_step}";
  for (int k = 0; k < 9; ++k) {
    // format(): 17 digits, where the default %.15g of equal-style variables loses two.
    d += fmt::format("variable w_{} equal {}\n", names[k], srcs[k]);
    d += fmt::format("variable s_{0} format w_{0} %.17g\n", names[k]);
    line += fmt::format(" ${{s_{}}}", names[k]);
  }
  // LAMMPS writes the title as given ("none" too): a comment line.
  d += fmt::format("fix wall_out all print {} \"{}\" file {} screen no title \"# dembench walls\"\n", every, line,
                   kWallFile);
  return d;
}

std::string thermo(long long every) {
  // flush yes: the log is the adapter's progress source while the run lasts.
  return fmt::format("thermo_style custom step atoms ke\nthermo_modify lost error norm no flush yes\nthermo {}\n",
                     every);
}

std::string shear_stages(const RunPlan& plan, const Deck& deck, bool has_bed, bool has_intruders) {
  std::string d = "# pre-shear: no gravity\n";
  if (plan.preshear_steps > 0) d += fmt::format("run {}\n", plan.preshear_steps);
  const long long prod = plan.production_steps;
  if (prod <= 0) return d;
  // Output covers the production only, as reference_dem's does; steps
  // restart at 0 so frames fall at the same times in every engine.
  d += "# production\nreset_timestep 0\n";
  d += wall_output(deck);
  d += dumps(deck);
  d += production_fixes(plan, has_bed, has_intruders);
  if (plan.write_output && has_intruders && plan.stop_height) {
    // Checked once per frame (reference_dem checks every 500 steps, YADE at
    // each output), so the run ends on a frame; `error continue` ends the
    // run quietly and the deck goes on to its end.
    const long long every = std::clamp(deck.frame_every > 0 ? deck.frame_every : plan.progress_every, 1LL, prod);
    d += "variable intruder_ymin equal bound(intruders,ymin)\n";
    d += fmt::format("fix intruder_stop all halt {} v_intruder_ymin < {} error continue\n", every,
                     num(*plan.stop_height));
  }
  return d + fmt::format("run {}\n", prod);
}

}  // namespace dembench::lammps::deck
