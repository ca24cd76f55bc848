// Checks that need more than one key: referenced materials, geometry that
// can hold the case, a time step inside the stability bound, output
// intervals that fit the run; and the rule for names and free text.
#include "case_validate.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dembench/error.hpp"

namespace dembench {

namespace {

bool is_name_char(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '.' ||
         ch == '_' || ch == '-';
}

bool is_control(char ch) {
  const auto u = static_cast<unsigned char>(ch);
  return u < 0x20 || u == 0x7f;
}

std::string char_words(char ch) {
  if (ch == '\n') return "a newline";
  if (ch == '\f') return "a form feed";
  if (ch == ' ') return "a space";
  const auto u = static_cast<unsigned char>(ch);
  if (is_control(ch) || u >= 0x80) return fmt::format("the byte \\x{:02x}", u);
  return fmt::format("'{}'", ch);
}

}  // namespace

std::string printable(const std::string& value) {
  std::string out;
  for (char ch : value) {
    const auto u = static_cast<unsigned char>(ch);
    if (is_control(ch) || u >= 0x80) out += fmt::format("\\x{:02x}", u);
    else out += ch;
  }
  return out;
}

std::string name_problem(const std::string& value) {
  if (value.empty()) return "must not be empty.";
  if (value.size() > kMaxNameLength)
    return fmt::format("is {} characters long; a name may have at most {}.", value.size(), kMaxNameLength);
  for (char ch : value)
    if (!is_name_char(ch))
      return fmt::format("'{}' contains {}; a name may hold only letters, digits, '.', '_' and '-', because it "
                         "becomes a folder name and reaches engine decks and scripts.",
                         printable(value), char_words(ch));
  if (value.front() == '.' || value.front() == '-')
    return fmt::format("'{}' starts with '{}'; a name must start with a letter, a digit or '_'.", value,
                       value.front());
  return {};
}

void require_safe_name(const std::string& what, const std::string& value) {
  const std::string problem = name_problem(value);
  if (!problem.empty())
    throw EngineError(fmt::format("{} is not written into an engine input: the name {}", what, problem));
}

}  // namespace dembench

