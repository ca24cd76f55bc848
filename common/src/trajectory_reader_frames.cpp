// The reader's on-demand reads: frames and contacts a range at a time (one
// hyperslab per dataset), and the wall series. What the file holds is
// checked as it is read: no NaN or infinity, no contact naming a particle
// the file does not have.
#include <cmath>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "hdf5_util.hpp"
#include "trajectory_reader_impl.hpp"

namespace dembench {
namespace {

// Values no engine writes: NaN or infinity anywhere.
void require_finite(const h5::Where& w, const char* dataset, const double* v, std::size_t count,
                    const std::string& where_in) {
  for (std::size_t k = 0; k < count; ++k)
    if (!std::isfinite(v[k]))
      w.fail(fmt::format("dataset '{}'", dataset),
             fmt::format("holds {} at {}{}, not a finite number", v[k], where_in, k));
}

void require_finite(const h5::Where& w, const char* dataset, const Vec3List& v,
                    const std::string& where_in) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!v[k].allFinite())
      w.fail(fmt::format("dataset '{}'", dataset),
             fmt::format("holds a non-finite value at {}{}", where_in, k));
}

void require_range(const std::filesystem::path& path, std::size_t frames, std::size_t first,
                   std::size_t count, const char* what) {
  if (first > frames || count > frames - first)
    throw SchemaError(fmt::format("{}: {} of frames {} to {} requested, the file has {} frames.",
                                  path.string(), what, first, first + count, frames));
}

// Rows [first, first + count) of a dataset read at once, then dealt out
// `sizes[j]` rows to each of the vectors `out(j)`. A frames dataset holds one
// frame (all particles) per dataset row: `per_row` elements each.
template <typename Row, typename Out>
void read_split(hid_t file, const h5::Where& w, const char* dataset, hid_t type, hsize_t first,
                const std::vector<std::size_t>& sizes, std::vector<Row>& buffer, Out out,
                std::size_t per_row = 1) {
  std::size_t total = 0;
  for (auto s : sizes) total += s;
  buffer.resize(total);
  h5::read_rows(file, dataset, type, buffer.data(), first, per_row > 0 ? total / per_row : 0, w);
  auto from = buffer.begin();
  for (std::size_t j = 0; j < sizes.size(); ++j) {
    const auto to = from + static_cast<std::ptrdiff_t>(sizes[j]);
    out(j).assign(from, to);
    from = to;
  }
}

}  // namespace

std::vector<Frame> TrajectoryReader::frames(std::size_t first, std::size_t count) const {
  const auto& m = *impl_;
  require_range(m.path, m.frames, first, count, "frames");
  std::vector<Frame> f(count);
  std::vector<double> times(count);
  h5::read_rows(m.file.get(), "frames/time", H5T_NATIVE_DOUBLE, times.data(), first, count, m.where);
  for (std::size_t j = 0; j < count; ++j) f[j].time = times[j];
  const std::vector<std::size_t> sizes(count, m.particles.size());
  Vec3List buffer;
  read_split(m.file.get(), m.where, "frames/position", H5T_NATIVE_DOUBLE, first, sizes, buffer,
             [&f](std::size_t j) -> Vec3List& { return f[j].position; }, m.particles.size());
  read_split(m.file.get(), m.where, "frames/velocity", H5T_NATIVE_DOUBLE, first, sizes, buffer,
             [&f](std::size_t j) -> Vec3List& { return f[j].velocity; }, m.particles.size());
  read_split(m.file.get(), m.where, "frames/angular_velocity", H5T_NATIVE_DOUBLE, first, sizes, buffer,
             [&f](std::size_t j) -> Vec3List& { return f[j].angular_velocity; }, m.particles.size());
  for (std::size_t j = 0; j < count; ++j) {
    const std::string at = fmt::format("frame {}, particle ", first + j);
    require_finite(m.where, "/frames/position", f[j].position, at);
    require_finite(m.where, "/frames/velocity", f[j].velocity, at);
    require_finite(m.where, "/frames/angular_velocity", f[j].angular_velocity, at);
  }
  return f;
}

