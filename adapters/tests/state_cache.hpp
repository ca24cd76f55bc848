#pragma once
// The engine tests' shared states, kept in the build tree between test
// processes: preparing one takes seconds to minutes on the 2-core machines.
#include <fmt/format.h>

#include <filesystem>
#include <string>

#include "dembench/case.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::testing {

// The state `prepare` builds for c, read from the cache when this test binary
// made it. Keyed by the case's hash and the binary's link time: every test
// process of one binary starts from the same file, and a rebuilt
// reference_dem (which prepares every engine's state) never reuses one an
// older build made. Older builds' files of the same case are removed.
inline State cached_shared_state(const Case& c, const std::string& stem_prefix) {
  namespace fs = std::filesystem;
  const auto linked = fs::last_write_time(fs::read_symlink("/proc/self/exe")).time_since_epoch().count();
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / "test_states";
  const std::string stem = stem_prefix + "_" + c.sha256().substr(0, 16);
  const fs::path cache = dir / fmt::format("{}_{:x}.h5", stem, static_cast<unsigned long long>(linked));
  if (fs::exists(cache)) return read_state(cache);
  State s = prepare_shear_state(c, {}, 1);
  fs::create_directories(dir);
  write_trajectory(cache, s);  // written as .partial and renamed: no half file
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path() != cache && e.path().filename().string().rfind(stem + "_", 0) == 0) fs::remove(e.path());
  return s;
}

}  // namespace dembench::testing