namespace dembench::detail {

void check_name(ParseContext& ctx, int line, const std::string& key, const std::string& value) {
  const std::string problem = name_problem(value);
  if (!problem.empty()) ctx.add(line, key, problem);
}

void check_text(ParseContext& ctx, int line, const std::string& key, const std::string& value) {
  for (char ch : value)
    if (is_control(ch)) {
      ctx.add(line, key, fmt::format("contains {}; free text must be one line without control characters.",
                                     char_words(ch)));
      return;
    }
  if (value.size() > kMaxTextLength)
    ctx.add(line, key, fmt::format("is {} bytes long; at most {} are allowed.", value.size(), kMaxTextLength));
}

namespace {

void check_material(const Case& c, ParseContext& ctx, const std::string& key, const std::string& name) {
  if (c.materials.count(name) != 0) return;
  std::set<std::string> names;
  for (const auto& [n, m] : c.materials) names.insert(n);
  const auto s = closest(name, names);
  ctx.add(ctx.line_of(key), key,
          s.empty() ? fmt::format("names material '{}', which no [materials.*] table defines.", name)
                    : fmt::format("names material '{}', which no [materials.*] table defines; did you mean '{}'?", name, s));
}

// Valid inputs can still derive an absurd run (E = 1e-300, dt = 1e-300): it
// is refused here, naming the key that sets dt, rather than overflowing a
// step counter later. 1e12 steps is more than a day even for one particle.
constexpr double kMaxSteps = 1e12;

void check_run_length(ParseContext& ctx, const std::string& dt_key, double dt, double duration) {
  const int line = ctx.line_of(dt_key);
  if (!(std::isfinite(dt) && dt > 0.0)) {
    ctx.add(line, dt_key,
            fmt::format("the time step derived from the case is {} s; it must be positive and finite (check the "
                        "moduli, densities, radii and dt).", dt));
    return;
  }
  const double steps = duration / dt;
  if (!(steps <= kMaxSteps))
    ctx.add(line, dt_key,
            fmt::format("the run would take {:.3g} steps of {:.3g} s, more than the {:.0e} the suite accepts.", steps,
                        dt, kMaxSteps));
}

// An output interval (s) becomes a step count with llround; one past
// kMaxSteps (INT64_MAX overflows llround) is refused, naming its key.
void check_interval(ParseContext& ctx, const std::string& key, double interval, double dt) {
  if (!(interval > 0.0 && std::isfinite(dt) && dt > 0.0)) return;
  const double steps = interval / dt;
  if (!(steps <= kMaxSteps))
    ctx.add(ctx.line_of(key), key,
            fmt::format("the interval is {:.3g} s, {:.3g} steps of {:.3g} s, more than the {:.0e} the suite "
                        "accepts.", interval, steps, dt, kMaxSteps));
}

// The early stop's strains (docs/design.md §7) mean nothing without a
// target, and must lie in the production.
void validate_early_stop(const Protocol& p, ParseContext& ctx) {
  for (const char* key : {"protocol.min_strain", "protocol.check_interval_strain"}) {
    const int line = ctx.line_of(key);
    if (line != 0 && p.target_uncertainty.empty())
      ctx.add(line, key, "has no effect without protocol.target_uncertainty; set the targets or remove it.");
  }
  if (p.target_uncertainty.empty()) return;
  if (p.min_strain < p.preshear_strain || p.min_strain > p.max_strain)
    ctx.add(ctx.line_of("protocol.min_strain"), "protocol.min_strain",
            fmt::format("the early stop's minimum strain ({}) must lie between the pre-shear strain ({}) and "
                        "max_strain ({}).", p.min_strain, p.preshear_strain, p.max_strain));
}

void validate_shear(const Case& c, ParseContext& ctx) {
  const auto& sc = c.shear;
  check_material(c, ctx, "particles.bed", sc.particles.bed_material);
  check_material(c, ctx, "particles.intruder", sc.particles.intruder_material);
  check_material(c, ctx, "particles.wall", sc.particles.wall_material);
  if (!ctx.issues.empty()) return;
  const double d = sc.geometry.diameter;
  if (sc.geometry.box_x < 3.0 * d)
    ctx.add(ctx.line_of("geometry.box_x_d"), "geometry.box_x_d",
            fmt::format("the box is {:.3g} d long in x; at least 3 d are needed for periodic contacts to make sense.", sc.geometry.box_x / d));
  if (sc.geometry.box_z < 3.0 * d)
    ctx.add(ctx.line_of("geometry.box_z_d"), "geometry.box_z_d",
            fmt::format("the box is {:.3g} d wide in z; at least 3 d are needed for periodic contacts to make sense.", sc.geometry.box_z / d));
  // The intruders sit in the upper fraction of the bed, below the clearance:
  // that band must be at least one diameter deep and hold them all.
  const auto& p = sc.particles;
  const double band = p.intruder_region_fraction * sc.geometry.bed_height - p.intruder_top_clearance;
  const double band_capacity = band > 0 ? 0.5 * band * sc.geometry.box_x * sc.geometry.box_z / (d * d * d) : 0.0;
  if (p.intruder_count > 0 && (band < d || band_capacity < p.intruder_count))
    ctx.add(ctx.line_of("geometry.bed_height_d"), "geometry.bed_height_d",
            fmt::format("the bed is too shallow for {} intruders: the upper {:.3g} of a {:.3g} d bed, less the {:.3g} d "
                        "top clearance, leaves {:.3g} d for them (at least 1 d, with room for all of them, is needed).",
                        p.intruder_count, p.intruder_region_fraction, sc.geometry.bed_height / d,
                        p.intruder_top_clearance / d, band / d));
  if (sc.geometry.bed_height < 3.0 * d)
    ctx.add(ctx.line_of("geometry.bed_height_d"), "geometry.bed_height_d",
            "the bed must be at least 3 d deep to have a central region.");
  if (sc.geometry.fin_spacing > 0 && sc.geometry.fin_spacing > sc.geometry.box_x)
    ctx.add(ctx.line_of("geometry.fin_spacing_d"), "geometry.fin_spacing_d",
            "the fin spacing is longer than the box, so there would be no fin; use 0 to disable fins.");
  if (!ctx.issues.empty()) return;
  const auto dq = derive(c);
  if (sc.time.dt > 0 && sc.time.dt > dq.dt_stability_bound)
    ctx.add(ctx.line_of("time.dt"), "time.dt",
            fmt::format("dt = {:.4g} s is above the stability bound 0.2 x Rayleigh time = {:.4g} s.",
                        sc.time.dt, dq.dt_stability_bound));
  check_run_length(ctx, sc.time.dt > 0 ? "time.dt" : "time.dt_fraction", dq.dt,
                   sc.protocol.compaction_max_time + dq.preshear_time + dq.production_time_max);
  check_interval(ctx, "output.frame_interval_strain", sc.output.frame_interval, dq.dt);
  check_interval(ctx, "output.wall_interval_strain", sc.output.wall_interval, dq.dt);
  if (sc.protocol.preshear_strain >= sc.protocol.max_strain)
    ctx.add(ctx.line_of("protocol.preshear_strain"), "protocol.preshear_strain",
            "the pre-shear strain must be smaller than max_strain, or there is no production window.");
  if (sc.protocol.max_preshear_strain < sc.protocol.preshear_strain)
    ctx.add(ctx.line_of("protocol.max_preshear_strain"), "protocol.max_preshear_strain",
            fmt::format("the most the pre-shear may be extended to ({}) is below the pre-shear "
                        "itself ({}).", sc.protocol.max_preshear_strain, sc.protocol.preshear_strain));
  validate_early_stop(sc.protocol, ctx);
}

void validate_collision(const Case& c, ParseContext& ctx) {
  const auto& col = c.collision;
  check_material(c, ctx, "collision.a.material", col.a.material);
  check_material(c, ctx, col.b_is_wall ? "collision.wall.material" : "collision.b.material", col.b.material);
  if (!ctx.issues.empty()) return;
  const Eigen::Vector3d rel = col.a.velocity - (col.b_is_wall ? Eigen::Vector3d::Zero() : col.b.velocity);
  if (rel.x() <= 0.0)
    ctx.add(ctx.line_of("collision.a.velocity") != 0 ? ctx.line_of("collision.a.velocity") : ctx.line_of("collision.a.speed"),
            "collision.a.velocity",
            "body a must approach body b (a positive relative velocity along +x), or they never collide.");
  if (!ctx.issues.empty()) return;
  const auto dq = derive(c);
  if (col.dt > 0 && col.dt > dq.dt_stability_bound)
    ctx.add(ctx.line_of("collision.dt"), "collision.dt",
            fmt::format("dt = {:.4g} s is above the stability bound 0.2 x Rayleigh time = {:.4g} s.",
                        col.dt, dq.dt_stability_bound));
  check_run_length(ctx, col.dt > 0 ? "collision.dt" : "collision.dt_fraction", dq.dt, dq.collision_duration);
  if (col.output_interval > dq.collision_duration)
    ctx.add(ctx.line_of("collision.output_interval"), "collision.output_interval",
            fmt::format("output_interval = {:.4g} s is longer than the run ({:.4g} s), so no frame after the "
                        "first would be written.", col.output_interval, dq.collision_duration));
  else
    check_interval(ctx, "collision.output_interval", col.output_interval, dq.dt);
}

}  // namespace

void validate_case(const Case& c, ParseContext& ctx) {
  if (c.kind == CaseKind::shear) validate_shear(c, ctx);
  else validate_collision(c, ctx);
}

}  // namespace dembench::detail
