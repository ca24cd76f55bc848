// Mapping a dembench case and state onto the YADE driver's parameters.
// Why each choice: adapters/yade/README.md, "Mapping".
#include "yade_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "dembench/error.hpp"

namespace dembench::yade {

RunFiles RunFiles::in(const std::filesystem::path& folder) {
  RunFiles f;
  f.folder = folder;
  f.driver = folder / "yade_driver.py";
  f.parameters = folder / "parameters.json";
  f.output = folder / "yade_output.h5";
  f.summary = folder / "summary.json";
  f.error = folder / "python_error.txt";
  f.progress = folder / "progress.json";
  f.log = folder / "yade.log";
  return f;
}

namespace {

void check_state(const State& s) {
  if (s.frames.size() != 1)
    throw EngineError(fmt::format("The YADE adapter needs a one-frame state, but the state has {} frames.",
                                  s.frames.size()));
  const auto n = s.particles.size();
  const auto& f = s.frames.front();
  if (s.particles.kind.size() != n || s.particles.radius.size() != n || s.particles.density.size() != n ||
      s.particles.material.size() != n || f.position.size() != n || f.velocity.size() != n ||
      f.angular_velocity.size() != n)
    throw EngineError("The state's particle table and its frame do not have the same number of particles.");
}

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

// One YADE FrictMat per state material, E divided by the case's stiffness
// scale exactly as the mixing rules of design §4 expect.
nlohmann::json materials(const Case& c, const State& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& name : s.particles.material_names) {
    const auto it = c.materials.find(name);
    if (it == c.materials.end())
      throw EngineError(fmt::format(
          "The state uses material '{}', which the case '{}' does not define.", name, c.name));
    const Material& m = it->second;
    out.push_back({{"name", name},
                   {"young", m.youngs_modulus / c.contact.stiffness_scale},
                   {"poisson", m.poisson_ratio},
                   {"density", m.density},
                   {"friction", m.friction}});
  }
  for (const auto idx : s.particles.material)
    if (idx < 0 || static_cast<std::size_t>(idx) >= s.particles.material_names.size())
      throw EngineError(fmt::format("The state's material index {} has no material name.", idx));
  return out;
}

nlohmann::json particles(const State& s, const std::vector<Vec3>& velocity,
                         const std::vector<Vec3>& angular_velocity) {
  const auto& p = s.particles;
  const auto& f = s.frames.front();
  nlohmann::json kind = nlohmann::json::array(), radius = nlohmann::json::array(),
                 density = nlohmann::json::array(), material = nlohmann::json::array(),
                 position = nlohmann::json::array(), vel = nlohmann::json::array(),
                 ang = nlohmann::json::array();
  for (std::size_t i = 0; i < p.size(); ++i) {
    kind.push_back(static_cast<int>(p.kind[i]));
    radius.push_back(p.radius[i]);
    density.push_back(p.density[i]);
    material.push_back(p.material[i]);
    position.push_back(vec(f.position[i]));
    vel.push_back(vec(velocity[i]));
    ang.push_back(vec(angular_velocity[i]));
  }
  return {{"kind", kind},         {"radius", radius},     {"density", density}, {"material", material},
          {"position", position}, {"velocity", vel},      {"angular_velocity", ang}};
}

long long steps_for(double duration, double dt) {
  return duration > 0 ? static_cast<long long>(std::llround(duration / dt)) : 0;
}

nlohmann::json common_part(const Case& c, const RunOptions& o, const RunFiles& files,
                           const std::filesystem::path& module_dir, double dt) {
  return {{"yade_module_dir", module_dir.string()},
          {"error_path", files.error.string()},
          {"summary_path", files.summary.string()},
          {"progress_path", files.progress.string()},
          {"dt", dt},
          {"restitution", c.contact.restitution},
          {"max_steps", o.max_steps},
          {"masks",
           {{"flowing", kMaskFlowing},
            {"wall_bottom", kMaskWallBottom},
            {"wall_top", kMaskWallTop},
            {"avoid_self", kMaskAvoidSelf}}}};
}

nlohmann::json shear_parameters(const Case& c, const State& s, const RunOptions& o, const RunFiles& files,
                                const std::filesystem::path& module_dir) {
  const DerivedQuantities q = derive(c);
  const ShearCase& sc = c.shear;
  const WallPlanes planes = measure_wall_planes(s);
  const double h = planes.y_top - planes.y_bottom;
  if (!(h > 0))
    throw EngineError(fmt::format(
        "The state for case '{}' has its top wall below its bottom wall (gap {} m).", c.name, h));
  if (!(s.box.lx > 0 && s.box.lz > 0))
    throw EngineError(fmt::format("The state for case '{}' has no periodic box (Lx = {}, Lz = {}).", c.name,
                                  s.box.lx, s.box.lz));
  const double u = sc.driving.top_velocity;
  // Strains are measured with the state's own gap, as reference_dem does.
  const double shear_rate = u / h;
  const double t_pre = u != 0.0 ? sc.protocol.preshear_strain / shear_rate : 0.0;
  const double t_prod =
      u != 0.0 ? std::max(0.0, sc.protocol.max_strain - sc.protocol.preshear_strain) / shear_rate : 0.0;
  // Linear start profile (design §3): from rest the shear stays localised.
  const auto n = s.particles.size();
  std::vector<Vec3> vel(n, Vec3::Zero()), ang(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = s.particles.kind[i];
    if (k == ParticleKind::wall_top) vel[i] = Vec3(u, 0, 0);
    if (k != ParticleKind::bed && k != ParticleKind::intruder) continue;
    vel[i] = Vec3(shear_rate * (s.frames.front().position[i].y() - planes.y_bottom), 0, 0);
    ang[i] = Vec3(0, 0, -0.5 * shear_rate);
  }
  const double extent = std::max(s.box.y_max - s.box.y_min, h);
  const bool constant_volume = sc.driving.boundary == Boundary::constant_volume;
  const double load = q.load;
  nlohmann::json p = common_part(c, o, files, module_dir, q.dt);
  p["mode"] = "shear";
  p["periodic"] = true;
  // A tall cell: YADE is periodic in y too, and an empty gap of twice the
  // bed's extent above the top wall keeps the y images apart.
  p["cell"] = {s.box.lx, 3.0 * extent, s.box.lz};
  p["verlet_distance"] = q.skin;
  p["materials"] = materials(c, s);
  p["particles"] = particles(s, vel, ang);
  p["fixed_rows"] = nlohmann::json::array();
  p["top_wall"] = {{"velocity", u}, {"mass", q.top_wall_mass}, {"load", load}};
  // Production gravity as accelerations along -y from derive(), as every
  // engine applies it: the driver sets F_y = -m a on each free body.
  p["gravity"] = {{"mode", to_string(sc.gravity.mode)},
                  {"bed", q.bed_gravity},
                  {"intruder", q.intruder_gravity}};
  // Intruder centre closer than this to the bottom plane ends the run.
  const double stop_height = sc.protocol.stop_intruder_distance > 0
                                 ? planes.y_bottom + sc.protocol.stop_intruder_distance
                                 : 0.0;
  p["stages"] = nlohmann::json::array(
      {{{"name", "pre-shear"},
        {"steps", steps_for(t_pre, q.dt)},
        {"gravity", false},
        {"output", false},
        {"top_load", load}},
       {{"name", "production"},
        {"steps", steps_for(t_prod, q.dt)},
        {"gravity", true},
        {"output", true},
        {"freeze_top_wall", constant_volume},
        {"stop_intruder_height", stop_height}}});
  const long long frame_every = steps_for(sc.output.frame_interval, q.dt);
  const long long wall_every = steps_for(sc.output.wall_interval, q.dt);
  p["output"] = {{"write", o.write_output},
                 {"path", files.output.string()},
                 {"initial_frame", false},
                 {"frame_every", frame_every > 0 ? std::max(1LL, frame_every) : 0},
                 {"wall_every", wall_every > 0 ? std::max(1LL, wall_every) : 0},
                 {"contacts", sc.output.contacts}};
  p["progress_every"] = std::max(1LL, steps_for(0.01, q.dt));
  return p;
}

nlohmann::json collision_parameters(const Case& c, const State& s, const RunOptions& o,
                                    const RunFiles& files, const std::filesystem::path& module_dir) {
  const DerivedQuantities q = derive(c);
  const CollisionCase& col = c.collision;
  nlohmann::json p = common_part(c, o, files, module_dir, q.dt);
  p["mode"] = "collision";
  p["periodic"] = false;
  p["cell"] = {0.0, 0.0, 0.0};
  p["verlet_distance"] = 0.0;
  p["materials"] = materials(c, s);
  p["particles"] = particles(s, s.frames.front().velocity, s.frames.front().angular_velocity);
  nlohmann::json fixed = nlohmann::json::array();
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == ParticleKind::wall_bottom || s.particles.kind[i] == ParticleKind::wall_top)
      fixed.push_back(i);
  p["fixed_rows"] = fixed;
  p["top_wall"] = {{"velocity", 0.0}, {"mass", 0.0}, {"load", 0.0}};
  p["gravity"] = {{"mode", "none"}, {"bed", 0.0}, {"intruder", 0.0}};
  p["stages"] = nlohmann::json::array(
      {{{"name", "collision"},
        {"steps", static_cast<long long>(std::ceil(q.collision_duration / q.dt))},
        {"gravity", false}}});
  const long long every = col.output_interval > 0 ? std::max(1LL, steps_for(col.output_interval, q.dt)) : 1;
  p["output"] = {{"write", o.write_output},
                 {"path", files.output.string()},
                 {"initial_frame", true},
                 {"frame_every", every},
                 {"wall_every", 0},
                 {"contacts", true}};
  return p;
}

}  // namespace

WallPlanes measure_wall_planes(const State& state) {
  // As reference_dem's measure_gap: the top of the bottom monolayer (lowest
  // bottom-wall centre + its radius) and the underside of the top monolayer
  // (highest top-wall centre - its radius), so both engines use one h.
  const auto& p = state.particles;
  const auto& f = state.frames.front();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, r_lo = 0.0, r_hi = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = f.position[i].y();
    if (p.kind[i] == ParticleKind::wall_bottom && y < lo) {
      lo = y;
      r_lo = p.radius[i];
    } else if (p.kind[i] == ParticleKind::wall_top && y > hi) {
      hi = y;
      r_hi = p.radius[i];
    }
  }
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw EngineError("The shear state needs both a bottom wall and a top wall (particle kinds wall_bottom, "
                      "wall_top).");
  return {lo + r_lo, hi - r_hi};
}

nlohmann::json make_driver_parameters(const Case& c, const State& state, const RunOptions& options,
                                      const RunFiles& files, const std::filesystem::path& yade_module_dir) {
  check_state(state);
  return c.kind == CaseKind::shear ? shear_parameters(c, state, options, files, yade_module_dir)
                                   : collision_parameters(c, state, options, files, yade_module_dir);
}

}  // namespace dembench::yade
