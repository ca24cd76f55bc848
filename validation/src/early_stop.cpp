// The early stop (early_stop.hpp, docs/design.md §7): the extractor's
// per-frame series built as frames arrive (FrameSeriesBuilder), and its
// second half (finish_extract) run at each check point, so the decision is
// taken on exactly the numbers `dembench extract` would give the run cut there.
#include "dembench/validation/early_stop.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "extract_internal.hpp"

namespace dembench::validation {
namespace {

using namespace detail;

// The run's frames as the monitor gets them: only the latest is at hand,
// which is all FrameSeriesBuilder::add() asks for.
class LatestFrame final : public FrameSource {
 public:
  [[nodiscard]] std::size_t size() const override { return times_.size(); }
  [[nodiscard]] double time(std::size_t i) const override { return times_[i]; }
  const Frame& frame(std::size_t) override { return *frame_; }
  const ContactList& contacts(std::size_t) override { return contacts_ != nullptr ? *contacts_ : empty_; }
  void set(const Frame& f, const ContactList* c) {
    times_.push_back(f.time);
    frame_ = &f;
    contacts_ = c;
  }
  void clear() {
    frame_ = nullptr;
    contacts_ = nullptr;
  }

 private:
  std::vector<double> times_;
  const Frame* frame_ = nullptr;
  const ContactList* contacts_ = nullptr;
  ContactList empty_;
};

constexpr const char* kLabel = "the run so far";

}  // namespace

bool target_met(const Measurement& m, double relative_target) {
  if (!m.valid() || !std::isfinite(m.uncertainty) || m.value == 0.0) return false;
  return kTargetHalfWidthSigmas * m.uncertainty <= relative_target * std::abs(m.value);
}

std::string EarlyStopDecision::summary() const {
  if (stop) return fmt::format("stopped at strain {:.4g}: every target_uncertainty met", strain);
  return unmet.empty() ? std::string("no target_uncertainty to meet") : unmet.front();
}

double strain_rate(const Case& c) { return derive(c).nominal_shear_rate; }

EarlyStopDecision decide_early_stop(const Observables& o, const Protocol& p, double strain) {
  EarlyStopDecision d;
  d.strain = strain;
  if (strain < p.min_strain)
    d.unmet.push_back(fmt::format("At strain {:.4g} the run is short of protocol.min_strain ({:.4g}).", strain,
                                  p.min_strain));
  if (!o.health.healthy)
    d.unmet.push_back(fmt::format("At strain {:.4g} the run is not healthy: {}", strain,
                                  o.health.reasons.empty() ? "it cannot be judged." : o.health.reasons.front()));
  for (const auto& [name, target] : p.target_uncertainty) {
    const auto it = o.values.find(name);
    if (it == o.values.end()) {
      d.unmet.push_back(fmt::format("The run does not measure {}, a protocol.target_uncertainty.", name));
    } else if (!target_met(it->second, target)) {
      const Measurement& m = it->second;
      d.unmet.push_back(fmt::format("At strain {:.4g} {} = {:.4g} ± {:.2g} (95 %): {:.3g} % of its value, target "
                                    "{:.3g} %.", strain, name, m.value, kTargetHalfWidthSigmas * m.uncertainty,
                                    100.0 * kTargetHalfWidthSigmas * m.uncertainty / std::abs(m.value),
                                    100.0 * target));
    }
  }
  d.stop = d.unmet.empty() && !p.target_uncertainty.empty();
  return d;
}

struct EarlyStopMonitor::Impl {
  Case c;
  ExtractOptions opt;
  double rate = 0.0;
  double next_check = 0.0;
  bool have_contacts = false;
  Trajectory meta;  // header, box, particles and the wall samples so far; no frames
  Groups groups;
  Observables base;
  LatestFrame source;
  std::unique_ptr<FrameContext> ctx;
  std::unique_ptr<FrameSeriesBuilder> builder;
  FrameSeries fs;
  SteadyWindow win;
  std::string disabled;  // why the monitor gave up (the run then goes to max_strain)
};

EarlyStopMonitor::EarlyStopMonitor(const Case& c, ExtractOptions options) : impl_(std::make_unique<Impl>()) {
  if (c.kind != CaseKind::shear)
    throw Error(fmt::format("Case '{}' is not a shear case; only shear runs stop early.", c.name));
  validate_options(options);
  impl_->c = c;
  impl_->opt = options;
  impl_->rate = strain_rate(c);
  impl_->next_check = c.shear.protocol.min_strain;
  impl_->have_contacts = c.shear.output.contacts;
  impl_->disabled = "The run has not begun.";
}

EarlyStopMonitor::~EarlyStopMonitor() = default;

void EarlyStopMonitor::begin(const TrajectoryHeader& header, const Box& box, const ParticleTable& particles) {
  Impl& m = *impl_;
  m.meta.header = header;
  m.meta.box = box;
  m.meta.particles = particles;
  try {
    m.base = begin_extract(m.meta, run_info(m.meta, m.c), kLabel, m.groups);
    m.base.run.source = kLabel;
    m.win.stage_start = m.opt.t_start ? *m.opt.t_start : m.base.run.preshear_time;
    m.win.end_reason = "end of trajectory";
    m.ctx = std::make_unique<FrameContext>(FrameContext{m.meta, m.source, m.base.run, m.opt, m.groups, kLabel,
                                                        m.base.run.diameter, m.base.run.lx, m.base.run.lz,
                                                        m.have_contacts});
    m.builder = std::make_unique<FrameSeriesBuilder>(*m.ctx, m.win.stage_start);
    m.disabled.clear();
  } catch (const Error& e) {
    m.disabled = fmt::format("The early stop could not start: {}", e.what());
  }
}

void EarlyStopMonitor::frame(const Frame& f, const ContactList* contacts) {
  Impl& m = *impl_;
  if (!m.disabled.empty()) return;
  m.source.set(f, contacts);
  try {
    m.builder->add(m.source.size() - 1, m.fs, m.win);
  } catch (const Error& e) {
    m.disabled = fmt::format("The early stop gave up at t = {} s: {}", f.time, e.what());
  }
  m.source.clear();
}

void EarlyStopMonitor::walls(const WallSample& w) { impl_->meta.walls.push_back(w); }

double EarlyStopMonitor::last_time() const {
  const auto& s = impl_->source;
  return s.size() == 0 ? kNaN : s.time(s.size() - 1);
}

Observables EarlyStopMonitor::observables() const {
  const Impl& m = *impl_;
  if (!m.disabled.empty()) throw Error(m.disabled);
  Observables o = m.base;
  o.window = m.win;
  const FrameContext ctx{m.meta, m.ctx->frames, o.run, m.opt, m.groups, kLabel, o.run.diameter,
                         o.run.lx, o.run.lz, m.have_contacts};
  finish_extract(ctx, m.fs, o);
  return o;
}

bool EarlyStopMonitor::stop() {
  Impl& m = *impl_;
  if (!m.disabled.empty()) {
    last_ = {};
    last_.unmet = {m.disabled};
    return false;
  }
  if (m.source.size() == 0) return false;
  const double strain = last_time() * m.rate;
  if (strain < m.next_check) return false;
  const double step = m.c.shear.protocol.check_interval_strain;
  while (m.next_check <= strain) m.next_check += step;
  try {
    last_ = decide_early_stop(observables(), m.c.shear.protocol, strain);
  } catch (const Error& e) {
    last_ = {};
    last_.strain = strain;
    last_.unmet = {e.what()};
  }
  return last_.stop;
}

std::string EarlyStopMonitor::reason() const { return last_.summary(); }

}  // namespace dembench::validation
