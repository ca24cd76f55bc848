// Converter from the driver's raw HDF5 file to the common trajectory.
#include "yade_output.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "dembench/error.hpp"

namespace dembench::yade {

namespace {

// HDF5's constant macros are C casts; wrapping them keeps -Wold-style-cast clean.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
std::size_t h5t_variable() { return H5T_VARIABLE; }
#pragma GCC diagnostic pop

// Minimal RAII over HDF5 ids; common's helpers are private to common/.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id(hid_t id, Closer c) : id_(id), closer_(c) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id_ >= 0) closer_(id_);
  }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

class RawFile {
 public:
  explicit RawFile(const std::filesystem::path& path)
      : path_(path.string()), file_(open(path_), H5Fclose) {
    if (!file_.ok()) throw EngineError(fmt::format("YADE's raw output {} cannot be opened as HDF5.", path_));
  }

  [[noreturn]] void fail(const std::string& object, const std::string& what) const {
    throw EngineError(fmt::format("YADE's raw output {}: {}: {}", path_, object, what));
  }

  [[nodiscard]] bool has(const char* name) const { return H5Lexists(file_.get(), name, H5P_DEFAULT) > 0; }
  [[nodiscard]] bool has_attr(const char* name) const { return H5Aexists(file_.get(), name) > 0; }

  [[nodiscard]] std::vector<hsize_t> dims(const char* name) const {
    if (!has_path(name)) fail(fmt::format("dataset '{}'", name), "it is missing");
    Id ds(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) fail(fmt::format("dataset '{}'", name), "it cannot be opened");
    Id space(H5Dget_space(ds.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
    H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
    return d;
  }

  // Rows [first, first + count) of a dataset whose rows hold `row_size` values.
  template <typename T>
  std::vector<T> rows(const char* name, hsize_t first, hsize_t count, hid_t mem_type) const {
    const auto d = dims(name);
    if (d.empty() || first + count > d[0])
      fail(fmt::format("dataset '{}'", name),
           fmt::format("rows {}..{} requested but it has {}", first, first + count, d.empty() ? 0 : d[0]));
    hsize_t row_size = 1;
    for (std::size_t k = 1; k < d.size(); ++k) row_size *= d[k];
    std::vector<T> out(static_cast<std::size_t>(count * row_size));
    if (count == 0) return out;
    Id ds(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
    Id space(H5Dget_space(ds.get()), H5Sclose);
    std::vector<hsize_t> start(d.size(), 0), cnt(d);
    start[0] = first;
    cnt[0] = count;
    H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr);
    Id mem(H5Screate_simple(static_cast<int>(cnt.size()), cnt.data(), nullptr), H5Sclose);
    if (H5Dread(ds.get(), mem_type, mem.get(), space.get(), H5P_DEFAULT, out.data()) < 0)
      fail(fmt::format("dataset '{}'", name), "it cannot be read");
    return out;
  }

  template <typename T>
  std::vector<T> all(const char* name, hid_t mem_type) const {
    const auto d = dims(name);
    return rows<T>(name, 0, d.empty() ? 0 : d[0], mem_type);
  }

  [[nodiscard]] double attr_double(const char* name) const {
    Id a(open_attr(name), H5Aclose);
    double v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail(fmt::format("attribute '{}'", name), "unreadable");
    return v;
  }
  [[nodiscard]] long long attr_int(const char* name) const {
    Id a(open_attr(name), H5Aclose);
    long long v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_LLONG, &v) < 0) fail(fmt::format("attribute '{}'", name), "unreadable");
    return v;
  }
  [[nodiscard]] std::string attr_string(const char* name) const {
    Id a(open_attr(name), H5Aclose);
    Id type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING) fail(fmt::format("attribute '{}'", name), "not a string");
    if (H5Tis_variable_str(type.get()) > 0) {
      Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(mem.get(), h5t_variable());
      H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
      char* buf = nullptr;
      if (H5Aread(a.get(), mem.get(), &buf) < 0) fail(fmt::format("attribute '{}'", name), "unreadable");
      std::string s = buf != nullptr ? buf : "";
      H5free_memory(buf);
      return s;
    }
    const std::size_t n = H5Tget_size(type.get());
    std::string s(n, '\0');
    if (H5Aread(a.get(), type.get(), s.data()) < 0) fail(fmt::format("attribute '{}'", name), "unreadable");
    return s.substr(0, s.find('\0'));
  }

