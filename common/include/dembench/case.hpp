#pragma once
// Engine-neutral description of a run, parsed from TOML (cases/SCHEMA.md).
// Every quantity is SI; keys ending in _d in the file are multiplied by the
// mean diameter while parsing, so nothing downstream sees diameters.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dembench {

struct Material {
  std::string name;
  double density = 0.0;          // kg/m^3
  double youngs_modulus = 0.0;   // Pa, the real (unscaled) value as in the file
  double poisson_ratio = 0.0;
  double friction = 0.0;         // Coulomb coefficient mu (same for every pair it joins)
};

enum class Boundary { constant_pressure, constant_volume };
// Production gravity (docs/design.md, "Gravity"):
//   modified        the paper's setting: each intruder feels its net weight
//                   (1 - rho_l/rho_h) m_h g, the bed nothing (agrees with Eq. 3);
//   intruder_weight each intruder feels its full weight m_h g, the bed nothing;
//   full            every free particle feels its full weight.
enum class GravityMode { modified, intruder_weight, full };
const char* to_string(GravityMode m);
// The production accelerations along -y of each kind under a mode: the one
// formula behind DerivedQuantities::bed_gravity and intruder_gravity.
double bed_gravity(GravityMode m, double g);
double intruder_gravity(GravityMode m, double g, double rho_light, double rho_heavy);

// The names a case may give as [contact] law (docs/contact_laws.md):
// "liggghts" is design §4's common law, "yade" YADE 2023.02a's Hertz-Mindlin,
// "lammps" LAMMPS 20220106's granular hertz/material + mindlin (its README).
const std::vector<std::string>& known_contact_laws();

// The contact law's parameters, and which law (design §4, docs/contact_laws.md).
struct ContactSettings {
  double restitution = 0.9;       // e, one value for every pair
  double stiffness_scale = 100.0; // every E is divided by this
  // One of known_contact_laws(); empty: every engine runs its own law (the
  // first it declares; reference_dem's is "liggghts").
  std::string law;
  // Friction of a pair: the smaller of the two materials' mu (both are 0.3 in
  // the paper, so the rule only matters for verification cases).
};

struct ShearGeometry {
  double diameter = 0.009;        // mean diameter d, m
  double radius_spread = 0.1;     // radius uniform in [(1-s) r, (1+s) r]
  double box_x = 0.0;             // Lx, m (box_x_d in the file)
  double box_z = 0.0;             // Lz, m
  double bed_height = 0.0;        // nominal bed depth between the wall layers, m
  double wall_sphere_diameter = 0.0;  // defaults to d
  double fin_spacing = 0.0;       // m; 0 disables fins
};

struct ShearParticles {
  std::string bed_material;        // key into Case::materials
  std::string intruder_material;
  std::string wall_material;
  int intruder_count = 8;
  double intruder_top_clearance = 0.0;  // m, min distance from the top wall (2 d)
  double intruder_region_fraction = 1.0 / 3.0;  // upper fraction of the bed
};

struct Driving {
  double top_velocity = 1.0;       // U, m/s, +x
  Boundary boundary = Boundary::constant_pressure;
  double pressure = 78.0;          // Pa; for constant volume: the pressure used while compacting
};

struct Gravity {
  GravityMode mode = GravityMode::modified;
  double g = 9.81;                 // m/s^2 along -y
};

struct TimeStepping {
  double dt_fraction = 0.02;       // dt = fraction * Hertz contact time at impact_speed
  double impact_speed = 0.0;       // m/s; 0 means "use the top wall speed U"
  double dt = 0.0;                 // explicit override; 0 means derived
  double skin = 0.0;               // Verlet skin, m (skin_d in the file)
};

struct Protocol {
  std::uint64_t seed = 1;
  double initial_packing_fraction = 0.3;   // loose random packing before compaction
  double compaction_max_time = 2.0;        // s, upper bound of the piston stage
  double compaction_ke_ratio = 1e-6;       // stop when total KE < ratio * P A d (cases/SCHEMA.md)
  double preshear_strain = 5.0;            // gamma = U t / h without gravity
  double max_strain = 50.0;                // production ends here at the latest
  // Automatic extension (docs/design.md §7): a campaign job still settling
  // is rerun with the pre-shear lengthened, up to this strain. NaN: no
  // extension (the pre-shear as given).
  double max_preshear_strain = std::numeric_limits<double>::quiet_NaN();
  double stop_intruder_distance = 0.0;     // m: end when an intruder is this close to the bottom wall (2 d)
  // Early stop (docs/design.md §7): observable name (one of
  // early_stop_observables()) -> relative target; the run may end once it
  // is healthy, past min_strain, and every observable's 95 % half-width
  // (1.96 standard errors) is at most target x |value|. Empty: no early stop.
  std::map<std::string, double> target_uncertainty;
  double min_strain = 0.0;                 // total strain; default: pre-shear + a quarter of the production
  double check_interval_strain = 0.5;      // strain between checks
};

// The observables a case may name in protocol.target_uncertainty: those
// the extractor measures with an error (docs/design.md, "Observables").
const std::vector<std::string>& early_stop_observables();

struct Output {
  double frame_interval = 0.0;   // s between particle frames (frame_interval_strain in file, converted)
  double wall_interval = 0.0;    // s between wall-force samples
  bool contacts = true;          // write contact lists with each frame
};

