#pragma once
// From the suite's run plan (dembench/run_plan.hpp) to the YADE driver's
// parameters: the mapping of design §3-§4 onto YADE is decided here
// (README.md explains it), the Python driver only carries it out.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::yade {

// Files of one run inside its run folder.
struct RunFiles {
  std::filesystem::path folder;
  std::filesystem::path driver;      // the Python driver (written verbatim)
  std::filesystem::path parameters;  // JSON read by the driver
  std::filesystem::path output;      // HDF5 written by the driver (raw YADE quantities)
  std::filesystem::path summary;     // JSON: version, steps, loop timing
  std::filesystem::path error;       // Python traceback, if the script raised
  std::filesystem::path progress;    // JSON, rewritten while running
  std::filesystem::path log;         // stdout + stderr of the process
  static RunFiles in(const std::filesystem::path& folder);
};

// Collision masks: bed and intruders meet both walls, the fixed bottom wall
// spheres never meet each other (avoidSelfInteractionMask), the top wall is one
// clump and YADE never pairs members of one clump.
inline constexpr int kMaskFlowing = 0b101;
inline constexpr int kMaskWallBottom = 0b011;
inline constexpr int kMaskWallTop = 0b100;
inline constexpr int kMaskAvoidSelf = 0b010;

// The driver's parameter document (see yade_driver.py for its use).
nlohmann::json make_driver_parameters(const Case& c, const State& state, const RunOptions& options,
                                      const RunFiles& files,
                                      const std::filesystem::path& yade_module_dir);

}  // namespace dembench::yade
