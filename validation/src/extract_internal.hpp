#pragma once
// The extractor's parts (docs/design.md, "Observables"), shared by the
// files that implement them: per-frame series, wall series, run health and
// the segregation velocity. Internal to dembench::validation.
#include <string>
#include <vector>

#include "dembench/trajectory.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation::detail {

struct Groups {
  std::vector<std::size_t> bed, intruder, bottom, top;
};
Groups group_particles(const ParticleTable& p);

// Where the per-frame pass gets its frames: the in-memory trajectory, or a
// file read a few frames at a time (extract_stream.cpp), so that memory does
// not grow with the trajectory's length. Frames are asked for in increasing
// order; a frame holds until the next frame() call, a contact list until
// the next contacts() call.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  [[nodiscard]] virtual std::size_t size() const = 0;
  [[nodiscard]] virtual double time(std::size_t i) const = 0;
  virtual const Frame& frame(std::size_t i) = 0;
  virtual const ContactList& contacts(std::size_t i) = 0;
};

// One value per production frame, all of the same length as `time`.
struct FrameSeries {
  std::vector<std::size_t> frame;      // index into the frame source
  std::vector<double> time, bottom, top;  // wall surfaces, m
  std::vector<double> shear_rate, shear_rate_local, phi, z, intruder_clearance;
  std::vector<double> max_overlap;      // largest contact overlap of the frame, in d
  // Each intruder's height (Groups::intruder order), frame after frame: all
  // that the segregation velocity needs of the frames once they are gone.
  std::vector<double> intruder_y;
  void erase_front(std::size_t count);
  [[nodiscard]] std::vector<double> gap() const;  // top - bottom per frame, m
};

struct FrameContext {
  // Particles, box, walls and timing; its frames may be empty (streamed).
  const Trajectory& t;
  FrameSource& frames;
  const RunInfo& info;
  const ExtractOptions& opt;
  const Groups& groups;
  std::string label;
  double d = 0.0;
  double lx = 0.0, lz = 0.0;
  bool have_contacts = false;
};

// Every production frame from `from` on, up to the end conditions; sets
// the window's end reason.
FrameSeries frame_series(const FrameContext& c, double from, SteadyWindow& win);

// frame_series() one frame at a time, for a caller that gets the frames as
// a run writes them (early_stop.cpp): the same series, bit for bit.
class FrameSeriesBuilder {
 public:
  FrameSeriesBuilder(const FrameContext& c, double from);
  // Adds frame `fi` of c.frames when it lies in the window; false once the
  // window has ended (win.end_reason then says why), for this frame and
  // every later one.
  bool add(std::size_t fi, FrameSeries& fs, SteadyWindow& win);

 private:
  const FrameContext& c_;
  double from_;
  bool ended_ = false;
  std::vector<double> ys_;
  std::vector<int> contacts_of_;
};

struct WallSeries {
  std::vector<double> time, p_top, p_bottom, p_mean, tau_top, tau_bottom, tau_mean;
};
WallSeries wall_series(const Trajectory& t, double area, double from, double to);

// Mean and error of a series (block average); the unit is recorded.
Measurement from_series(const std::vector<double>& x, double sample_interval,
                        const std::string& unit);
double interval_of(const std::vector<double>& times);

// Relative change of y over the window, from a straight-line trend:
// slope * (t_end - t_start) / mean(y), with its correlation-inflated error.
struct Drift {
  double value = kNaN;
  double error = kNaN;
};
Drift relative_drift(const std::vector<double>& t, const std::vector<double>& y);

// The gravitational force on every free particle (N, along -y) during
// production: what the bottom wall carries besides the load.
double gravitational_load(const Trajectory& t, const Groups& g, const RunInfo& info);

// The extractor once its input is checked: all it needs of `t` but the
// frames and contacts, which come from `frames`.
Observables extract_frames(const Trajectory& t, FrameSource& frames, const RunInfo& info,
                           const ExtractOptions& opt, bool have_contacts);

// extract_frames() in its two halves, for the early stop (early_stop.cpp),
// which builds the series as frames arrive. begin_extract() checks the
// particles and completes the run info (throws Error as extract does);
// finish_extract() turns the series into o's window, values and health.
// `c` must refer to o.run.
Observables begin_extract(const Trajectory& t, const RunInfo& info, const std::string& label,
                          Groups& groups);
void finish_extract(const FrameContext& c, FrameSeries fs, Observables& o);

RunHealth judge_health(const Observables& o, const FrameSeries& fs, const WallSeries& ws,
                       double weight_per_area, const ExtractOptions& opt);

// v_s relative to the bed (scaled height), with its block and intruder errors.
void add_segregation(const FrameContext& c, const FrameSeries& fs, Observables& o);

}  // namespace dembench::validation::detail
