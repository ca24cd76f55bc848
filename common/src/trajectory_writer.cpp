// Writer of the common trajectory (docs/trajectory_schema.md). Frames are
// appended as they come so an engine never holds a whole run in memory; the
// file only gets its final name in close(), so a killed run leaves NAME.PID-N.partial;
// the XDMF sidecar (trajectory_xdmf.cpp) follows the final name.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/trajectory_xdmf.hpp"
#include "hdf5_util.hpp"

namespace dembench {

const char* to_string(WallForceSampling s) {
  switch (s) {
    case WallForceSampling::instantaneous: return "instantaneous";
    case WallForceSampling::interval_mean: return "interval_mean";
  }
  return "?";
}

namespace {
std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void check_frame_shape(const Frame& f, std::size_t n, const std::string& file) {
  if (f.position.size() != n || f.velocity.size() != n || f.angular_velocity.size() != n)
    throw SchemaError(fmt::format(
        "{}: a frame at t = {} s has {} positions, {} velocities and {} angular velocities, but "
        "the trajectory has {} particles.",
        file, f.time, f.position.size(), f.velocity.size(), f.angular_velocity.size(), n));
}

void check_particle_columns(const ParticleTable& p, const std::filesystem::path& path) {
  const auto n = p.size();
  if (p.kind.size() != n || p.radius.size() != n || p.density.size() != n ||
      p.material.size() != n)
    throw SchemaError(fmt::format("{}: the particle table's columns have different lengths.",
                                  path.string()));
}

void write_root_attrs(hid_t root, const TrajectoryHeader& header, const h5::Where& w) {
  h5::write_attr_string(root, "schema", kTrajectorySchemaName, w);
  h5::write_attr_ints(root, "schema_version",
                      {kTrajectorySchemaVersion[0], kTrajectorySchemaVersion[1]}, w);
  h5::write_attr_string(root, "engine", header.engine, w);
  h5::write_attr_string(root, "engine_version", header.engine_version, w);
  h5::write_attr_string(root, "case_name", header.case_name, w);
  h5::write_attr_string(root, "case_sha256", header.case_sha256, w);
  h5::write_attr_string(root, "units", "SI", w);
  h5::write_attr_string(root, "created_utc", header.created_utc, w);
}

// /case as a fixed-length scalar string: readable by h5dump and h5py alike.
void write_case_text(hid_t root, const std::string& case_text, const h5::Where& w) {
  h5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<std::size_t>(case_text.size(), 1));
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  h5::Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  h5::Handle ds(H5Dcreate2(root, "case", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                           H5P_DEFAULT),
                H5Dclose);
  std::string text = case_text.empty() ? std::string(1, '\0') : case_text;
  if (!ds.valid() || H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
    w.fail("dataset '/case'", "could not be written");
}

void write_box(hid_t root, const Box& box, const h5::Where& w) {
  auto g = h5::create_group(root, "box", w);
  h5::write_attr_double(g.get(), "Lx", box.lx, w);
  h5::write_attr_double(g.get(), "Lz", box.lz, w);
  h5::write_attr_ints(g.get(), "periodic", {box.periodic_x ? 1 : 0, 0, box.periodic_z ? 1 : 0}, w);
  h5::write_attr_double(g.get(), "y_min", box.y_min, w);
  h5::write_attr_double(g.get(), "y_max", box.y_max, w);
}

void write_particles(hid_t root, const ParticleTable& p, const h5::Where& w) {
  auto g = h5::create_group(root, "particles", w);
  const hsize_t n = p.size();
  std::vector<signed char> kind(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) kind[i] = static_cast<signed char>(p.kind[i]);
  h5::write_vector(g.get(), "id", H5T_NATIVE_INT64, p.id.data(), {n}, w);
  h5::write_vector(g.get(), "kind", H5T_NATIVE_SCHAR, kind.data(), {n}, w);
  h5::write_vector(g.get(), "radius", H5T_NATIVE_DOUBLE, p.radius.data(), {n}, w);
  h5::write_vector(g.get(), "density", H5T_NATIVE_DOUBLE, p.density.data(), {n}, w);
  h5::write_vector(g.get(), "material", H5T_NATIVE_INT32, p.material.data(), {n}, w);
  h5::write_attr_strings(g.get(), "material_names", p.material_names, w);
}

void create_frame_datasets(hid_t root, hsize_t n, const h5::Where& w, h5::Handle& group,
                           h5::Handle& time, h5::Handle& position, h5::Handle& velocity,
                           h5::Handle& angvel) {
  // About 256 KiB per chunk: one frame of a shear cell, thousands of frames
  // of a two-body collision (one tiny chunk per frame made those slow).
  const hsize_t frames_per_chunk = std::max<hsize_t>(1, (256 * 1024) / (24 * std::max<hsize_t>(n, 1)));
  group = h5::create_group(root, "frames", w);
  time = h5::create_extendible(group.get(), "time", H5T_IEEE_F64LE, {}, 1024, false, w);
  position = h5::create_extendible(group.get(), "position", H5T_IEEE_F64LE, {n, 3},
                                   frames_per_chunk, true, w);
  velocity = h5::create_extendible(group.get(), "velocity", H5T_IEEE_F64LE, {n, 3},
                                   frames_per_chunk, true, w);
  angvel = h5::create_extendible(group.get(), "angular_velocity", H5T_IEEE_F64LE, {n, 3},
                                 frames_per_chunk, true, w);
}

void create_contact_datasets(hid_t root, const h5::Where& w, h5::Handle& group,
                             h5::Handle& offset, h5::Handle& pair, h5::Handle& overlap,
                             h5::Handle& fnormal, h5::Handle& ftangential) {
  group = h5::create_group(root, "contacts", w);
  offset = h5::create_extendible(group.get(), "offset", H5T_STD_I64LE, {}, 256, false, w);
  const long long zero = 0;
  h5::append_rows(offset.get(), H5T_NATIVE_LLONG, &zero, 1, w, "/contacts/offset");
  pair = h5::create_extendible(group.get(), "pair", H5T_STD_I64LE, {2}, 4096, true, w);
  overlap = h5::create_extendible(group.get(), "overlap", H5T_IEEE_F64LE, {}, 4096, true, w);
  fnormal = h5::create_extendible(group.get(), "force_normal", H5T_IEEE_F64LE, {3}, 4096,
                                  true, w);
  ftangential = h5::create_extendible(group.get(), "force_tangential", H5T_IEEE_F64LE, {3},
                                      4096, true, w);
}

void create_wall_datasets(hid_t root, WallForceSampling sampling, const h5::Where& w,
                          h5::Handle& group, h5::Handle& time, h5::Handle& top,
                          h5::Handle& top_force, h5::Handle& bottom_force) {
  group = h5::create_group(root, "walls", w);
  h5::write_attr_string(group.get(), "force_sampling", to_string(sampling), w);
  time = h5::create_extendible(group.get(), "time", H5T_IEEE_F64LE, {}, 1024, false, w);
  top = h5::create_extendible(group.get(), "top_position", H5T_IEEE_F64LE, {3}, 1024, false, w);
  top_force = h5::create_extendible(group.get(), "top_force", H5T_IEEE_F64LE, {3}, 1024, false, w);
  bottom_force = h5::create_extendible(group.get(), "bottom_force", H5T_IEEE_F64LE, {3}, 1024, false, w);
}
}  // namespace

struct TrajectoryWriter::Impl {
  std::filesystem::path final_path;
  std::filesystem::path partial_path;
  h5::Where where;
  h5::Handle file;
  h5::Handle frames, contacts, walls;
  h5::Handle time, position, velocity, angvel;
  h5::Handle offset, pair, overlap, fnormal, ftangential;
  h5::Handle wtime, wtop, wtopf, wbotf;
  std::size_t n = 0;
  std::vector<double> frame_times;  // for the XDMF sidecar, written at close
  long long contact_total = 0;
  Timing timing;
  bool closed = false;
};

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, TrajectoryHeader header,
                                   const Box& box, const ParticleTable& p)
    : impl_(std::make_unique<Impl>()) {
  h5::silence_errors();
  auto& m = *impl_;
  m.final_path = path;
  m.n = p.size();
  check_particle_columns(p, path);
  check_output_path(path, {}, "the trajectory writer");
  m.partial_path = create_partial_file(path);
  m.where.file = m.partial_path.string();
  m.file = h5::Handle(H5Fcreate(m.partial_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                      H5Fclose);
  if (!m.file.valid())
    throw SchemaError(fmt::format("{}: the file could not be created.", m.partial_path.string()));
  const hid_t root = m.file.get();
  const auto& w = m.where;
  if (header.created_utc.empty()) header.created_utc = utc_now();
  write_root_attrs(root, header, w);
  write_case_text(root, header.case_text, w);
  write_box(root, box, w);
  write_particles(root, p, w);
  create_frame_datasets(root, m.n, w, m.frames, m.time, m.position, m.velocity, m.angvel);
  create_contact_datasets(root, w, m.contacts, m.offset, m.pair, m.overlap, m.fnormal,
                          m.ftangential);
  create_wall_datasets(root, header.wall_force_sampling, w, m.walls, m.wtime, m.wtop, m.wtopf,
                       m.wbotf);
}

TrajectoryWriter::~TrajectoryWriter() = default;  // without close(): only NAME.partial remains

const std::filesystem::path& TrajectoryWriter::path() const { return impl_->final_path; }

void TrajectoryWriter::append_frame(const Frame& frame, const ContactList* contacts) {
  auto& m = *impl_;
  if (m.closed) throw SchemaError(fmt::format("{}: append after close.", m.final_path.string()));
  check_frame_shape(frame, m.n, m.final_path.string());
  const auto& w = m.where;
  h5::append_rows(m.time.get(), H5T_NATIVE_DOUBLE, &frame.time, 1, w, "/frames/time");
  m.frame_times.push_back(frame.time);
  h5::append_rows(m.position.get(), H5T_NATIVE_DOUBLE, frame.position.data(), 1, w,
                  "/frames/position");
  h5::append_rows(m.velocity.get(), H5T_NATIVE_DOUBLE, frame.velocity.data(), 1, w,
                  "/frames/velocity");
  h5::append_rows(m.angvel.get(), H5T_NATIVE_DOUBLE, frame.angular_velocity.data(), 1, w,
                  "/frames/angular_velocity");
  if (contacts != nullptr) {
    const auto c = contacts->size();
    if (contacts->overlap.size() != c || contacts->force_normal.size() != c ||
        contacts->force_tangential.size() != c)
      throw SchemaError(fmt::format("{}: a contact list's columns have different lengths.",
                                    m.final_path.string()));
    for (const auto& pr : contacts->pair)
      for (auto idx : pr)
        if (idx < 0 || static_cast<std::size_t>(idx) >= m.n)
          throw SchemaError(fmt::format("{}: a contact names particle index {} of {}.",
                                        m.final_path.string(), idx, m.n));
    h5::append_rows(m.pair.get(), H5T_NATIVE_INT64, contacts->pair.data(), c, w, "/contacts/pair");
    h5::append_rows(m.overlap.get(), H5T_NATIVE_DOUBLE, contacts->overlap.data(), c, w,
                    "/contacts/overlap");
    h5::append_rows(m.fnormal.get(), H5T_NATIVE_DOUBLE, contacts->force_normal.data(), c, w,
                    "/contacts/force_normal");
    h5::append_rows(m.ftangential.get(), H5T_NATIVE_DOUBLE, contacts->force_tangential.data(), c,
                    w, "/contacts/force_tangential");
    m.contact_total += static_cast<long long>(c);
  }
  h5::append_rows(m.offset.get(), H5T_NATIVE_LLONG, &m.contact_total, 1, w, "/contacts/offset");
}

void TrajectoryWriter::append_walls(const WallSample& s) {
  auto& m = *impl_;
  const auto& w = m.where;
  h5::append_rows(m.wtime.get(), H5T_NATIVE_DOUBLE, &s.time, 1, w, "/walls/time");
  h5::append_rows(m.wtop.get(), H5T_NATIVE_DOUBLE, s.top_position.data(), 1, w,
                  "/walls/top_position");
  h5::append_rows(m.wtopf.get(), H5T_NATIVE_DOUBLE, s.top_force.data(), 1, w, "/walls/top_force");
  h5::append_rows(m.wbotf.get(), H5T_NATIVE_DOUBLE, s.bottom_force.data(), 1, w,
                  "/walls/bottom_force");
}

void TrajectoryWriter::set_timing(const Timing& t) { impl_->timing = t; }

void TrajectoryWriter::close() {
  auto& m = *impl_;
  if (m.closed) return;
  const auto& w = m.where;
  {
    auto g = h5::create_group(m.file.get(), "timing", w);
    h5::write_attr_int64(g.get(), "steps", m.timing.steps, w);
    h5::write_attr_double(g.get(), "dt", m.timing.dt, w);
    h5::write_attr_double(g.get(), "loop_seconds", m.timing.loop_seconds, w);
    h5::write_attr_double(g.get(), "startup_seconds", m.timing.startup_seconds, w);
    h5::write_attr_int64(g.get(), "threads", m.timing.threads, w);
    h5::write_attr_int64(g.get(), "ranks", m.timing.ranks, w);
    if (!m.timing.end_reason.empty()) h5::write_attr_string(g.get(), "end_reason", m.timing.end_reason, w);
  }
  for (auto* h : {&m.time, &m.position, &m.velocity, &m.angvel, &m.offset, &m.pair, &m.overlap,
                  &m.fnormal, &m.ftangential, &m.wtime, &m.wtop, &m.wtopf, &m.wbotf, &m.frames,
                  &m.contacts, &m.walls})
    h->reset();
  if (H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL) < 0)
    w.fail("the file", "could not be flushed");
  m.file.reset();
  commit_partial_file(m.partial_path, m.final_path);
  m.closed = true;
  // After the .h5 is in place, so a sidecar never points at a missing file.
  write_text_file_atomically(xdmf_sidecar_path(m.final_path),
                             trajectory_xdmf(m.final_path.filename().string(), m.n, m.frame_times));
}

void write_trajectory(const std::filesystem::path& path, const Trajectory& t) {
  TrajectoryWriter w(path, t.header, t.box, t.particles);
  if (!t.contacts.empty() && t.contacts.size() != t.frames.size())
    throw SchemaError(fmt::format("{}: {} contact lists for {} frames.", path.string(),
                                  t.contacts.size(), t.frames.size()));
  for (std::size_t f = 0; f < t.frames.size(); ++f)
    w.append_frame(t.frames[f], t.contacts.empty() ? nullptr : &t.contacts[f]);
  for (const auto& s : t.walls) w.append_walls(s);
  w.set_timing(t.timing);
  w.close();
}

}  // namespace dembench
