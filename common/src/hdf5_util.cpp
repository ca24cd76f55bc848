#include "hdf5_util.hpp"

#include <fmt/format.h>

#include <numeric>

#include "dembench/error.hpp"

namespace dembench::h5 {

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void Where::fail(const std::string& object, const std::string& what) const {
  throw SchemaError(fmt::format("{}: {} {}.", file, object, what));
}

Handle create_group(hid_t parent, const char* name, const Where& w) {
  Handle g(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) w.fail(fmt::format("group '{}'", name), "could not be created");
  return g;
}

Handle open_group(hid_t parent, const char* name, const Where& w) {
  if (!exists(parent, name)) w.fail(fmt::format("group '/{}'", name), "is missing");
  Handle g(H5Gopen2(parent, name, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) w.fail(fmt::format("group '/{}'", name), "could not be opened");
  return g;
}

bool exists(hid_t parent, const char* path) { return H5Lexists(parent, path, H5P_DEFAULT) > 0; }

namespace {
void write_attr_raw(hid_t obj, const char* name, hid_t type, hid_t space, const void* data,
                    const Where& w) {
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  Handle a(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), type, data) < 0)
    w.fail(fmt::format("attribute '{}'", name), "could not be written");
}

Handle open_attr(hid_t obj, const char* name, const Where& w, const std::string& object) {
  if (H5Aexists(obj, name) <= 0) w.fail(object, fmt::format("lacks the attribute '{}'", name));
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) w.fail(object, fmt::format("has an unreadable attribute '{}'", name));
  return a;
}
}  // namespace

void write_attr_string(hid_t obj, const char* name, const std::string& value, const Where& w) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_attr_raw(obj, name, type.get(), space.get(), padded.data(), w);
}

void write_attr_double(hid_t obj, const char* name, double value, const Where& w) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr_raw(obj, name, H5T_NATIVE_DOUBLE, space.get(), &value, w);
}

void write_attr_int64(hid_t obj, const char* name, long long value, const Where& w) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr_raw(obj, name, H5T_NATIVE_LLONG, space.get(), &value, w);
}

void write_attr_ints(hid_t obj, const char* name, const std::vector<int>& values, const Where& w) {
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  write_attr_raw(obj, name, H5T_NATIVE_INT, space.get(), values.data(), w);
}

void write_attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values,
                        const Where& w) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  const hsize_t n = values.size();
  Handle space(n == 0 ? H5Screate(H5S_NULL) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  write_attr_raw(obj, name, type.get(), space.get(), ptrs.data(), w);
}

std::string read_attr_string(hid_t obj, const char* name, const Where& w,
                             const std::string& object) {
  Handle a = open_attr(obj, name, w, object);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING)
    w.fail(object, fmt::format("has a non-string attribute '{}'", name));
  if (H5Tis_variable_str(type.get()) > 0) {
    char* s = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    if (H5Aread(a.get(), mem.get(), &s) < 0) w.fail(object, "has an unreadable string attribute");
    std::string out = s != nullptr ? s : "";
    H5free_memory(s);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string buf(size, '\0');
  if (H5Aread(a.get(), type.get(), buf.data()) < 0)
    w.fail(object, fmt::format("has an unreadable attribute '{}'", name));
  buf.resize(std::char_traits<char>::length(buf.c_str()));
  return buf;
}

double read_attr_double(hid_t obj, const char* name, const Where& w, const std::string& object) {
  Handle a = open_attr(obj, name, w, object);
  double v = 0.0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0)
    w.fail(object, fmt::format("has an unreadable attribute '{}'", name));
  return v;
}

long long read_attr_int64(hid_t obj, const char* name, const Where& w, const std::string& object) {
  Handle a = open_attr(obj, name, w, object);
  long long v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_LLONG, &v) < 0)
    w.fail(object, fmt::format("has an unreadable attribute '{}'", name));
  return v;
}

std::vector<int> read_attr_ints(hid_t obj, const char* name, const Where& w,
                                const std::string& object) {
  Handle a = open_attr(obj, name, w, object);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<int> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (!v.empty() && H5Aread(a.get(), H5T_NATIVE_INT, v.data()) < 0)
    w.fail(object, fmt::format("has an unreadable attribute '{}'", name));
  return v;
}

