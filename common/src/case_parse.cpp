// TOML -> Case. The keys and their defaults are documented in cases/SCHEMA.md;
// every read goes through Section so unknown, missing and mistyped keys are
// all reported together with their lines.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "case_reader.hpp"
#include "case_validate.hpp"
#include "dembench/case.hpp"

namespace dembench {

using detail::Section;

namespace {

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

void read_materials(detail::ParseContext& ctx, Section& root, Case& c) {
  const toml::table* t = root.table("materials", true);
  Section mats(ctx, t, "materials", t != nullptr ? line_of(*t) : 0);
  for (const auto& [name, table] : mats.subtables()) {
    Section s(ctx, table, "materials." + name, line_of(*table));
    detail::check_name(ctx, line_of(*table), "materials." + name, name);
    Material m;
    m.name = name;
    m.density = s.number("density", true, detail::positive()).value_or(0.0);
    m.youngs_modulus = s.number("youngs_modulus", true, detail::positive()).value_or(0.0);
    m.poisson_ratio = s.number("poisson_ratio", true, detail::in_open(-1.0, 0.5)).value_or(0.0);
    m.friction = s.number("friction", true, detail::non_negative()).value_or(0.0);
    s.finish();
    c.materials.emplace(name, m);
  }
  mats.finish();
}

void read_contact(detail::ParseContext& ctx, Section& root, Case& c) {
  const toml::table* t = root.table("contact", false);
  Section s(ctx, t, "contact", t != nullptr ? line_of(*t) : 0);
  c.contact.restitution = s.number_or("restitution", 0.9, detail::in_open_closed(0.0, 1.0));
  c.contact.stiffness_scale = s.number_or("stiffness_scale", 100.0, detail::positive());
  c.contact.law = s.string("law", false, known_contact_laws()).value_or("");
  s.finish();
}

// An optional [name] table of the root; absent, every read yields its default.
Section optional_section(detail::ParseContext& ctx, Section& root, const char* name) {
  const toml::table* t = root.table(name, false);
  return Section(ctx, t, name, t != nullptr ? line_of(*t) : 0);
}

void read_shear_geometry(detail::ParseContext& ctx, Section& root, ShearGeometry& g) {
  Section s = optional_section(ctx, root, "geometry");
  g.diameter = s.number_or("diameter", 0.009, detail::positive());
  const double d = g.diameter;
  g.radius_spread = s.number_or("radius_spread", 0.1, detail::in_open(-1e-12, 1.0));
  g.box_x = d * s.number_or("box_x_d", 20.0, detail::positive());
  g.box_z = d * s.number_or("box_z_d", 20.0, detail::positive());
  g.bed_height = d * s.number_or("bed_height_d", 15.0, detail::positive());
  g.wall_sphere_diameter = d * s.number_or("wall_sphere_diameter_d", 1.0, detail::positive());
  g.fin_spacing = d * s.number_or("fin_spacing_d", 5.0, detail::non_negative());
  s.finish();
}

void read_shear_particles(detail::ParseContext& ctx, Section& root, double d, ShearParticles& p) {
  Section s = optional_section(ctx, root, "particles");
  p.bed_material = s.string("bed", true).value_or("");
  p.intruder_material = s.string("intruder", true).value_or("");
  p.wall_material = s.string("wall", false).value_or(p.bed_material);
  // Read as a 64-bit integer, stored as an int: a count that does not fit is refused, not truncated.
  p.intruder_count = static_cast<int>(
      s.integer("intruder_count", false, detail::in_closed(0, std::numeric_limits<int>::max())).value_or(8));
  p.intruder_top_clearance = d * s.number_or("intruder_top_clearance_d", 2.0, detail::non_negative());
  p.intruder_region_fraction = s.number_or("intruder_region_fraction", 1.0 / 3.0, detail::in_open_closed(0.0, 1.0));
  s.finish();
}

void read_shear_driving(detail::ParseContext& ctx, Section& root, Driving& dr) {
  Section s = optional_section(ctx, root, "driving");
  dr.top_velocity = s.number("top_velocity", true, detail::positive()).value_or(1.0);
  const auto b = s.string("boundary", false, {"constant_pressure", "constant_volume"});
  dr.boundary = b.value_or("constant_pressure") == "constant_volume" ? Boundary::constant_volume
                                                                     : Boundary::constant_pressure;
  dr.pressure = s.number("pressure", true, detail::positive()).value_or(78.0);
  s.finish();
}

void read_shear_gravity(detail::ParseContext& ctx, Section& root, Gravity& gravity) {
  Section s = optional_section(ctx, root, "gravity");
  const auto m = s.string("mode", false, {"modified", "intruder_weight", "full"}).value_or("modified");
  gravity.mode = m == "full"              ? GravityMode::full
                 : m == "intruder_weight" ? GravityMode::intruder_weight
                                          : GravityMode::modified;
  gravity.g = s.number_or("g", 9.81, detail::positive());
  s.finish();
}

void read_shear_time(detail::ParseContext& ctx, Section& root, double d, TimeStepping& t) {
  Section s = optional_section(ctx, root, "time");
  t.dt_fraction = s.number_or("dt_fraction", 0.02, detail::in_open_closed(0.0, 1.0));
  t.impact_speed = s.number_or("impact_speed", 0.0, detail::non_negative());
  t.dt = s.number_or("dt", 0.0, detail::non_negative());
  t.skin = d * s.number_or("skin_d", 0.1, detail::non_negative());
  s.finish();
}

// protocol.target_uncertainty = { name = relative target, ... }: an
// unknown name is reported with every allowed one, not just the closest.
void read_target_uncertainty(detail::ParseContext& ctx, Section& protocol, Protocol& p) {
  const std::string key = protocol.full("target_uncertainty");
  const toml::table* t = protocol.table("target_uncertainty", false);
  if (t == nullptr) return;
  Section s(ctx, t, key, line_of(*t));
  const auto& allowed = early_stop_observables();
  for (const auto& [name, node] : *t) {
    const std::string n(name.str());
    if (std::find(allowed.begin(), allowed.end(), n) != allowed.end()) continue;
    s.known(n);
    ctx.add(line_of(node), key + "." + n,
            fmt::format("'{}' is not an observable the early stop can target; the allowed names are {}.", n,
                        fmt::format("'{}'", fmt::join(allowed, "', '"))));
  }
  for (const auto& n : allowed)
    if (const auto v = s.number(n, false, detail::positive())) p.target_uncertainty[n] = *v;
  if (t->empty())
    ctx.add(line_of(*t), key, "is empty; name at least one observable, or remove the key to run to max_strain.");
  s.finish();
}

void read_shear_protocol(detail::ParseContext& ctx, Section& root, double d, Protocol& p) {
  Section s = optional_section(ctx, root, "protocol");
  p.seed = static_cast<std::uint64_t>(s.integer("seed", false, detail::non_negative()).value_or(1));
  p.initial_packing_fraction = s.number_or("initial_packing_fraction", 0.3, detail::in_open(0.0, 0.6));
  p.compaction_max_time = s.number_or("compaction_max_time", 2.0, detail::positive());
  p.compaction_ke_ratio = s.number_or("compaction_ke_ratio", 1e-6, detail::positive());
  p.preshear_strain = s.number_or("preshear_strain", 5.0, detail::non_negative());
  p.max_strain = s.number_or("max_strain", 50.0, detail::positive());
  p.max_preshear_strain = s.number_or("max_preshear_strain", p.max_preshear_strain,
                                      detail::non_negative());
  p.stop_intruder_distance = d * s.number_or("stop_intruder_distance_d", 2.0, detail::non_negative());
  read_target_uncertainty(ctx, s, p);
  // Default: a quarter of the production, so that the stationarity test
  // and the block errors have something to judge before the first stop.
  p.min_strain = s.number_or("min_strain", p.preshear_strain + 0.25 * std::max(0.0, p.max_strain - p.preshear_strain),
                             detail::non_negative());
  p.check_interval_strain = s.number_or("check_interval_strain", 0.5, detail::positive());
  s.finish();
}

void read_shear_output(detail::ParseContext& ctx, Section& root, ShearCase& sc) {
  Section s = optional_section(ctx, root, "output");
  // Intervals in strain units keep output density the same across U.
  const double h = sc.geometry.bed_height;
  const double strain_time = h / sc.driving.top_velocity;
  auto& o = sc.output;
  o.frame_interval = strain_time * s.number_or("frame_interval_strain", 0.25, detail::positive());
  o.wall_interval = strain_time * s.number_or("wall_interval_strain", 0.025, detail::positive());
  o.contacts = s.boolean("contacts").value_or(true);
  s.finish();
}

void read_shear(detail::ParseContext& ctx, Section& root, Case& c) {
  auto& sc = c.shear;
  read_shear_geometry(ctx, root, sc.geometry);
  const double d = sc.geometry.diameter;
  read_shear_particles(ctx, root, d, sc.particles);
  read_shear_driving(ctx, root, sc.driving);
  read_shear_gravity(ctx, root, sc.gravity);
  read_shear_time(ctx, root, d, sc.time);
  read_shear_protocol(ctx, root, d, sc.protocol);
  read_shear_output(ctx, root, sc);
}

CollisionBody read_body(detail::ParseContext& ctx, Section& parent, const char* key, bool wall) {
  const toml::table* t = parent.table(key, true);
  Section s(ctx, t, parent.full(key), t != nullptr ? line_of(*t) : parent.line());
  CollisionBody b;
  b.material = s.string("material", true).value_or("");
  if (wall) {
    b.radius = s.number("radius", true, detail::positive()).value_or(1.0);
  } else {
    b.radius = s.number("radius", true, detail::positive()).value_or(0.0);
    const auto v = s.vector3("velocity", false);
    const auto speed = s.number("speed", false, detail::non_negative());
    const auto angle = s.number("angle_deg", false, detail::in_open(-90.0, 90.0));
    if (v && speed)
      ctx.add(s.line(), s.full("speed"), "give either velocity or speed (with angle_deg), not both.");
    if (v) b.velocity = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    if (speed) {
      // Incidence angle from the normal (+x, towards body b); tangential along +y.
      const double th = angle.value_or(0.0) * 3.14159265358979323846 / 180.0;
      b.velocity = Eigen::Vector3d(*speed * std::cos(th), *speed * std::sin(th), 0.0);
    }
    if (auto w = s.vector3("angular_velocity", false)) b.angular_velocity = Eigen::Vector3d((*w)[0], (*w)[1], (*w)[2]);
  }
  s.finish();
  return b;
}

void read_collision(detail::ParseContext& ctx, Section& root, Case& c) {
  const toml::table* t = root.table("collision", true);
  Section s(ctx, t, "collision", t != nullptr ? line_of(*t) : 0);
  auto& col = c.collision;
  const auto geometry = s.string("geometry", true, {"sphere_sphere", "sphere_wall"});
  col.b_is_wall = geometry.value_or("sphere_sphere") == "sphere_wall";
  col.gap = s.number_or("gap", 0.0, detail::non_negative());
  col.dt = s.number_or("dt", 0.0, detail::non_negative());
  col.dt_fraction = s.number_or("dt_fraction", 0.002, detail::in_open_closed(0.0, 1.0));
  col.duration = s.number_or("duration", 0.0, detail::non_negative());
  col.output_interval = s.number_or("output_interval", 0.0, detail::non_negative());
  col.a = read_body(ctx, s, "a", false);
  // The other geometry's table would be ignored: it is an error instead.
  const std::string other = col.b_is_wall ? "b" : "wall";
  if (!geometry) s.known(other);
  else if (s.table(other, false) != nullptr)
    ctx.add(ctx.line_of(s.full(other)), s.full(other),
            fmt::format("[{}] does not belong to a {} case, which takes body b from [{}]; remove it.",
                        s.full(other), *geometry, s.full(col.b_is_wall ? "wall" : "b")));
  if (col.b_is_wall) {
    col.b = read_body(ctx, s, "wall", true);
    col.wall_radius = col.b.radius;
  } else {
    col.b = read_body(ctx, s, "b", false);
  }
  s.finish();
}

}  // namespace

const std::vector<std::string>& early_stop_observables() {
  static const std::vector<std::string> names = {
      "segregation_velocity", "segregation_velocity_dimless", "mu_eff", "packing_fraction",
      "coordination_number", "shear_rate", "pressure", "shear_stress", "inertia_number"};
  return names;
}

Case parse_case(const std::string& text, const std::string& file_label) {
  detail::ParseContext ctx;
  ctx.file = file_label;
  toml::table root_table;
  try {
    root_table = toml::parse(text, file_label);
  } catch (const toml::parse_error& e) {
    throw CaseError({{file_label, static_cast<int>(e.source().begin.line), "",
                      fmt::format("this is not valid TOML: {}.", e.description())}});
  }
  Case c;
  c.source_text = text;
  c.source_path = file_label;
  Section root(ctx, &root_table, "", 1);
  {
    const toml::table* t = root.table("case", true);
    Section s(ctx, t, "case", t != nullptr ? line_of(*t) : 1);
    const auto name = s.string("name", true);
    const auto description = s.string("description", false);
    const auto kind = s.string("kind", true, {"shear", "collision"});
    c.kind = kind.value_or("shear") == "collision" ? CaseKind::collision : CaseKind::shear;
    s.finish();
    // The name becomes a folder and reaches engine decks; the description
    // never leaves the case text, so it stays free but must be one line.
    if (name) detail::check_name(ctx, ctx.line_of("case.name"), "case.name", *name);
    if (description) detail::check_text(ctx, ctx.line_of("case.description"), "case.description", *description);
    c.name = name.value_or("");
    c.description = description.value_or("");
  }
  read_materials(ctx, root, c);
  read_contact(ctx, root, c);
  if (c.kind == CaseKind::shear) {
    read_shear(ctx, root, c);
  } else {
    read_collision(ctx, root, c);
  }
  root.finish();
  if (ctx.issues.empty()) detail::validate_case(c, ctx);
  if (!ctx.issues.empty()) throw CaseError(std::move(ctx.issues));
  return c;
}

Case load_case(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw CaseError({{file.string(), 0, "", "the case file could not be opened (does it exist?)."}});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case(ss.str(), file.string());
}

}  // namespace dembench
