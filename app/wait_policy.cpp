#include "wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "dembench/machine_load.hpp"

namespace dembench::cli {

std::string wanted_wait_policy(int threads, int free_cores) {
  if (threads < 2) return {};  // one thread never waits at a barrier
  return free_cores < threads ? "passive" : "";
}

int requested_threads(int argc, const char* const* argv) {
  int most = 1;
  for (int i = 1; i < argc; ++i) {
    const char* value = nullptr;
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) value = argv[i + 1];
    else if (std::strncmp(argv[i], "--threads=", 10) == 0) value = argv[i] + 10;
    if (value == nullptr) continue;
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    if (end != value && *end == '\0' && n > most && n < 100000) most = static_cast<int>(n);
  }
  return most;
}

void choose_wait_policy(int argc, char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  const int threads = requested_threads(argc, argv);
  if (threads < 2) return;
  const std::string policy = wanted_wait_policy(threads, free_cores());
  if (policy.empty()) return;
  ::setenv("OMP_WAIT_POLICY", policy.c_str(), 1);
  ::execv("/proc/self/exe", argv);
  // exec failed (no /proc): go on with the runtime's default policy.
}

}  // namespace dembench::cli
