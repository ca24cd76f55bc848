// Output statements: particle and contact dumps, the wall file, thermo.
#include <fmt/format.h>

#include "liggghts_deck.hpp"

namespace dembench::liggghts::deck {

std::string dumps(const Deck& deck) {
  std::string d;
  if (deck.frame_every <= 0) return d;
  std::string fmt_particles = "%d";
  for (int k = 0; k < 9; ++k) fmt_particles += " %.17g";
  d += fmt::format("dump dp all custom {} {} id x y z vx vy vz omegax omegay omegaz\n", deck.frame_every,
                   kParticleDump);
  d += fmt::format("dump_modify dp format \"{}\"\n", fmt_particles);
  if (deck.contacts) {
    // Exactly these 19 columns (LIGGGHTS 3.8): pos(6) id(3) force(3)
    // force_normal(3) force_tangential(3) delta(1).
    d += "compute cpl all pair/gran/local pos id force force_normal force_tangential delta\n";
    std::string cols, fmt_contacts;
    for (int k = 1; k <= 19; ++k) {
      cols += fmt::format(" c_cpl[{}]", k);
      fmt_contacts += k == 1 ? "%.17g" : " %.17g";
    }
    d += fmt::format("dump dc all local {} {}{}\n", deck.frame_every, kContactDump, cols);
    d += fmt::format("dump_modify dc format \"{}\"\n", fmt_contacts);
  }
  return d;
}

// Wall forces as interval means (docs/trajectory_schema.md, force_sampling):
// store/force keeps each wall particle's contact force, reduce sums it per
// wall every step, and ave/time averages the sums over the N steps ending
// at each sample. The print must come after ave/time, whose end_of_step has
// to run first on a sample step for its values to be current there.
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
    d += fmt::format("variable w_{} equal {}\n", names[k], srcs[k]);
    line += fmt::format(" ${{w_{}}}", names[k]);
  }
  d += fmt::format("fix wall_out all print {} \"{}\" file {} screen no title none\n", every, line, kWallFile);
  return d;
}

std::string thermo(long long every) {
  // flush yes: the log is the adapter's progress source while the run lasts.
  return fmt::format("thermo_style custom step atoms ke\nthermo_modify lost error norm no flush yes\nthermo {}\n",
                     every);
}

}  // namespace dembench::liggghts::deck