 private:
  static hid_t open(const std::string& p) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  [[nodiscard]] bool has_path(const char* name) const {
    // H5Lexists needs every intermediate group to exist.
    std::string p(name);
    for (std::size_t pos = p.find('/', 1); pos != std::string::npos; pos = p.find('/', pos + 1))
      if (H5Lexists(file_.get(), p.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(file_.get(), name, H5P_DEFAULT) > 0;
  }
  hid_t open_attr(const char* name) const {
    if (H5Aexists(file_.get(), name) <= 0) fail(fmt::format("attribute '{}'", name), "it is missing");
    return H5Aopen(file_.get(), name, H5P_DEFAULT);
  }
  std::string path_;
  Id file_;
};

Vec3 at(const std::vector<double>& v, std::size_t row) {
  return {v[3 * row], v[3 * row + 1], v[3 * row + 2]};
}

void expect_shape(const RawFile& f, const char* name, const std::vector<hsize_t>& want) {
  const auto d = f.dims(name);
  if (d != want) {
    auto fmt_dims = [](const std::vector<hsize_t>& v) {
      std::string s;
      for (const auto x : v) s += (s.empty() ? "" : " x ") + std::to_string(x);
      return s;
    };
    f.fail(fmt::format("dataset '{}'", name),
           fmt::format("its shape is {} but {} was expected", fmt_dims(d), fmt_dims(want)));
  }
}

// Checks the frame and contact datasets against n particles and the frames'
// count; returns the per-frame contact offsets.
std::vector<long long> check_raw_datasets(const RawFile& f, hsize_t n, hsize_t frames) {
  for (const char* name : {"/frames/position", "/frames/velocity", "/frames/angular_velocity"})
    expect_shape(f, name, {frames, n, 3});
  auto offset = f.all<long long>("/contacts/offset", H5T_NATIVE_LLONG);
  if (offset.size() != frames + 1)
    f.fail("dataset '/contacts/offset'",
           fmt::format("it has {} entries for {} frames (F + 1 expected)", offset.size(), frames));
  const auto contacts = static_cast<hsize_t>(offset.back());
  expect_shape(f, "/contacts/id_pair", {contacts, 2});
  expect_shape(f, "/contacts/penetration_depth", {contacts});
  expect_shape(f, "/contacts/normal_force", {contacts, 3});
  expect_shape(f, "/contacts/shear_force", {contacts, 3});
  return offset;
}

TrajectoryHeader yade_header(const TrajectoryHeader& header, const RawSummary& summary,
                             const RawFile& f) {
  TrajectoryHeader h = header;
  h.engine = "yade";
  if (h.engine_version.empty()) h.engine_version = summary.yade_version;
  // The driver says how it sampled the wall forces; a raw file without the
  // attribute comes from a driver that recorded one step's force.
  if (f.has_attr("wall_force_sampling") && f.attr_string("wall_force_sampling") == "interval_mean")
    h.wall_force_sampling = WallForceSampling::interval_mean;
  return h;
}

Frame read_frame(const RawFile& f, hsize_t k, double time, hsize_t n) {
  Frame fr;
  fr.time = time;
  const auto pos = f.rows<double>("/frames/position", k, 1, H5T_NATIVE_DOUBLE);
  const auto vel = f.rows<double>("/frames/velocity", k, 1, H5T_NATIVE_DOUBLE);
  const auto ang = f.rows<double>("/frames/angular_velocity", k, 1, H5T_NATIVE_DOUBLE);
  fr.position.resize(n);
  fr.velocity.resize(n);
  fr.angular_velocity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    fr.position[i] = at(pos, i);
    fr.velocity[i] = at(vel, i);
    fr.angular_velocity[i] = at(ang, i);
  }
  return fr;
}

ContactList read_contacts(const RawFile& f, const std::vector<long long>& offset, hsize_t k,
                          hsize_t n) {
  const auto first = static_cast<hsize_t>(offset[k]);
  if (offset[k + 1] < offset[k])
    f.fail("dataset '/contacts/offset'", fmt::format("it decreases at frame {}", k));
  const auto count = static_cast<hsize_t>(offset[k + 1]) - first;
  const auto pair = f.rows<long long>("/contacts/id_pair", first, count, H5T_NATIVE_LLONG);
  const auto depth = f.rows<double>("/contacts/penetration_depth", first, count, H5T_NATIVE_DOUBLE);
  const auto fn = f.rows<double>("/contacts/normal_force", first, count, H5T_NATIVE_DOUBLE);
  const auto fs = f.rows<double>("/contacts/shear_force", first, count, H5T_NATIVE_DOUBLE);
  ContactList cl;
  cl.pair.resize(count);
  cl.overlap.resize(count);
  cl.force_normal.resize(count);
  cl.force_tangential.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    const long long a = pair[2 * c], b = pair[2 * c + 1];
    if (a < 0 || b < 0 || static_cast<hsize_t>(a) >= n || static_cast<hsize_t>(b) >= n)
      f.fail("dataset '/contacts/id_pair'",
             fmt::format("contact {} joins rows {} and {}, outside 0..{}", first + c, a, b, n - 1));
    cl.pair[c] = {a, b};
    cl.overlap[c] = depth[c];
    // YADE applies -(normalForce + shearForce) to id1: the suite stores the
    // force on pair[0] = id1.
    cl.force_normal[c] = -at(fn, c);
    cl.force_tangential[c] = -at(fs, c);
  }
  return cl;
}

