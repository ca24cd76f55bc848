#include "dembench/machine_load.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

namespace dembench {
namespace {

// Runnable tasks now, this one included; -1 when /proc cannot be read.
int runnable_tasks() {
  std::ifstream in("/proc/loadavg");
  double l1 = 0, l5 = 0, l15 = 0;
  std::string running_total;
  if (!(in >> l1 >> l5 >> l15 >> running_total)) return -1;
  try {
    return std::stoi(running_total.substr(0, running_total.find('/')));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

int free_cores() {
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::array<int, 5> samples{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const int r = runnable_tasks();
    if (r < 0) return cores;
    samples[k] = r;
  }
  std::nth_element(samples.begin(), samples.begin() + 2, samples.end());
  return std::max(0, cores - (samples[2] - 1));
}

}  // namespace dembench
