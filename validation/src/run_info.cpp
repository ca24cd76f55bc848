// RunInfo from the case text stored in the trajectory: kept apart from the
// extractor core so synthetic trajectories can be measured without a case.
#include <cmath>

#include <fmt/format.h>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation {

RunInfo run_info(const Trajectory& t, const Case& c) {
  if (c.kind != CaseKind::shear)
    throw Error(fmt::format("Case '{}' is not a shear case; extract measures shear-cell runs only.",
                            c.name));
  const ShearCase& s = c.shear;
  const DerivedQuantities dq = derive(c);
  RunInfo r;
  r.engine = t.header.engine;
  r.engine_version = t.header.engine_version;
  r.case_name = t.header.case_name.empty() ? c.name : t.header.case_name;
  r.case_sha256 = t.header.case_sha256.empty() ? c.sha256() : t.header.case_sha256;
  r.contact_law = c.contact.law;
  r.conditions_sha256 = c.source_text.empty() ? std::string{} : c.conditions_sha256();
  r.diameter = s.geometry.diameter;
  const auto density = [&](const std::string& name) {
    const auto it = c.materials.find(name);
    return it == c.materials.end() ? kNaN : it->second.density;
  };
  r.rho_light = density(s.particles.bed_material);
  r.rho_heavy = density(s.particles.intruder_material);
  r.g = s.gravity.g;
  r.full_gravity = s.gravity.mode == GravityMode::full;
  r.gravity_mode = to_string(s.gravity.mode);
  r.bed_gravity = dq.bed_gravity;
  r.intruder_gravity = dq.intruder_gravity;
  r.constant_volume = s.driving.boundary == Boundary::constant_volume;
  r.pressure_setpoint = s.driving.pressure;
  r.top_velocity = s.driving.top_velocity;
  r.stiffness_scale = c.contact.stiffness_scale;
  r.restitution = c.contact.restitution;
  r.rigidity_kappa = dq.rigidity_kappa;
  r.dt = t.timing.dt > 0.0 ? t.timing.dt : dq.dt;
  r.lx = s.geometry.box_x > 0.0 ? s.geometry.box_x : t.box.lx;
  r.lz = s.geometry.box_z > 0.0 ? s.geometry.box_z : t.box.lz;
  r.preshear_time = dq.preshear_time;
  r.steps = t.timing.steps;
  r.loop_seconds = t.timing.loop_seconds;
  return r;
}

void fill_gravity(RunInfo& r) {
  if (r.gravity_mode.empty()) r.gravity_mode = r.full_gravity ? "full" : "modified";
  r.full_gravity = r.gravity_mode == "full";
  const GravityMode m = r.full_gravity ? GravityMode::full
                        : r.gravity_mode == "intruder_weight" ? GravityMode::intruder_weight
                                                              : GravityMode::modified;
  if (!std::isfinite(r.bed_gravity)) r.bed_gravity = bed_gravity(m, r.g);
  // Without both densities the net factor is unknown: the full weight then.
  const bool densities = r.rho_heavy > 0.0 && r.rho_light > 0.0;
  if (!std::isfinite(r.intruder_gravity))
    r.intruder_gravity = densities ? intruder_gravity(m, r.g, r.rho_light, r.rho_heavy) : r.g;
}

RunInfo run_info(const Trajectory& t) {
  if (t.header.case_text.empty())
    throw SchemaError("The trajectory has an empty /case; extract needs the case text to know "
                      "the stages and materials.");
  const Case c = parse_case(t.header.case_text, "/case of the trajectory");
  return run_info(t, c);
}

Observables extract(const Trajectory& t, const ExtractOptions& options) {
  return extract(t, run_info(t), options);
}

}  // namespace dembench::validation
