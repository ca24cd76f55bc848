#pragma once
// Finding YADE on this machine and deciding how to launch it.
#include <filesystem>
#include <string>
#include <vector>

#include "dembench/engine.hpp"

namespace dembench::yade {

// Preferred: Debian's /usr/bin/python3 importing the yade module, which starts
// no TCP prompt or XMLRPC server. Fallback: `yade -x -n`, which does.
enum class LaunchMode { python_module, yade_batch };

struct Launcher {
  LaunchMode mode = LaunchMode::python_module;
  std::filesystem::path python;      // python_module: the interpreter
  std::filesystem::path module_dir;  // python_module: folder holding the yade package
  std::filesystem::path yade;        // yade_batch: the yade executable
  std::string version;               // from `yade --version`, if it answered
};

inline constexpr const char* kDebianPackage = "yade";

// The yade-double module folder of the Debian package, or $DEMBENCH_YADE_PY.
std::filesystem::path default_module_dir();

// Throws EngineError naming the Debian package when neither way works.
Launcher locate();

// The argument vector that runs `driver parameters` with this launcher.
std::vector<std::string> launch_argv(const Launcher& l, const std::filesystem::path& driver,
                                     const std::filesystem::path& parameters, int threads);

Availability probe();

}  // namespace dembench::yade
