#include <numbers>

#include "dembench/trajectory.hpp"

namespace dembench {

const char* to_string(ParticleKind k) {
  switch (k) {
    case ParticleKind::bed: return "bed";
    case ParticleKind::intruder: return "intruder";
    case ParticleKind::wall_bottom: return "wall_bottom";
    case ParticleKind::wall_top: return "wall_top";
  }
  return "unknown";
}

double ParticleTable::mass(std::size_t i) const {
  const double r = radius[i];
  return density[i] * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

}  // namespace dembench
