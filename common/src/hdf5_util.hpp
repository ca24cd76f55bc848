#pragma once
// Thin RAII and helpers over the HDF5 C API, private to the trajectory code.
// Every failure becomes a SchemaError that names the file and the object.
#include <hdf5.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dembench::h5 {

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      closer_ = o.closer_;
    }
    return *this;
  }
  ~Handle() { reset(); }
  void reset() {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Silences HDF5's own stderr error stack: the suite reports errors itself.
void silence_errors();

// Context for error messages ("<file>: dataset '/frames/position': ...").
struct Where {
  std::string file;
  [[noreturn]] void fail(const std::string& object, const std::string& what) const;
};

Handle create_group(hid_t parent, const char* name, const Where& w);
Handle open_group(hid_t parent, const char* name, const Where& w);
bool exists(hid_t parent, const char* path);

void write_attr_string(hid_t obj, const char* name, const std::string& value, const Where& w);
void write_attr_double(hid_t obj, const char* name, double value, const Where& w);
void write_attr_int64(hid_t obj, const char* name, long long value, const Where& w);
void write_attr_ints(hid_t obj, const char* name, const std::vector<int>& values, const Where& w);
void write_attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values,
                        const Where& w);
std::string read_attr_string(hid_t obj, const char* name, const Where& w, const std::string& object);
double read_attr_double(hid_t obj, const char* name, const Where& w, const std::string& object);
long long read_attr_int64(hid_t obj, const char* name, const Where& w, const std::string& object);
std::vector<int> read_attr_ints(hid_t obj, const char* name, const Where& w, const std::string& object);
std::vector<std::string> read_attr_strings(hid_t obj, const char* name, const Where& w,
                                           const std::string& object);

// A 1-D fixed dataset written at once.
void write_vector(hid_t parent, const char* name, hid_t mem_type, const void* data,
                  std::vector<hsize_t> dims, const Where& w);
// A dataset extendible in its first dimension; inner dims fixed.
Handle create_extendible(hid_t parent, const char* name, hid_t file_type,
                         std::vector<hsize_t> inner_dims, hsize_t chunk_rows, bool compress,
                         const Where& w);
// Appends `rows` rows (each of the inner size) at the end of the first dimension.
void append_rows(hid_t dataset, hid_t mem_type, const void* data, hsize_t rows,
                 const Where& w, const std::string& object);

std::vector<hsize_t> dims_of(hid_t parent, const char* path, const Where& w);
// Reads rows [first, first+count) of a dataset into `out` (already sized).
void read_rows(hid_t parent, const char* path, hid_t mem_type, void* out, hsize_t first,
               hsize_t count, const Where& w);

}  // namespace dembench::h5
