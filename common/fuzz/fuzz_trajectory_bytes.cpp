// libFuzzer target: the trajectory reader on arbitrary bytes written as a
// file (the reader takes a path). Most mutations are refused by HDF5's own
// parser; the seeds (valid trajectories from make_trajectory_seeds) let the
// rest reach the reader's schema, shape and value checks. The structure-aware
// variant is validation/fuzz/fuzz_extract_trajectory.cpp.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "dembench/trajectory.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = dembench::fuzz::scratch_dir() / "fuzz.h5";
  dembench::fuzz::write_bytes(file, {reinterpret_cast<const char*>(data), size});
  dembench::fuzz::expect_only_dembench_errors([&] {
    const dembench::TrajectoryReader reader(file);
    (void)reader.read_all();
  });
  return 0;
}
