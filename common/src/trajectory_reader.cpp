// Reader of the common trajectory. Everything is validated when the file is
// opened (schema, version, every dataset's presence and shape), so the
// extractor can trust what it gets and a bad file fails with one clear message.
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/series_checks.hpp"
#include "dembench/trajectory.hpp"
#include "hdf5_util.hpp"
#include "trajectory_reader_impl.hpp"

namespace dembench {


namespace {

void expect_shape(const h5::Where& w, const char* path, const std::vector<hsize_t>& dims,
                  const std::vector<long long>& expected) {
  // expected: -1 means "any length" for that dimension
  bool ok = dims.size() == expected.size();
  for (std::size_t i = 0; ok && i < dims.size(); ++i)
    ok = expected[i] < 0 || dims[i] == static_cast<hsize_t>(expected[i]);
  if (!ok) {
    std::string got, want;
    for (auto d : dims) got += fmt::format("{}{}", got.empty() ? "" : "x", d);
    for (auto d : expected) want += fmt::format("{}{}", want.empty() ? "" : "x", d < 0 ? std::string("*") : std::to_string(d));
    w.fail(fmt::format("dataset '{}'", path), fmt::format("has shape {} where {} is required", got.empty() ? "scalar" : got, want));
  }
}

// Absent in files older than the attribute: those recorded one step's force.
WallForceSampling read_force_sampling(hid_t walls, const h5::Where& w) {
  if (H5Aexists(walls, "force_sampling") <= 0) return WallForceSampling::instantaneous;
  const auto v = h5::read_attr_string(walls, "force_sampling", w, "group '/walls'");
  for (const auto s : {WallForceSampling::instantaneous, WallForceSampling::interval_mean})
    if (v == to_string(s)) return s;
  w.fail("group '/walls'",
         fmt::format("has force_sampling '{}', not 'instantaneous' or 'interval_mean'", v));
}

// Distinguishes a missing file, the remains of an unfinished run and a non-HDF5 file.
void require_hdf5_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    const auto partials = partial_files_of(path);
    if (!partials.empty())
      throw SchemaError(fmt::format("{}: no such file; only {} exists, the remains of a run that "
                                    "did not finish.",
                                    path.string(), partials.front().string()));
    throw SchemaError(fmt::format("{}: no such file.", path.string()));
  }
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw SchemaError(fmt::format("{}: not a readable HDF5 file (truncated, or not HDF5 at all).",
                                  path.string()));
}

void check_schema_version(hid_t root, const std::filesystem::path& path, const h5::Where& w) {
  const std::string root_name = "the root group";
  const auto schema = h5::read_attr_string(root, "schema", w, root_name);
  if (schema != kTrajectorySchemaName)
    throw SchemaError(fmt::format("{}: schema is '{}', not '{}'.", path.string(), schema,
                                  kTrajectorySchemaName));
  const auto version = h5::read_attr_ints(root, "schema_version", w, root_name);
  if (version.size() != 2 || version[0] != kTrajectorySchemaVersion[0] ||
      version[1] > kTrajectorySchemaVersion[1])
    throw SchemaError(fmt::format(
        "{}: schema_version {} is not one this reader knows (it reads {}.0 to {}.{}).",
        path.string(),
        version.size() == 2 ? fmt::format("{}.{}", version[0], version[1]) : std::string("(malformed)"),
        kTrajectorySchemaVersion[0], kTrajectorySchemaVersion[0], kTrajectorySchemaVersion[1]));
}

