// Reads an impact off a two-body trajectory. The overlap is recomputed from
// the positions, so the contact time can be interpolated between frames and
// does not depend on how an engine lists its contacts.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/verification/impact.hpp"

namespace dembench::verification {

ImpactMeasurement measure_impact(const Trajectory& t) {
  if (t.particles.size() != 2 || t.frames.size() < 3)
    throw SchemaError(fmt::format(
        "Trajectory of case '{}' by {} has {} particles and {} frames; an impact needs 2 and at least 3.",
        t.header.case_name, t.header.engine, t.particles.size(), t.frames.size()));
  const double r_sum = t.particles.radius[0] + t.particles.radius[1];
  std::vector<double> overlap;
  overlap.reserve(t.frames.size());
  for (const auto& f : t.frames) overlap.push_back(r_sum - (f.position[1] - f.position[0]).norm());

  ImpactMeasurement m;
  m.max_overlap = *std::max_element(overlap.begin(), overlap.end());
  for (const auto& cl : t.contacts)
    for (const auto& fnorm : cl.force_normal) m.max_force = std::max(m.max_force, fnorm.norm());

  // Zero crossings of the overlap, interpolated linearly between frames.
  auto crossing = [&](std::size_t i) {  // overlap[i] and overlap[i+1] differ in sign
    const double t0 = t.frames[i].time, t1 = t.frames[i + 1].time;
    return t0 + (t1 - t0) * overlap[i] / (overlap[i] - overlap[i + 1]);
  };
  double start = -1, end = -1;
  for (std::size_t i = 0; i + 1 < overlap.size(); ++i) {
    if (start < 0 && overlap[i] <= 0 && overlap[i + 1] > 0) start = crossing(i);
    if (start >= 0 && overlap[i] > 0 && overlap[i + 1] <= 0) {
      end = crossing(i);
      break;
    }
  }
  m.separated = end >= 0;
  if (start >= 0 && end >= 0) m.contact_time = end - start;

  const auto& first = t.frames.front();
  const auto& last = t.frames.back();
  const double before = first.velocity[0].x() - first.velocity[1].x();
  const double after = last.velocity[0].x() - last.velocity[1].x();
  m.restitution = before != 0 ? -after / before : 0.0;
  m.v_a = last.velocity[0];
  m.w_a = last.angular_velocity[0];
  m.v_b = last.velocity[1];
  m.w_b = last.angular_velocity[1];
  for (std::size_t i = 0; i + 1 < t.frames.size() && i < t.contacts.size(); ++i)
    for (const auto& fnorm : t.contacts[i].force_normal)
      m.abs_normal_impulse += fnorm.norm() * (t.frames[i + 1].time - t.frames[i].time);
  m.tangential_impulse = t.particles.mass(0) * (last.velocity[0].y() - first.velocity[0].y());
  m.slip_after = m.v_a.y() - m.v_b.y() + t.particles.radius[0] * m.w_a.z() +
                 t.particles.radius[1] * m.w_b.z();
  return m;
}

}  // namespace dembench::verification
