// The run plan of a case and state as the YADE driver's parameters.
// Why each choice: adapters/yade/README.md, "Mapping".
#include "yade_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "dembench/error.hpp"
#include "dembench/run_plan.hpp"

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

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

// One YADE FrictMat per state material, E already scaled in the plan; YADE
// takes the smaller friction angle of a pair, as design §4 does.
nlohmann::json materials(const RunPlan& plan) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : plan.materials) {
    // JSON escapes the name; the guard keeps it fit for YADE's `label` too.
    require_safe_name("A material name (YADE parameters)", m.name);
    out.push_back({{"name", m.name},
                   {"young", m.youngs},
                   {"poisson", m.poisson},
                   {"density", m.density},
                   {"friction", m.friction}});
  }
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

nlohmann::json common_part(const RunPlan& plan, const RunFiles& files,
                           const std::filesystem::path& module_dir) {
  return {{"yade_module_dir", module_dir.string()},
          {"error_path", files.error.string()},
          {"summary_path", files.summary.string()},
          {"progress_path", files.progress.string()},
          {"dt", plan.dt},
          {"restitution", plan.restitution},
          {"verlet_distance", plan.skin},
          {"materials", materials(plan)},
          // The plan's stages already hold any step cap (RunOptions::max_steps).
          {"max_steps", 0},
          {"progress_every", plan.progress_every},
          {"masks",
           {{"flowing", kMaskFlowing},
            {"wall_bottom", kMaskWallBottom},
            {"wall_top", kMaskWallTop},
            {"avoid_self", kMaskAvoidSelf}}}};
}

nlohmann::json output_part(const RunPlan& plan, const RunFiles& files) {
  return {{"write", plan.write_output},
          {"path", files.output.string()},
          {"initial_frame", plan.initial_frame},
          {"frame_every", plan.frame_every},
          {"wall_every", plan.wall_every},
          {"contacts", plan.contacts}};
}

nlohmann::json shear_parameters(const RunPlan& plan, const State& s, const RunFiles& files,
                                const std::filesystem::path& module_dir) {
  nlohmann::json p = common_part(plan, files, module_dir);
  p["mode"] = "shear";
  p["periodic"] = true;
  // A tall cell: YADE is periodic in y too, and an empty gap of twice the
  // bed's extent above the top wall keeps the y images apart.
  const double extent = std::max(s.box.y_max - s.box.y_min, plan.gap);
  p["cell"] = {s.box.lx, 3.0 * extent, s.box.lz};
  p["particles"] = particles(s, plan.velocity, plan.angular_velocity);
  p["fixed_rows"] = nlohmann::json::array();
  p["top_wall"] = {{"velocity", plan.top_velocity}, {"mass", plan.top_wall_mass}, {"load", plan.load}};
  // Production gravity as accelerations along -y, as every engine applies
  // it: the driver sets F_y = -m a on each free body.
  p["gravity"] = {{"bed", plan.bed_gravity}, {"intruder", plan.intruder_gravity}};
  p["stages"] = nlohmann::json::array(
      {{{"name", "pre-shear"},
        {"steps", plan.preshear_steps},
        {"gravity", false},
        {"output", false},
        {"top_load", plan.load}},
       {{"name", "production"},
        {"steps", plan.production_steps},
        {"gravity", true},
        {"output", true},
        {"freeze_top_wall", plan.constant_volume},
        // An intruder centre below this height ends the run (0: never).
        {"stop_intruder_height", plan.stop_height.value_or(0.0)}}});
  p["output"] = output_part(plan, files);
  return p;
}

nlohmann::json collision_parameters(const RunPlan& plan, const State& s, const RunFiles& files, const std::filesystem::path& module_dir) {
  nlohmann::json p = common_part(plan, files, module_dir);
  p["mode"] = "collision";
  p["periodic"] = false;
  p["cell"] = {0.0, 0.0, 0.0};
  p["particles"] = particles(s, plan.velocity, plan.angular_velocity);
  nlohmann::json fixed = nlohmann::json::array();
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == ParticleKind::wall_bottom || s.particles.kind[i] == ParticleKind::wall_top)
      fixed.push_back(i);
  p["fixed_rows"] = fixed;
  p["top_wall"] = {{"velocity", 0.0}, {"mass", 0.0}, {"load", 0.0}};
  p["gravity"] = {{"bed", 0.0}, {"intruder", 0.0}};
  p["stages"] = nlohmann::json::array({{{"name", "collision"}, {"steps", plan.production_steps}, {"gravity", false}}});
  p["output"] = output_part(plan, files);
  return p;
}

}  // namespace

nlohmann::json make_driver_parameters(const Case& c, const State& state, const RunOptions& options,
                                      const RunFiles& files, const std::filesystem::path& yade_module_dir) {
  const RunPlan plan = make_run_plan(c, state, options);
  return c.kind == CaseKind::shear ? shear_parameters(plan, state, files, yade_module_dir)
                                   : collision_parameters(plan, state, files, yade_module_dir);
}

}  // namespace dembench::yade
