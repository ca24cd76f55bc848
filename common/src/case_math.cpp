// The mixing rules and time scales of design §4 and §9, shared by every engine
// adapter so that "the same case" means the same numbers everywhere.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dembench/case.hpp"

namespace dembench {

double effective_youngs(const Material& a, const Material& b, double stiffness_scale) {
  const double ea = a.youngs_modulus / stiffness_scale;
  const double eb = b.youngs_modulus / stiffness_scale;
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / ea +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / eb);
}

double effective_shear(const Material& a, const Material& b, double stiffness_scale) {
  const double ea = a.youngs_modulus / stiffness_scale;
  const double eb = b.youngs_modulus / stiffness_scale;
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / ea +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / eb);
}

double pair_friction(const Material& a, const Material& b) {
  return std::min(a.friction, b.friction);
}

double hertz_contact_time(double m_eff, double r_eff, double y_eff, double v) {
  return 2.87 * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
}

double rayleigh_time(double radius, const Material& m, double stiffness_scale) {
  const double shear_modulus = m.youngs_modulus / stiffness_scale / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * radius * std::sqrt(m.density / shear_modulus) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace dembench
