// A state checked against the case it is run with (state_match.hpp).
#include "dembench/state_match.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "dembench/error.hpp"

namespace dembench {
namespace {

using Problems = std::vector<std::string>;

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

void compare(Problems& out, const char* what, double state_value, double case_value) {
  if (!close(state_value, case_value))
    out.push_back(fmt::format("{}: {:.9g} in the state, {:.9g} in the case", what, state_value, case_value));
}

// What the particles themselves say, whatever the state's stored case text.
void compare_particles(Problems& out, const State& s, const Case& c) {
  const auto& g = c.shear.geometry;
  compare(out, "box length x (m)", s.box.lx, g.box_x);
  compare(out, "box length z (m)", s.box.lz, g.box_z);
  const auto& pt = s.particles;
  long long intruders = 0;
  for (auto k : pt.kind) intruders += k == ParticleKind::intruder ? 1 : 0;
  if (intruders != c.shear.particles.intruder_count)
    out.push_back(fmt::format("intruders: {} in the state, {} in the case", intruders,
                              c.shear.particles.intruder_count));
  const double r = 0.5 * g.diameter;
  const double slack = 1e-9 * r;
  bool radius_reported = false, material_reported = false;
  for (std::size_t i = 0; i < pt.size(); ++i) {
    const auto k = pt.kind[i];
    if (k != ParticleKind::bed && k != ParticleKind::intruder) continue;
    const std::string& want = k == ParticleKind::bed ? c.shear.particles.bed_material : c.shear.particles.intruder_material;
    const auto idx = pt.material[i];
    const bool named = idx >= 0 && static_cast<std::size_t>(idx) < pt.material_names.size();
    const auto m = c.materials.find(want);
    if (!material_reported && (!named || pt.material_names[idx] != want ||
                               (m != c.materials.end() && !close(pt.density[i], m->second.density)))) {
      out.push_back(fmt::format("{} particle {}: material '{}' of density {:.6g} kg/m^3 in the state; the case "
                                "asks for '{}'{}",
                                to_string(k), i, named ? pt.material_names[idx] : "?", pt.density[i], want,
                                m != c.materials.end() ? fmt::format(" of {:.6g} kg/m^3", m->second.density) : ""));
      material_reported = true;
    }
    const double lo = (1.0 - g.radius_spread) * r - slack, hi = (1.0 + g.radius_spread) * r + slack;
    if (!radius_reported && k == ParticleKind::bed && (pt.radius[i] < lo || pt.radius[i] > hi)) {
      out.push_back(fmt::format("bed particle {}: radius {:.6g} m in the state, outside the case's [{:.6g}, {:.6g}] m",
                                i, pt.radius[i], lo, hi));
      radius_reported = true;
    }
  }
}

// The keys that shape a state, from the case it was prepared from.
void compare_shaping_keys(Problems& out, const Case& sc, const Case& c) {
  const auto& a = sc.shear;
  const auto& b = c.shear;
  compare(out, "[geometry] diameter (m)", a.geometry.diameter, b.geometry.diameter);
  compare(out, "[geometry] radius_spread", a.geometry.radius_spread, b.geometry.radius_spread);
  compare(out, "[geometry] bed height (m)", a.geometry.bed_height, b.geometry.bed_height);
  compare(out, "[geometry] wall sphere diameter (m)", a.geometry.wall_sphere_diameter, b.geometry.wall_sphere_diameter);
  compare(out, "[geometry] fin spacing (m)", a.geometry.fin_spacing, b.geometry.fin_spacing);
  compare(out, "[driving] pressure (Pa)", a.driving.pressure, b.driving.pressure);
  compare(out, "[gravity] g (m/s^2)", a.gravity.g, b.gravity.g);
  compare(out, "[contact] restitution", sc.contact.restitution, c.contact.restitution);
  compare(out, "[contact] stiffness_scale", sc.contact.stiffness_scale, c.contact.stiffness_scale);
  compare(out, "[protocol] initial_packing_fraction", a.protocol.initial_packing_fraction,
          b.protocol.initial_packing_fraction);
  if (a.protocol.seed != b.protocol.seed)
    out.push_back(fmt::format("[protocol] seed: {} in the state, {} in the case", a.protocol.seed, b.protocol.seed));
  for (const auto& [name, m] : c.materials) {
    const auto it = sc.materials.find(name);
    if (it == sc.materials.end()) continue;  // unused by the state: the particle check covers the used ones
    const auto& s = it->second;
    compare(out, fmt::format("material '{}' density", name).c_str(), s.density, m.density);
    compare(out, fmt::format("material '{}' youngs_modulus", name).c_str(), s.youngs_modulus, m.youngs_modulus);
    compare(out, fmt::format("material '{}' poisson_ratio", name).c_str(), s.poisson_ratio, m.poisson_ratio);
    compare(out, fmt::format("material '{}' friction", name).c_str(), s.friction, m.friction);
  }
}

}  // namespace

void check_state_matches_case(const State& state, const std::filesystem::path& state_file, const Case& c) {
  if (c.kind != CaseKind::shear) return;
  Problems problems;
  compare_particles(problems, state, c);
  if (!state.header.case_text.empty()) {
    Case sc;
    try {
      sc = parse_case(state.header.case_text, state_file.string() + ":/case");
    } catch (const CaseError& e) {
      throw Error(fmt::format("{}: the case stored in the state is not valid, so the state cannot be checked "
                              "against {}: {}",
                              state_file.string(), c.source_path.string(), e.what()));
    }
    if (sc.kind != CaseKind::shear)
      problems.emplace_back("the state was prepared from a collision case");
    else
      compare_shaping_keys(problems, sc, c);
  }
  if (problems.empty()) return;
  std::string list;
  for (const auto& p : problems) list += "\n  " + p;
  throw Error(fmt::format("The state {} was not prepared for case '{}' ({}); {} mismatch(es):{}\nPrepare a state "
                          "for this case with 'dembench prepare'.",
                          state_file.string(), c.name, c.source_path.string(), problems.size(), list));
}

}  // namespace dembench