struct ShearCase {
  ShearGeometry geometry;
  ShearParticles particles;
  Driving driving;
  Gravity gravity;
  TimeStepping time;
  Protocol protocol;
  Output output;
};

// Particle-level verification (design §9): two spheres, or a sphere and a wall
// represented as a fixed sphere of very large radius.
struct CollisionBody {
  std::string material;
  double radius = 0.0;                       // m; ignored for a wall
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s
};

struct CollisionCase {
  CollisionBody a;
  CollisionBody b;              // for sphere-wall: the wall body (velocity 0)
  bool b_is_wall = false;
  double wall_radius = 0.0;     // radius of the sphere standing in for the plane (m)
  double gap = 0.0;             // initial surface separation, m
  double dt = 0.0;              // explicit; 0 means derived from dt_fraction
  double dt_fraction = 0.002;   // of the Hertz contact time (fine, for verification)
  double duration = 0.0;        // s; 0 means long enough for one contact and rebound
  double output_interval = 0.0; // s; 0 means every step
};

enum class CaseKind { shear, collision };

struct Case {
  std::string name;
  std::string description;
  CaseKind kind = CaseKind::shear;
  std::string source_text;                   // the TOML verbatim, for /case and hashing
  std::filesystem::path source_path;
  std::map<std::string, Material> materials; // by name
  ContactSettings contact;
  ShearCase shear;          // valid when kind == shear
  CollisionCase collision;  // valid when kind == collision

  // SHA-256 of source_text, hex. Case identity for resumable campaigns.
  [[nodiscard]] std::string sha256() const;
  // SHA-256 of what the run simulates: the case without its name,
  // description and [contact] law, keys in order. Runs of one condition under
  // two laws, or from two jobs of a campaign, share it (docs/contact_laws.md).
  [[nodiscard]] std::string conditions_sha256() const;
};

// Quantities computed from a case in exactly one place (case_derived.cpp) so
// every engine and report uses the same numbers.
struct DerivedQuantities {
  double mean_radius = 0.0;
  double particle_mass_bed = 0.0;       // mass of a mean-radius bed particle
  double effective_modulus_bed = 0.0;   // Y* bed-bed, scaled E
  double hertz_contact_time = 0.0;      // s, bed-bed at the impact speed
  double rayleigh_time = 0.0;           // s, smallest over materials in use
  double impact_speed = 0.0;
  double dt = 0.0;
  double dt_stability_bound = 0.0;      // 0.2 * Rayleigh time
  double wall_area = 0.0;               // Lx Lz
  double top_wall_mass = 0.0;           // P A / g
  double load = 0.0;                    // P A, N
  double rigidity_kappa = 0.0;          // (E*/P)^(2/3), scaled E*
  double gap = 0.0;                     // nominal h between wall layers
  double nominal_shear_rate = 0.0;      // U / h
  double preshear_time = 0.0;           // s
  double production_time_max = 0.0;     // s
  long long estimated_bed_particles = 0;  // at phi = 0.6
  long long wall_particles = 0;
  double skin = 0.0;
  // Production gravity as accelerations along -y (m/s^2), one per kind, so
  // that every engine applies the same force: F = m * acceleration.
  double bed_gravity = 0.0;             // g for full, else 0
  double intruder_gravity = 0.0;        // g (1 - rho_l/rho_h) for modified, else g
  double collision_duration = 0.0;      // s, collision cases: approach + 3 contact times
  double relative_speed = 0.0;          // m/s, collision cases: |v_a - v_b| along the normal
};

// Parse and validate. Throws CaseError with every problem found.
Case load_case(const std::filesystem::path& file);
Case parse_case(const std::string& text, const std::string& file_label);

DerivedQuantities derive(const Case& c);

// Human-readable table of derived quantities, as printed by check-case.
std::string describe(const Case& c, const DerivedQuantities& d);

// Mixing rules of design §4, exposed for every engine and adapter to share.
double effective_youngs(const Material& a, const Material& b, double stiffness_scale);
double effective_shear(const Material& a, const Material& b, double stiffness_scale);
double pair_friction(const Material& a, const Material& b);
// Hertz contact time 2.87 (m*^2/(R* Y*^2 v))^(1/5) (design §9).
double hertz_contact_time(double m_eff, double r_eff, double y_eff, double v);
// Rayleigh wave time pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh_time(double radius, const Material& m, double stiffness_scale);

// Names that reach file names, engine decks and scripts (case, material,
// campaign and sweep names; cases/SCHEMA.md, "Names"): 1 to kMaxNameLength
// characters of [A-Za-z0-9._-], not starting with '.' or '-'. LIGGGHTS
// splits its input on any whitespace (\f included) and treats '#', '$' and
// '&' specially, so nothing else may reach a deck.
inline constexpr std::size_t kMaxNameLength = 100;
// Empty when `value` is a safe name, else the sentence saying why it is not.
std::string name_problem(const std::string& value);
// The emitters' own guard: throws EngineError naming `what` unless `value`
// is a safe name, so no caller can put an unchecked string into a deck.
void require_safe_name(const std::string& what, const std::string& value);
// `value` with control and non-ASCII bytes written as \xNN, for messages.
std::string printable(const std::string& value);

}  // namespace dembench