std::string read_case_text(hid_t root, const h5::Where& w) {
  if (!h5::exists(root, "case")) w.fail("dataset '/case'", "is missing");
  h5::Handle ds(H5Dopen2(root, "case", H5P_DEFAULT), H5Dclose);
  h5::Handle type(H5Dget_type(ds.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) w.fail("dataset '/case'", "is not a string");
  std::string text(H5Tget_size(type.get()), '\0');
  if (H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
    w.fail("dataset '/case'", "could not be read");
  text.resize(std::char_traits<char>::length(text.c_str()));
  return text;
}

void read_header(hid_t root, const h5::Where& w, TrajectoryHeader& header) {
  const std::string root_name = "the root group";
  header.engine = h5::read_attr_string(root, "engine", w, root_name);
  header.engine_version = h5::read_attr_string(root, "engine_version", w, root_name);
  header.case_name = h5::read_attr_string(root, "case_name", w, root_name);
  header.case_sha256 = h5::read_attr_string(root, "case_sha256", w, root_name);
  header.created_utc = h5::read_attr_string(root, "created_utc", w, root_name);
  const auto units = h5::read_attr_string(root, "units", w, root_name);
  if (units != "SI") w.fail(root_name, fmt::format("declares units '{}', not 'SI'", units));
  header.case_text = read_case_text(root, w);
  // Runs are matched across engines by this digest: it must be the case's
  // own (hashed as the writers' Case::sha256 does). An empty one claims nothing.
  Case hashed;
  hashed.source_text = header.case_text;
  const std::string digest = hashed.sha256();
  if (!header.case_sha256.empty() && header.case_sha256 != digest)
    w.fail("dataset '/case'", fmt::format("has SHA-256 {}, but the root attribute case_sha256 "
                                          "claims {}", digest, header.case_sha256));
}

// Sizes that are not positive (NaN and infinity included).
void require_positive(const h5::Where& w, const char* dataset, const std::vector<double>& v) {
  if (const auto i = first_not_positive(v))
    w.fail(fmt::format("dataset '{}'", dataset),
           fmt::format("holds {} at row {}, not a finite positive number", v[*i], *i));
}

// Frames are snapshots in time order; strictly, so that no two share a time.
// Wall samples may repeat a time, but never go back.
void require_increasing(const h5::Where& w, const char* dataset, const std::vector<double>& t,
                        bool strictly) {
  const auto k = first_out_of_order(t, strictly);
  if (!k) return;
  if (!std::isfinite(t[*k]))
    w.fail(fmt::format("dataset '{}'", dataset), fmt::format("holds {} at row {}, not a finite number", t[*k], *k));
  w.fail(fmt::format("dataset '{}'", dataset),
         fmt::format("goes from {} at row {} to {} at row {}: times must {}", t[*k - 1], *k - 1, t[*k], *k,
                     strictly ? "increase" : "not decrease"));
}

void read_box(hid_t root, const h5::Where& w, Box& box) {
  auto g = h5::open_group(root, "box", w);
  box.lx = h5::read_attr_double(g.get(), "Lx", w, "group '/box'");
  box.lz = h5::read_attr_double(g.get(), "Lz", w, "group '/box'");
  const auto periodic = h5::read_attr_ints(g.get(), "periodic", w, "group '/box'");
  if (periodic.size() != 3) w.fail("group '/box'", "has a 'periodic' attribute that is not 3 flags");
  box.periodic_x = periodic[0] != 0;
  box.periodic_z = periodic[2] != 0;
  box.y_min = h5::read_attr_double(g.get(), "y_min", w, "group '/box'");
  box.y_max = h5::read_attr_double(g.get(), "y_max", w, "group '/box'");
  // Lx = Lz = 0 is a collision case's state: no periodic box.
  if (!(box.lx >= 0.0 && box.lz >= 0.0 && std::isfinite(box.lx) && std::isfinite(box.lz) &&
        std::isfinite(box.y_min) && std::isfinite(box.y_max)))
    w.fail("group '/box'", fmt::format("has Lx = {}, Lz = {}, y_min = {}, y_max = {}: each must be "
                                       "finite, Lx and Lz not negative",
                                       box.lx, box.lz, box.y_min, box.y_max));
}

void read_particles(hid_t root, const h5::Where& w, ParticleTable& p) {
  auto g = h5::open_group(root, "particles", w);
  const auto dims = h5::dims_of(root, "particles/id", w);
  expect_shape(w, "/particles/id", dims, {-1});
  const auto n = static_cast<long long>(dims[0]);
  for (const char* name : {"particles/kind", "particles/radius", "particles/density", "particles/material"})
    expect_shape(w, name, h5::dims_of(root, name, w), {n});
  const auto un = static_cast<std::size_t>(n);
  p.id.resize(un);
  p.radius.resize(un);
  p.density.resize(un);
  p.material.resize(un);
  std::vector<signed char> kind(un);
  h5::read_rows(root, "particles/id", H5T_NATIVE_INT64, p.id.data(), 0, un, w);
  h5::read_rows(root, "particles/kind", H5T_NATIVE_SCHAR, kind.data(), 0, un, w);
  h5::read_rows(root, "particles/radius", H5T_NATIVE_DOUBLE, p.radius.data(), 0, un, w);
  h5::read_rows(root, "particles/density", H5T_NATIVE_DOUBLE, p.density.data(), 0, un, w);
  h5::read_rows(root, "particles/material", H5T_NATIVE_INT32, p.material.data(), 0, un, w);
  p.kind.resize(un);
  for (std::size_t i = 0; i < un; ++i) {
    if (kind[i] < 0 || kind[i] > 3)
      w.fail("dataset '/particles/kind'", fmt::format("holds {} at row {}, not a known kind (0-3)", int{kind[i]}, i));
    p.kind[i] = static_cast<ParticleKind>(kind[i]);
  }
  require_positive(w, "/particles/radius", p.radius);
  require_positive(w, "/particles/density", p.density);
  p.material_names = h5::read_attr_strings(g.get(), "material_names", w, "group '/particles'");
  for (std::size_t i = 0; i < un; ++i)
    if (p.material[i] < 0 || static_cast<std::size_t>(p.material[i]) >= p.material_names.size())
      w.fail("dataset '/particles/material'", fmt::format("holds index {} at row {}, beyond the {} material names", p.material[i], i, p.material_names.size()));
}

// Checks every per-frame dataset against the n particles; returns the frame count.
std::size_t check_frames(hid_t root, const h5::Where& w, long long n) {
  h5::open_group(root, "frames", w);
  const auto tdims = h5::dims_of(root, "frames/time", w);
  expect_shape(w, "/frames/time", tdims, {-1});
  const auto f = static_cast<long long>(tdims[0]);
  for (const char* name : {"frames/position", "frames/velocity", "frames/angular_velocity"})
    expect_shape(w, name, h5::dims_of(root, name, w), {f, n, 3});
  std::vector<double> time(static_cast<std::size_t>(f));
  h5::read_rows(root, "frames/time", H5T_NATIVE_DOUBLE, time.data(), 0, time.size(), w);
  require_increasing(w, "/frames/time", time, true);
  return static_cast<std::size_t>(f);
}

// Checks the contact datasets' shapes; returns the per-frame offsets, verified monotone.
std::vector<long long> read_contact_offsets(hid_t root, const h5::Where& w, std::size_t frames) {
  h5::open_group(root, "contacts", w);
  expect_shape(w, "/contacts/offset", h5::dims_of(root, "contacts/offset", w),
               {static_cast<long long>(frames) + 1});
  const auto cdims = h5::dims_of(root, "contacts/pair", w);
  expect_shape(w, "/contacts/pair", cdims, {-1, 2});
  const auto c = static_cast<long long>(cdims[0]);
  expect_shape(w, "/contacts/overlap", h5::dims_of(root, "contacts/overlap", w), {c});
  expect_shape(w, "/contacts/force_normal", h5::dims_of(root, "contacts/force_normal", w), {c, 3});
  expect_shape(w, "/contacts/force_tangential", h5::dims_of(root, "contacts/force_tangential", w), {c, 3});
  std::vector<long long> offsets(frames + 1);
  h5::read_rows(root, "contacts/offset", H5T_NATIVE_LLONG, offsets.data(), 0, frames + 1, w);
  if (offsets.front() != 0 || offsets.back() != c)
    w.fail("dataset '/contacts/offset'", fmt::format("runs from {} to {}, not from 0 to the {} contacts stored", offsets.front(), offsets.back(), c));
  for (std::size_t i = 1; i < offsets.size(); ++i)
    if (offsets[i] < offsets[i - 1])
      w.fail("dataset '/contacts/offset'", fmt::format("decreases at frame {}", i - 1));
  return offsets;
}

// Reads the force sampling into the header and checks the wall series; returns their length.
std::size_t check_walls(hid_t root, const h5::Where& w, TrajectoryHeader& header) {
  const auto g = h5::open_group(root, "walls", w);
  header.wall_force_sampling = read_force_sampling(g.get(), w);
  const auto tdims = h5::dims_of(root, "walls/time", w);
  expect_shape(w, "/walls/time", tdims, {-1});
  const auto t = static_cast<long long>(tdims[0]);
  for (const char* name : {"walls/top_position", "walls/top_force", "walls/bottom_force"})
    expect_shape(w, name, h5::dims_of(root, name, w), {t, 3});
  std::vector<double> time(static_cast<std::size_t>(t));
  h5::read_rows(root, "walls/time", H5T_NATIVE_DOUBLE, time.data(), 0, time.size(), w);
  require_increasing(w, "/walls/time", time, false);
  return static_cast<std::size_t>(t);
}

}  // namespace

TrajectoryReader::TrajectoryReader(const std::filesystem::path& path)
    : impl_(std::make_unique<Impl>()) {
  h5::silence_errors();
  auto& m = *impl_;
  m.path = path;
  m.where.file = path.string();
  const auto& w = m.where;
  require_hdf5_file(path);
  m.file = h5::Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!m.file.valid())
    throw SchemaError(fmt::format("{}: the HDF5 file could not be opened (truncated?).", path.string()));
  const hid_t root = m.file.get();
  check_schema_version(root, path, w);
  read_header(root, w, m.header);
  read_box(root, w, m.box);
  read_particles(root, w, m.particles);
  m.frames = check_frames(root, w, static_cast<long long>(m.particles.size()));
  m.offsets = read_contact_offsets(root, w, m.frames);
  m.wall_samples = check_walls(root, w, m.header);
  h5::open_group(root, "timing", w);
}

