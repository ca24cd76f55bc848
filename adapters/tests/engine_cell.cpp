#include "engine_cell.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <utility>

#include "dembench/engine.hpp"

namespace dembench::enginetest {
namespace {

namespace fs = std::filesystem;

int material_index(const Case& c, const std::string& name) {
  int k = 0;
  for (const auto& [n, m] : c.materials) {
    if (n == name) return k;
    ++k;
  }
  return -1;
}

void add_particle(State& s, const Case& c, ParticleKind kind, const std::string& material,
                  double radius, const Vec3& x) {
  auto& p = s.particles;
  p.id.push_back(static_cast<std::int64_t>(p.id.size()));
  p.kind.push_back(kind);
  p.radius.push_back(radius);
  p.density.push_back(c.materials.at(material).density);
  p.material.push_back(material_index(c, material));
  auto& f = s.frames.front();
  f.position.push_back(x);
  f.velocity.push_back(Vec3::Zero());
  f.angular_velocity.push_back(Vec3::Zero());
}

fs::path& root_setting() {
  static fs::path root = DEMBENCH_SOURCE_DIR;
  return root;
}

std::vector<std::string>& engines_setting() {
  static std::vector<std::string> names;
  return names;
}

}  // namespace

fs::path data_root() { return root_setting(); }
void set_data_root(fs::path root) { root_setting() = std::move(root); }
void set_engines_under_test(std::vector<std::string> names) { engines_setting() = std::move(names); }

Case empty_cell_case(GravityMode mode) {
  Case c = load_case(data_root() / "adapters/tests/data/empty_cell.toml");
  c.shear.gravity.mode = mode;
  return c;
}

CellPlanes cell_planes(const Case& c) {
  const double dw = c.shear.geometry.wall_sphere_diameter;
  return {dw, dw + c.shear.geometry.bed_height};
}

State empty_cell_state(const Case& c, const std::vector<FreeSphere>& free) {
  const auto& g = c.shear.geometry;
  const auto& names = c.shear.particles;
  State s;
  s.header.engine = "test";
  s.header.case_name = c.name;
  s.header.case_sha256 = c.sha256();
  s.header.case_text = c.source_text;
  for (const auto& [name, m] : c.materials) s.particles.material_names.push_back(name);
  s.frames.emplace_back();
  const double rw = 0.5 * g.wall_sphere_diameter;
  const CellPlanes planes = cell_planes(c);
  const auto nx = static_cast<int>(std::lround(g.box_x / g.wall_sphere_diameter));
  const auto nz = static_cast<int>(std::lround(g.box_z / g.wall_sphere_diameter));
  for (const auto& [kind, y] : {std::pair{ParticleKind::wall_bottom, planes.y_bottom - rw},
                                std::pair{ParticleKind::wall_top, planes.y_top + rw}})
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k)
        add_particle(s, c, kind, names.wall_material, rw,
                     Vec3((i + 0.5) * g.wall_sphere_diameter, y, (k + 0.5) * g.wall_sphere_diameter));
  for (const auto& f : free)
    add_particle(s, c, f.kind,
                 f.kind == ParticleKind::intruder ? names.intruder_material : names.bed_material,
                 0.5 * g.diameter, f.position);
  s.contacts.emplace_back();
  s.box.lx = g.box_x;
  s.box.lz = g.box_z;
  s.box.periodic_x = s.box.periodic_z = true;
  s.box.y_min = 0.0;
  s.box.y_max = planes.y_top + 2.0 * rw;
  return s;
}

void set_steps(Case& c, long long preshear_steps, long long production_steps, long long sample_every) {
  auto& sc = c.shear;
  const double dt = derive(c).dt;
  const double strain_per_step = dt * sc.driving.top_velocity / sc.geometry.bed_height;
  sc.protocol.preshear_strain = static_cast<double>(preshear_steps) * strain_per_step;
  sc.protocol.max_strain = static_cast<double>(preshear_steps + production_steps) * strain_per_step;
  sc.output.frame_interval = static_cast<double>(sample_every) * dt;
  sc.output.wall_interval = static_cast<double>(sample_every) * dt;
  sc.output.contacts = true;
}

std::string unavailable(const std::string& engine) {
  const Availability a = make_engine(engine)->probe();
  if (!a.found) return engine + " is not installed: " + a.reason;
  if (!a.runnable) return engine + " is found but its adapter cannot run cases: " + a.reason;
  return {};
}

Trajectory run(const std::string& engine, const Case& c, const State& s, const std::string& tag) {
  // The pid keeps tests that ctest runs side by side out of each other's folders.
  const fs::path dir = fs::temp_directory_path() /
                       ("dembench_engine_cell_" + engine + "_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(120);
  const fs::path out = dir / "trajectory.h5";
  make_engine(engine)->run(c, s, out, o);
  Trajectory t = read_trajectory(out);
  fs::remove_all(dir);
  return t;
}

std::vector<std::string> engine_names() {
  if (!engines_setting().empty()) return engines_setting();
  std::vector<std::string> names;
  for (const auto& e : engine_registry()) names.push_back(e.name);
  return names;
}

}  // namespace dembench::enginetest
