#pragma once
// The early stop (docs/design.md §7, "Early stop"): a run may end once it is
// healthy, past its minimum strain, and every observable named in
// [protocol] target_uncertainty is known well enough. The decision is taken
// on the extractor's own observables of the trajectory written so far, so a
// run that stopped is, frame for frame and value for value, the run cut at
// that step (adapters/tests/test_engine_early_stop.cpp).
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation {

// The 95 % half-width of a mean: this many standard errors.
inline constexpr double kTargetHalfWidthSigmas = 1.96;

// Whether `m` meets a relative target: a finite, non-zero value whose
// 1.96 sigma half-width is at most target x |value|. A value of 0 (or one
// without an error) never meets it: a relative precision of nothing is
// undefined, so such a run ends at max_strain.
bool target_met(const Measurement& m, double relative_target);

struct EarlyStopDecision {
  bool stop = false;
  double strain = 0.0;               // total strain U t / h (the case's nominal h)
  std::vector<std::string> unmet;    // one sentence per condition not met
  [[nodiscard]] std::string summary() const;  // "stopped at strain X: every target met" or the first reason
};

// The strains of the early stop in the case's own terms: U t / h with the
// nominal gap h (derive()), the clock the extractor's window starts by.
double strain_rate(const Case& c);

// The predicate itself, on the observables of the run up to `strain`.
EarlyStopDecision decide_early_stop(const Observables& o, const Protocol& p, double strain);

// The extractor fed one frame and wall sample at a time, as a run writes
// them; observables() is extract() of the trajectory so far, bit for bit.
// Holds the per-frame series (a few numbers a frame), never the frames.
class EarlyStopMonitor final : public StopCheck {
 public:
  // `c` is the run's case (its text goes into every RunInfo).
  explicit EarlyStopMonitor(const Case& c, ExtractOptions options = {});
  ~EarlyStopMonitor() override;
  void begin(const TrajectoryHeader& header, const Box& box, const ParticleTable& particles) override;
  void frame(const Frame& f, const ContactList* contacts) override;
  void walls(const WallSample& w) override;
  // At every check point (min_strain, then every check_interval_strain):
  // the decision on the frames so far; false in between.
  bool stop() override;
  [[nodiscard]] std::string reason() const override;
  // The extractor on everything so far; throws Error as extract() does.
  [[nodiscard]] Observables observables() const;
  [[nodiscard]] const EarlyStopDecision& last_decision() const { return last_; }
  [[nodiscard]] double last_time() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  EarlyStopDecision last_;
};

}  // namespace dembench::validation

namespace dembench::validation {

// The early stop replayed on a finished trajectory (`dembench early-stop`):
// where the run of case `c` (the trajectory's own case, or it with other
// targets) would have stopped, and what it would have measured there.
struct EarlyStopReplay {
  bool stopped = false;
  double stop_time = kNaN;        // s, the frame it would have stopped after
  double stop_strain = kNaN;
  double end_time = kNaN;         // s, the trajectory's last frame
  double end_strain = kNaN;
  double production_start = kNaN; // s, the pre-shear's end (the extractor's)
  // Of the production's time (the pre-shear's end to the last frame) and of
  // the whole run's (from t = 0), the part the stop would have saved.
  double saved_production = 0.0;
  double saved_total = 0.0;
  std::string reason;             // the last decision, in a sentence
  Observables early;              // at the stop (empty when it would not stop)
  Observables full;               // of the whole trajectory, as extract_file gives
};
EarlyStopReplay replay_early_stop(const std::filesystem::path& trajectory, const Case& c,
                                  const ExtractOptions& options = {});

}  // namespace dembench::validation