TrajectoryReader::~TrajectoryReader() = default;

const TrajectoryHeader& TrajectoryReader::header() const { return impl_->header; }
const Box& TrajectoryReader::box() const { return impl_->box; }
const ParticleTable& TrajectoryReader::particles() const { return impl_->particles; }
std::size_t TrajectoryReader::frame_count() const { return impl_->frames; }

std::vector<double> TrajectoryReader::frame_times() const {
  std::vector<double> t(impl_->frames);
  h5::read_rows(impl_->file.get(), "frames/time", H5T_NATIVE_DOUBLE, t.data(), 0, t.size(),
                impl_->where);
  return t;
}

Timing TrajectoryReader::timing() const {
  const auto& m = *impl_;
  auto g = h5::open_group(m.file.get(), "timing", m.where);
  const std::string obj = "group '/timing'";
  Timing t;
  t.steps = h5::read_attr_int64(g.get(), "steps", m.where, obj);
  t.dt = h5::read_attr_double(g.get(), "dt", m.where, obj);
  t.loop_seconds = h5::read_attr_double(g.get(), "loop_seconds", m.where, obj);
  t.startup_seconds = h5::read_attr_double(g.get(), "startup_seconds", m.where, obj);
  t.threads = static_cast<int>(h5::read_attr_int64(g.get(), "threads", m.where, obj));
  t.ranks = static_cast<int>(h5::read_attr_int64(g.get(), "ranks", m.where, obj));
  if (H5Aexists(g.get(), "end_reason") > 0) t.end_reason = h5::read_attr_string(g.get(), "end_reason", m.where, obj);
  return t;
}

Trajectory TrajectoryReader::read_all() const {
  Trajectory t;
  t.header = header();
  t.box = box();
  t.particles = particles();
  t.frames.reserve(frame_count());
  t.contacts.reserve(frame_count());
  for (std::size_t i = 0; i < frame_count(); ++i) {
    t.frames.push_back(frame(i));
    t.contacts.push_back(contacts(i));
  }
  t.walls = walls();
  t.timing = timing();
  return t;
}

Trajectory read_trajectory(const std::filesystem::path& path) {
  return TrajectoryReader(path).read_all();
}

State read_state(const std::filesystem::path& path) {
  TrajectoryReader r(path);
  if (r.frame_count() != 1)
    throw SchemaError(fmt::format("{}: a shared initial state has exactly one frame; this file has {}.",
                                  path.string(), r.frame_count()));
  return r.read_all();
}

}  // namespace dembench