Frame TrajectoryReader::frame(std::size_t i) const {
  const auto& m = *impl_;
  if (i >= m.frames)
    throw SchemaError(fmt::format("{}: frame {} requested, the file has {}.", m.path.string(), i, m.frames));
  return std::move(frames(i, 1).front());
}

std::size_t TrajectoryReader::contact_count(std::size_t i) const {
  const auto& m = *impl_;
  if (i >= m.frames)
    throw SchemaError(fmt::format("{}: contacts of frame {} requested, the file has {} frames.", m.path.string(), i, m.frames));
  return static_cast<std::size_t>(m.offsets[i + 1] - m.offsets[i]);
}

std::vector<ContactList> TrajectoryReader::contacts(std::size_t first, std::size_t count) const {
  const auto& m = *impl_;
  require_range(m.path, m.frames, first, count, "contacts");
  std::vector<ContactList> c(count);
  std::vector<std::size_t> sizes(count);
  for (std::size_t j = 0; j < count; ++j) sizes[j] = contact_count(first + j);
  const auto start = static_cast<hsize_t>(m.offsets[first]);
  std::vector<std::array<std::int64_t, 2>> pairs;
  read_split(m.file.get(), m.where, "contacts/pair", H5T_NATIVE_INT64, start, sizes, pairs,
             [&c](std::size_t j) -> auto& { return c[j].pair; });
  pairs = {};
  std::vector<double> overlap;
  read_split(m.file.get(), m.where, "contacts/overlap", H5T_NATIVE_DOUBLE, start, sizes, overlap,
             [&c](std::size_t j) -> auto& { return c[j].overlap; });
  overlap = {};
  Vec3List buffer;
  read_split(m.file.get(), m.where, "contacts/force_normal", H5T_NATIVE_DOUBLE, start, sizes, buffer,
             [&c](std::size_t j) -> auto& { return c[j].force_normal; });
  read_split(m.file.get(), m.where, "contacts/force_tangential", H5T_NATIVE_DOUBLE, start, sizes, buffer,
             [&c](std::size_t j) -> auto& { return c[j].force_tangential; });
  const auto n = static_cast<std::int64_t>(m.particles.size());
  for (std::size_t j = 0; j < count; ++j) {
    for (const auto& pr : c[j].pair)
      if (pr[0] < 0 || pr[0] >= n || pr[1] < 0 || pr[1] >= n)
        m.where.fail("dataset '/contacts/pair'", fmt::format("names a particle index outside 0..{}", n - 1));
    const std::string at = fmt::format("frame {}, contact ", first + j);
    require_finite(m.where, "/contacts/overlap", c[j].overlap.data(), c[j].overlap.size(), at);
    require_finite(m.where, "/contacts/force_normal", c[j].force_normal, at);
    require_finite(m.where, "/contacts/force_tangential", c[j].force_tangential, at);
  }
  return c;
}

ContactList TrajectoryReader::contacts(std::size_t i) const {
  (void)contact_count(i);  // the range check, with its message
  return std::move(contacts(i, 1).front());
}

std::vector<WallSample> TrajectoryReader::walls() const {
  const auto& m = *impl_;
  const auto t = m.wall_samples;
  std::vector<double> time(t);
  Vec3List top(t), topf(t), botf(t);
  h5::read_rows(m.file.get(), "walls/time", H5T_NATIVE_DOUBLE, time.data(), 0, t, m.where);
  h5::read_rows(m.file.get(), "walls/top_position", H5T_NATIVE_DOUBLE, top.data(), 0, t, m.where);
  h5::read_rows(m.file.get(), "walls/top_force", H5T_NATIVE_DOUBLE, topf.data(), 0, t, m.where);
  h5::read_rows(m.file.get(), "walls/bottom_force", H5T_NATIVE_DOUBLE, botf.data(), 0, t, m.where);
  require_finite(m.where, "/walls/top_position", top, "sample ");
  require_finite(m.where, "/walls/top_force", topf, "sample ");
  require_finite(m.where, "/walls/bottom_force", botf, "sample ");
  std::vector<WallSample> out(t);
  for (std::size_t i = 0; i < t; ++i) out[i] = WallSample{time[i], top[i], topf[i], botf[i]};
  return out;
}

}  // namespace dembench
