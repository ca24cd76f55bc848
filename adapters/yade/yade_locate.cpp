#include "yade_locate.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <regex>
#include <system_error>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"

namespace dembench::yade {

namespace {

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

// The yade on PATH may be a pyenv or venv shim; YADE's module is built for
// Debian's own interpreter, so that one is used by absolute path.
std::filesystem::path debian_python() {
  if (const char* env = std::getenv("DEMBENCH_YADE_PYTHON"); env != nullptr && *env != '\0') return env;
  return "/usr/bin/python3";
}

std::string read_version(const std::filesystem::path& yade_exe) {
  if (yade_exe.empty()) return {};
  const auto out = capture_output({yade_exe.string(), "--version"}, std::chrono::seconds(30));
  if (!out) return {};
  std::smatch m;
  static const std::regex pattern(R"(Yade version: *([0-9A-Za-z.+~-]+))");
  if (std::regex_search(*out, m, pattern)) return m[1].str();
  return {};
}

}  // namespace

std::filesystem::path default_module_dir() {
  if (const char* env = std::getenv("DEMBENCH_YADE_PY"); env != nullptr && *env != '\0') return env;
  return "/usr/lib/x86_64-linux-gnu/yade-double/py";
}

Launcher locate() {
  Launcher l;
  const auto yade_exe = find_executable("yade");
  const auto python = debian_python();
  const auto module_dir = default_module_dir();
  if (is_file(python) && is_file(module_dir / "yade" / "__init__.py")) {
    l.mode = LaunchMode::python_module;
    l.python = python;
    l.module_dir = module_dir;
  } else if (!yade_exe.empty()) {
    l.mode = LaunchMode::yade_batch;
    l.yade = yade_exe;
  } else {
    throw EngineError(fmt::format(
        "yade not found: neither the yade Python module ({}) with {} nor a yade executable on PATH; "
        "install the Debian package {} (and python3-h5py for its output).",
        (module_dir / "yade").string(), python.string(), kDebianPackage));
  }
  l.version = read_version(yade_exe);
  return l;
}

std::vector<std::string> launch_argv(const Launcher& l, const std::filesystem::path& driver,
                                     const std::filesystem::path& parameters, int threads) {
  if (l.mode == LaunchMode::python_module)
    return {l.python.string(), "-u", driver.string(), parameters.string()};
  // -n: no GUI; -x: exit when the script ends. Threads by -j as YADE wants.
  return {l.yade.string(), "-n", "-x", fmt::format("-j{}", std::max(1, threads)), driver.string(),
          parameters.string()};
}

Availability probe() {
  Availability a;
  a.debian_package = kDebianPackage;
  try {
    const Launcher l = locate();
    a.found = true;
    a.runnable = true;
    a.version = l.version;
    a.executable = l.mode == LaunchMode::python_module ? l.python : l.yade;
    if (l.mode == LaunchMode::yade_batch)
      a.reason = "the yade module was not found for /usr/bin/python3; runs fall back to `yade -x -n`, "
                 "which opens YADE's network prompt servers";
  } catch (const EngineError& e) {
    a.found = false;
    a.runnable = false;
    a.reason = e.what();
  }
  return a;
}

}  // namespace dembench::yade
