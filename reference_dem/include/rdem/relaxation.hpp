#pragma once
// What the damped relaxation of a compacted bed needs to know about its
// slowest motion (design §3, "Shared initial state"): the piston and the bed
// breathing together as one elastic column. The contacts' own damping acts
// at the contact frequency and leaves this mode ringing for seconds.
#include "rdem/simulation.hpp"

namespace rdem {

struct BedColumn {
  Material material;       // of the bed particles (youngs already scaled)
  double radius = 0.0;     // m, mean
  double density = 0.0;    // kg/m^3
  double pressure = 0.0;   // Pa, the piston's load over the box area
  double height = 0.0;     // m, the compacted gap
};

// Angular frequency (rad/s) of the column's lowest compression mode: a chain
// of height/d contacts, each a Hertz spring linearised at the force P d^2,
// fixed at the bottom and free at the top. An estimate (within a factor of
// about two of the measured ringing), enough to set a damping rate.
double bed_compression_frequency(const BedColumn& column);

}  // namespace rdem
