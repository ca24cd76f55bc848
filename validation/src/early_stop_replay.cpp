// The early stop replayed on a finished trajectory: frames and wall samples
// fed to the monitor in the order a run writes them (a frame, then the wall
// samples up to its time), read a few frames at a time.
#include <algorithm>

#include "dembench/validation/early_stop.hpp"
#include "dembench/validation/extract_stream.hpp"

namespace dembench::validation {

EarlyStopReplay replay_early_stop(const std::filesystem::path& trajectory, const Case& c,
                                  const ExtractOptions& options) {
  const TrajectoryReader reader(trajectory);
  EarlyStopMonitor monitor(c, options);
  monitor.begin(reader.header(), reader.box(), reader.particles());
  const std::vector<WallSample> walls = reader.walls();
  const std::size_t n = reader.frame_count();
  EarlyStopReplay r;
  std::size_t w = 0;
  for (std::size_t first = 0; first < n; first += kExtractChunkFrames) {
    const std::size_t count = std::min(kExtractChunkFrames, n - first);
    const std::vector<Frame> frames = reader.frames(first, count);
    const std::vector<ContactList> contacts = reader.contacts(first, count);
    for (std::size_t k = 0; k < count; ++k) {
      monitor.frame(frames[k], c.shear.output.contacts ? &contacts[k] : nullptr);
      for (; w < walls.size() && walls[w].time <= frames[k].time; ++w) monitor.walls(walls[w]);
      if (r.stopped || !monitor.stop()) continue;
      r.stopped = true;
      r.stop_time = frames[k].time;
      r.early = monitor.observables();
    }
  }
  for (; w < walls.size(); ++w) monitor.walls(walls[w]);
  r.reason = monitor.reason();
  r.full = monitor.observables();
  const double rate = strain_rate(c);
  r.end_time = monitor.last_time();
  r.end_strain = r.end_time * rate;
  r.production_start = r.full.window.stage_start;
  if (r.stopped) {
    r.stop_strain = r.stop_time * rate;
    r.saved_production = (r.end_time - r.stop_time) / (r.end_time - r.production_start);
    r.saved_total = (r.end_time - r.stop_time) / r.end_time;
  }
  return r;
}

}  // namespace dembench::validation
