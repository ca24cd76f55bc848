#pragma once
// The common trajectory (design §6), in memory and on disk. Schema document:
// docs/trajectory_schema.md. Every engine's output is converted into this;
// the extractor reads nothing else.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dembench {

inline constexpr std::array<int, 2> kTrajectorySchemaVersion{1, 0};
inline constexpr const char* kTrajectorySchemaName = "dembench-trajectory";

using Vec3 = Eigen::Vector3d;
using Vec3List = std::vector<Vec3>;

enum class ParticleKind : std::int8_t { bed = 0, intruder = 1, wall_bottom = 2, wall_top = 3 };
const char* to_string(ParticleKind k);

// What /walls top_force and bottom_force hold (the /walls attribute
// force_sampling): one step's force at the sample time, or the mean force
// over the steps since the previous sample (the interval's impulse divided
// by its duration). Files written before the attribute existed read as
// instantaneous, which is what every engine recorded then.
enum class WallForceSampling : std::int8_t { instantaneous = 0, interval_mean = 1 };
const char* to_string(WallForceSampling s);

struct TrajectoryHeader {
  std::string engine;
  std::string engine_version;
  std::string case_name;
  std::string case_sha256;
  std::string case_text;     // stored as /case
  std::string created_utc;   // ISO 8601; filled by the writer when empty
  WallForceSampling wall_force_sampling = WallForceSampling::instantaneous;
};

struct Box {
  double lx = 0.0;
  double lz = 0.0;
  bool periodic_x = true;
  bool periodic_z = true;
  double y_min = 0.0;  // lowest extent of the bottom wall particles
  double y_max = 0.0;  // highest extent of the top wall particles (in the state)
};

// Static per-particle data, row i is particle index i everywhere in the file.
struct ParticleTable {
  std::vector<std::int64_t> id;
  std::vector<ParticleKind> kind;
  std::vector<double> radius;
  std::vector<double> density;
  std::vector<std::int32_t> material;       // index into material_names
  std::vector<std::string> material_names;  // stored as an attribute
  [[nodiscard]] std::size_t size() const { return id.size(); }
  [[nodiscard]] double mass(std::size_t i) const;
};

struct Frame {
  double time = 0.0;
  Vec3List position;
  Vec3List velocity;
  Vec3List angular_velocity;
};

// Contacts of one frame. pair holds particle indices (rows of ParticleTable),
// force_* is the force on pair[0] from pair[1].
struct ContactList {
  std::vector<std::array<std::int64_t, 2>> pair;
  std::vector<double> overlap;
  Vec3List force_normal;
  Vec3List force_tangential;
  [[nodiscard]] std::size_t size() const { return pair.size(); }
};

struct WallSample {
  double time = 0.0;
  Vec3 top_position = Vec3::Zero();
  Vec3 top_force = Vec3::Zero();     // force by the particles on the top wall
  Vec3 bottom_force = Vec3::Zero();  // force by the particles on the bottom wall
};

struct Timing {
  std::int64_t steps = 0;
  double dt = 0.0;
  double loop_seconds = 0.0;     // wall clock of the time-step loop alone
  double startup_seconds = 0.0;  // engine start-up and set-up, reported separately
  int threads = 1;
  int ranks = 1;
  // Why the run ended before its planned length (the early stop of
  // docs/design.md §7, e.g. "stopped at strain 7.25: every target met");
  // empty: it ran its plan. Stored as /timing @end_reason only when set.
  std::string end_reason{};
};

struct Trajectory {
  TrajectoryHeader header;
  Box box;
  ParticleTable particles;
  std::vector<Frame> frames;
  std::vector<ContactList> contacts;  // empty, or one per frame
  std::vector<WallSample> walls;
  Timing timing;
};

// Streaming writer: writes NAME.PID-N.partial, a file of its own
// (output_file.hpp), and renames it to NAME on close(), then writes the XDMF
// sidecar for ParaView (trajectory_xdmf.hpp). A writer destroyed without
// close() (or a killed process) leaves only that partial file.
class TrajectoryWriter {
 public:
  TrajectoryWriter(const std::filesystem::path& path, TrajectoryHeader header, const Box& box,
                   const ParticleTable& particles);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  // contacts may be null: the frame then has an empty contact range.
  void append_frame(const Frame& frame, const ContactList* contacts = nullptr);
  void append_walls(const WallSample& sample);
  void set_timing(const Timing& timing);
  void close();
  [[nodiscard]] const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a whole in-memory trajectory (atomically, as above).
void write_trajectory(const std::filesystem::path& path, const Trajectory& t);

// Reader: validates schema, version, presence and shapes of every dataset,
// and throws SchemaError naming the file and dataset on any problem.
class TrajectoryReader {
 public:
  explicit TrajectoryReader(const std::filesystem::path& path);
  ~TrajectoryReader();
  TrajectoryReader(const TrajectoryReader&) = delete;
  TrajectoryReader& operator=(const TrajectoryReader&) = delete;

  [[nodiscard]] const TrajectoryHeader& header() const;
  [[nodiscard]] const Box& box() const;
  [[nodiscard]] const ParticleTable& particles() const;
  [[nodiscard]] std::size_t frame_count() const;
  [[nodiscard]] std::vector<double> frame_times() const;
  [[nodiscard]] Frame frame(std::size_t i) const;
  [[nodiscard]] ContactList contacts(std::size_t i) const;
  // Frames (or their contacts) [first, first + count), one hyperslab read per
  // dataset: a reader that streams holds only `count` frames at a time.
  [[nodiscard]] std::vector<Frame> frames(std::size_t first, std::size_t count) const;
  [[nodiscard]] std::vector<ContactList> contacts(std::size_t first, std::size_t count) const;
  // Contacts stored for frame i, from /contacts/offset (read when opened).
  [[nodiscard]] std::size_t contact_count(std::size_t i) const;
  [[nodiscard]] std::vector<WallSample> walls() const;
  [[nodiscard]] Timing timing() const;
  [[nodiscard]] Trajectory read_all() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

Trajectory read_trajectory(const std::filesystem::path& path);

// The shared initial state is a one-frame trajectory (with contacts, so that
// engines may inspect it, though history starts at zero everywhere).
using State = Trajectory;
State read_state(const std::filesystem::path& path);  // checks frame_count() == 1

}  // namespace dembench
