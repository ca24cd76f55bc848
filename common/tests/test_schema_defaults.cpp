// cases/SCHEMA.md states the default of every optional case key. The parser
// (common/src/case_parse.cpp) is where each default is set; this test reads
// the document and checks every stated default against what the parser gives
// a case that sets only the required keys, so the two cannot drift apart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dembench/case.hpp"

namespace dembench {
namespace {

std::string schema_text() {
  std::ifstream in(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases" / "SCHEMA.md");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Only the required keys; the glass is every case's first material.
const std::string kGlass = R"(
[materials.glass]
density = 2500.0
youngs_modulus = 6e10
poisson_ratio = 0.2
friction = 0.5
)";

const std::string kMinimalShear = R"(
[case]
name = "defaults"
kind = "shear"
)" + kGlass + R"(
[materials.steel]
density = 7800.0
youngs_modulus = 2e11
poisson_ratio = 0.3
friction = 0.5
[particles]
bed = "glass"
intruder = "steel"
[driving]
top_velocity = 1.0
pressure = 78.0
)";

const std::string kMinimalCollision = R"(
[case]
name = "defaults"
kind = "collision"
)" + kGlass + R"(
[collision]
geometry = "sphere_sphere"
[collision.a]
material = "glass"
radius = 0.01
velocity = [1.0, 0.0, 0.0]
[collision.b]
material = "glass"
radius = 0.01
)";

// The first number in SCHEMA.md's "`key` (...)" after `section` (or in the
// table row "| `key` | default |"): the default the document states.
std::optional<double> documented(const std::string& doc, const std::string& section, const std::string& key) {
  const auto at = doc.find(section);
  if (at == std::string::npos) return std::nullopt;
  const std::string rest = doc.substr(at);
  std::smatch m;
  const std::regex prose("`" + key + "`\\s+\\(([^)]*)\\)");
  const std::regex row("\\| `" + key + "` \\| ([^|]*)\\|");
  std::string inside;
  if (std::regex_search(rest, m, prose)) inside = m[1].str();
  else if (std::regex_search(rest, m, row)) inside = m[1].str();
  else return std::nullopt;
  const std::regex number("[-+]?[0-9]+(\\.[0-9]+)?(e[-+]?[0-9]+)?");
  if (!std::regex_search(inside, m, number)) return std::nullopt;
  double v = std::stod(m[0].str());
  if (inside.find(m[0].str() + "/") != std::string::npos) {  // a fraction such as 1/3
    std::smatch d;
    const std::string after = inside.substr(inside.find(m[0].str() + "/") + m[0].str().size() + 1);
    if (std::regex_search(after, d, number)) v /= std::stod(d[0].str());
  }
  return v;
}

struct Default {
  const char* section;  // where in SCHEMA.md the key is described
  const char* key;
  std::function<double(const Case&)> parsed;  // in the file's units
};

void expect_documented(const std::vector<Default>& defaults, const Case& c) {
  const std::string doc = schema_text();
  const double d = c.kind == CaseKind::shear ? c.shear.geometry.diameter : 1.0;
  for (const auto& x : defaults) {
    const auto stated = documented(doc, x.section, x.key);
    ASSERT_TRUE(stated.has_value()) << "cases/SCHEMA.md states no default for " << x.section << " " << x.key;
    const double parsed = x.parsed(c);
    EXPECT_NEAR(parsed, *stated, 1e-12 * std::max(1.0, std::abs(*stated)) + 1e-15)
        << x.section << " " << x.key << ": SCHEMA.md says " << *stated << ", the parser gives " << parsed
        << " (d = " << d << ")";
  }
}

TEST(SchemaDefaults, EveryDocumentedShearDefaultIsTheParsers) {
  const Case c = parse_case(kMinimalShear, "minimal_shear.toml");
  const auto& s = c.shear;
  const double d = s.geometry.diameter;
  expect_documented(
      {
          {"## `[contact]`", "restitution", [](const Case& k) { return k.contact.restitution; }},
          {"## `[contact]`", "stiffness_scale", [](const Case& k) { return k.contact.stiffness_scale; }},
          {"`[geometry]`", "diameter", [](const Case& k) { return k.shear.geometry.diameter; }},
          {"`[geometry]`", "radius_spread", [](const Case& k) { return k.shear.geometry.radius_spread; }},
          {"`[geometry]`", "box_x_d", [d](const Case& k) { return k.shear.geometry.box_x / d; }},
          {"`[geometry]`", "box_z_d", [d](const Case& k) { return k.shear.geometry.box_z / d; }},
          {"`[geometry]`", "bed_height_d", [d](const Case& k) { return k.shear.geometry.bed_height / d; }},
          {"`[geometry]`", "wall_sphere_diameter_d",
           [d](const Case& k) { return k.shear.geometry.wall_sphere_diameter / d; }},
          {"`[geometry]`", "fin_spacing_d", [d](const Case& k) { return k.shear.geometry.fin_spacing / d; }},
          {"`[particles]`", "intruder_count",
           [](const Case& k) { return static_cast<double>(k.shear.particles.intruder_count); }},
          {"`[particles]`", "intruder_top_clearance_d",
           [d](const Case& k) { return k.shear.particles.intruder_top_clearance / d; }},
          {"`[particles]`", "intruder_region_fraction",
           [](const Case& k) { return k.shear.particles.intruder_region_fraction; }},
          {"`[gravity]`", "g", [](const Case& k) { return k.shear.gravity.g; }},
          {"`[time]`", "dt_fraction", [](const Case& k) { return k.shear.time.dt_fraction; }},
          {"`[time]`", "skin_d", [d](const Case& k) { return k.shear.time.skin / d; }},
          {"`[protocol]`", "seed", [](const Case& k) { return static_cast<double>(k.shear.protocol.seed); }},
          {"`[protocol]`", "initial_packing_fraction",
           [](const Case& k) { return k.shear.protocol.initial_packing_fraction; }},
          {"`[protocol]`", "compaction_max_time", [](const Case& k) { return k.shear.protocol.compaction_max_time; }},
          {"`[protocol]`", "compaction_ke_ratio", [](const Case& k) { return k.shear.protocol.compaction_ke_ratio; }},
          {"`[protocol]`", "preshear_strain", [](const Case& k) { return k.shear.protocol.preshear_strain; }},
          {"`[protocol]`", "max_strain", [](const Case& k) { return k.shear.protocol.max_strain; }},
          {"`[protocol]`", "stop_intruder_distance_d",
           [d](const Case& k) { return k.shear.protocol.stop_intruder_distance / d; }},
          {"`[protocol]`", "check_interval_strain",
           [](const Case& k) { return k.shear.protocol.check_interval_strain; }},
          {"`[output]`", "frame_interval_strain",
           [](const Case& k) {
             const auto& g = k.shear;
             return g.output.frame_interval * g.driving.top_velocity / g.geometry.bed_height;
           }},
          {"`[output]`", "wall_interval_strain",
           [](const Case& k) {
             const auto& g = k.shear;
             return g.output.wall_interval * g.driving.top_velocity / g.geometry.bed_height;
           }},
      },
      c);
  // Stated in words rather than numbers.
  EXPECT_EQ(s.driving.boundary, Boundary::constant_pressure);
  EXPECT_EQ(s.gravity.mode, GravityMode::modified);
  EXPECT_TRUE(s.output.contacts);
  EXPECT_TRUE(std::isnan(s.protocol.max_preshear_strain));
  // The early stop: absent targets, and min_strain a quarter into the production.
  EXPECT_TRUE(s.protocol.target_uncertainty.empty());
  EXPECT_DOUBLE_EQ(s.protocol.min_strain,
                   s.protocol.preshear_strain + 0.25 * (s.protocol.max_strain - s.protocol.preshear_strain));
}

TEST(SchemaDefaults, EveryDocumentedCollisionDefaultIsTheParsers) {
  const Case c = parse_case(kMinimalCollision, "minimal_collision.toml");
  expect_documented(
      {
          {"## Collision", "gap", [](const Case& k) { return k.collision.gap; }},
          {"## Collision", "dt_fraction", [](const Case& k) { return k.collision.dt_fraction; }},
          {"## Collision", "dt", [](const Case& k) { return k.collision.dt; }},
          {"## Collision", "duration", [](const Case& k) { return k.collision.duration; }},
          {"## Collision", "output_interval", [](const Case& k) { return k.collision.output_interval; }},
      },
      c);
}

}  // namespace
}  // namespace dembench
