#include "dembench/external_probe.hpp"

#include <fmt/format.h>

#include "dembench/subprocess.hpp"

namespace dembench {

Availability probe_external(const std::string& executable,
                            const std::vector<std::string>& version_argv,
                            const std::string& version_pattern,
                            const std::string& debian_package) {
  Availability a;
  a.debian_package = debian_package;
  a.executable = find_executable(executable);
  if (a.executable.empty()) {
    a.reason = fmt::format("{} not found on PATH: install the Debian package {}.", executable,
                           debian_package);
    return a;
  }
  std::vector<std::string> argv = version_argv;
  argv[0] = a.executable.string();
  const auto out = capture_output(argv);
  if (!out) {
    a.reason = fmt::format("{} was found at {} but could not be started.", executable,
                           a.executable.string());
    return a;
  }
  std::smatch m;
  if (!std::regex_search(*out, m, std::regex(version_pattern)) || m.size() < 2) {
    a.reason = fmt::format("{} at {} started but printed no version the suite recognises.",
                           executable, a.executable.string());
    return a;
  }
  a.version = m[1].str();
  a.found = true;
  return a;
}

}  // namespace dembench
