// Judging measured impacts against the suite's criteria (criteria.toml).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/verification/suite.hpp"


namespace dembench::verification {

bool SuiteResult::all_pass() const {
  for (const auto& c : checks)
    if (!c.pass) return false;
  return true;
}

const JobResult* SuiteResult::find(const std::string& engine, int test, const std::string& job) const {
  for (const auto& j : jobs)
    if (j.engine == engine && j.test == test && j.job == job) return &j;
  return nullptr;
}

namespace {

struct Value {
  double measured = 0, theory = 0;
};

// Measured and theory value of a quantity for one job; nullopt when it does
// not apply (e.g. no reference run to compare with).
std::optional<Value> value_of(const std::string& quantity, const JobResult& j, const JobResult* ref) {
  const auto& m = j.measured;
  const auto& t = j.theory;
  if (quantity == "max_overlap") return Value{m.max_overlap, t.delta_max};
  if (quantity == "max_force") return Value{m.max_force, t.force_max};
  if (quantity == "contact_time") return Value{m.contact_time, t.contact_time};
  if (quantity == "restitution") return Value{m.restitution, t.e};
  if (quantity == "tangential_velocity") return Value{m.v_a.y(), t.v_ay};
  if (quantity == "spin") return Value{t.r_a * m.w_a.z(), t.r_a * t.w_az};
  if (quantity == "coulomb_impulse_ratio")
    return Value{std::abs(m.tangential_impulse) / (t.mu * m.abs_normal_impulse), 1.0};
  if (ref == nullptr) return std::nullopt;
  if (quantity == "contact_time_ratio_to_reference")
    return Value{m.contact_time / t.contact_time, ref->measured.contact_time / t.contact_time};
  if (quantity == "tangential_velocity_vs_reference") return Value{m.v_a.y(), ref->measured.v_a.y()};
  if (quantity == "spin_vs_reference") return Value{t.r_a * m.w_a.z(), t.r_a * ref->measured.w_a.z()};
  return std::nullopt;
}

bool applies(const Criterion& c, const ImpactTheory& t) {
  if (c.applies == "sliding") return t.mu > 0 && t.sliding_ratio >= kSlidingMargin;
  if (c.applies == "sticking") return t.mu > 0 && t.sliding_ratio < 1.0;
  return true;
}

}  // namespace

std::vector<CheckRow> judge(const Suite& suite, const SuiteResult& results) {
  // *_vs_reference criteria compare with the engine that declares itself the baseline.
  const std::string& baseline = results.baseline;
  std::vector<CheckRow> rows;
  for (const auto& j : results.jobs)
    for (const auto& c : suite.criteria) {
      if (std::find(c.tests.begin(), c.tests.end(), j.test) == c.tests.end() || !applies(c, j.theory)) continue;
      const bool vs_reference = c.quantity.find("reference") != std::string::npos;
      const JobResult* ref = nullptr;
      if (vs_reference) {
        if (j.engine == baseline) continue;
        ref = results.find(baseline, j.test, j.job);
        if (ref == nullptr) continue;
      }
      const auto v = value_of(c.quantity, j, ref);
      if (!v) continue;
      CheckRow row;
      row.engine = j.engine;
      row.test = j.test;
      row.job = j.job;
      row.criterion = c.name;
      row.quantity = c.quantity;
      row.measured = v->measured;
      row.theory = v->theory;
      const double scale = c.error == "maw" ? j.theory.maw_scale : std::abs(v->theory);
      row.error = scale > 0 ? (v->measured - v->theory) / scale : (v->measured - v->theory);
      const std::string& whose = results.law.empty() ? j.engine : results.law;
      row.tolerance = c.tolerance_for(whose);
      row.pass = std::isfinite(row.error) && std::abs(row.error) <= row.tolerance;
      row.note = c.note_for(whose);
      rows.push_back(std::move(row));
    }
  return rows;
}

}  // namespace dembench::verification