void copy_wall_samples(const RawFile& f, TrajectoryWriter& writer) {
  if (!f.has("/walls") || !f.has("/walls/time")) return;
  const auto wt = f.all<double>("/walls/time", H5T_NATIVE_DOUBLE);
  const hsize_t t = wt.size();
  for (const char* name : {"/walls/top_position", "/walls/top_force", "/walls/bottom_force"})
    expect_shape(f, name, {t, 3});
  const auto tp = f.all<double>("/walls/top_position", H5T_NATIVE_DOUBLE);
  const auto tf = f.all<double>("/walls/top_force", H5T_NATIVE_DOUBLE);
  const auto bf = f.all<double>("/walls/bottom_force", H5T_NATIVE_DOUBLE);
  for (std::size_t k = 0; k < t; ++k) {
    WallSample w;
    w.time = wt[k];
    w.top_position = at(tp, k);
    w.top_force = at(tf, k);
    w.bottom_force = at(bf, k);
    writer.append_walls(w);
  }
}

}  // namespace

RawSummary read_raw_summary(const std::filesystem::path& raw) {
  const RawFile f(raw);
  RawSummary s;
  s.yade_version = f.attr_string("yade_version");
  s.timing.steps = f.attr_int("steps");
  s.timing.dt = f.attr_double("dt");
  s.timing.loop_seconds = f.attr_double("loop_seconds");
  s.timing.startup_seconds = f.attr_double("startup_seconds");
  s.timing.threads = static_cast<int>(f.attr_int("threads"));
  s.timing.ranks = 1;
  return s;
}

Timing convert_output(const std::filesystem::path& raw, const TrajectoryHeader& header, const Box& box,
                      const ParticleTable& particles, const std::filesystem::path& out) {
  const RawSummary summary = read_raw_summary(raw);
  const RawFile f(raw);
  const hsize_t n = particles.size();
  const auto times = f.all<double>("/frames/time", H5T_NATIVE_DOUBLE);
  const hsize_t frames = times.size();
  const auto offset = check_raw_datasets(f, n, frames);

  TrajectoryWriter writer(out, yade_header(header, summary, f), box, particles);
  for (hsize_t k = 0; k < frames; ++k) {
    const Frame fr = read_frame(f, k, times[k], n);
    const ContactList cl = read_contacts(f, offset, k, n);
    writer.append_frame(fr, &cl);
  }
  copy_wall_samples(f, writer);
  writer.set_timing(summary.timing);
  writer.close();
  return summary.timing;
}

}  // namespace dembench::yade