std::vector<std::string> read_attr_strings(hid_t obj, const char* name, const Where& w,
                                           const std::string& object) {
  Handle a = open_attr(obj, name, w, object);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return {};
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<char*> ptrs(static_cast<std::size_t>(std::max<hssize_t>(n, 0)), nullptr);
  Handle file_type(H5Aget_type(a.get()), H5Tclose);
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.get(), H5T_VARIABLE);
  H5Tset_cset(mem.get(), H5Tget_cset(file_type.get()));
  if (!ptrs.empty() && H5Aread(a.get(), mem.get(), ptrs.data()) < 0)
    w.fail(object, fmt::format("has an unreadable attribute '{}'", name));
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p != nullptr ? p : "");
    H5free_memory(p);
  }
  return out;
}

void write_vector(hid_t parent, const char* name, hid_t mem_type, const void* data,
                  std::vector<hsize_t> dims, const Where& w) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle ds(H5Dcreate2(parent, name, mem_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) w.fail(fmt::format("dataset '{}'", name), "could not be created");
  const bool empty = std::accumulate(dims.begin(), dims.end(), hsize_t{1},
                                     std::multiplies<>()) == 0;
  if (!empty && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    w.fail(fmt::format("dataset '{}'", name), "could not be written");
}

Handle create_extendible(hid_t parent, const char* name, hid_t file_type,
                         std::vector<hsize_t> inner_dims, hsize_t chunk_rows, bool compress,
                         const Where& w) {
  std::vector<hsize_t> dims{0};
  std::vector<hsize_t> maxdims{H5S_UNLIMITED};
  std::vector<hsize_t> chunk{std::max<hsize_t>(chunk_rows, 1)};
  for (hsize_t d : inner_dims) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(std::max<hsize_t>(d, 1));
  }
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()),
               H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(plist.get());
    H5Pset_deflate(plist.get(), 1);
  }
  Handle ds(H5Dcreate2(parent, name, file_type, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) w.fail(fmt::format("dataset '{}'", name), "could not be created");
  return ds;
}

void append_rows(hid_t dataset, hid_t mem_type, const void* data, hsize_t rows, const Where& w,
                 const std::string& object) {
  if (rows == 0) return;
  Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1) w.fail(object, "is not an extendible array");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  std::vector<hsize_t> start(dims.size(), 0);
  std::vector<hsize_t> count = dims;
  start[0] = dims[0];
  count[0] = rows;
  dims[0] += rows;
  if (H5Dset_extent(dataset, dims.data()) < 0) w.fail(object, "could not be extended");
  Handle fspace(H5Dget_space(dataset), H5Sclose);
  H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle mspace(H5Screate_simple(rank, count.data(), nullptr), H5Sclose);
  if (H5Dwrite(dataset, mem_type, mspace.get(), fspace.get(), H5P_DEFAULT, data) < 0)
    w.fail(object, "could not be written");
}

std::vector<hsize_t> dims_of(hid_t parent, const char* path, const Where& w) {
  if (!exists(parent, path)) w.fail(fmt::format("dataset '{}'", path), "is missing");
  Handle ds(H5Dopen2(parent, path, H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) w.fail(fmt::format("dataset '{}'", path), "could not be opened");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) w.fail(fmt::format("dataset '{}'", path), "has an unreadable shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

void read_rows(hid_t parent, const char* path, hid_t mem_type, void* out, hsize_t first,
               hsize_t count, const Where& w) {
  Handle ds(H5Dopen2(parent, path, H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) w.fail(fmt::format("dataset '{}'", path), "is missing");
  if (count == 0) return;
  Handle fspace(H5Dget_space(ds.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(fspace.get());
  if (rank < 1) w.fail(fmt::format("dataset '{}'", path), "is not an array");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(fspace.get(), dims.data(), nullptr);
  if (first + count > dims[0]) w.fail(fmt::format("dataset '{}'", path), "is shorter than its index says");
  std::vector<hsize_t> start(dims.size(), 0);
  std::vector<hsize_t> cnt = dims;
  start[0] = first;
  cnt[0] = count;
  H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr);
  Handle mspace(H5Screate_simple(rank, cnt.data(), nullptr), H5Sclose);
  if (H5Dread(ds.get(), mem_type, mspace.get(), fspace.get(), H5P_DEFAULT, out) < 0)
    w.fail(fmt::format("dataset '{}'", path), "could not be read (truncated file?)");
}

}  // namespace dembench::h5
