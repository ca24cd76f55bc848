#pragma once
// A small, valid trajectory (a few particles of every kind, frames, contacts,
// wall samples) carrying a real case text: the trajectory seeds, and the
// starting point the structure-aware fuzzer perturbs.
#include <cstddef>
#include <string>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::fuzz {

inline Trajectory sample_trajectory(const Case& c, std::size_t frames, bool with_contacts) {
  Trajectory t;
  t.header.engine = "reference";
  t.header.engine_version = "fuzz";
  t.header.case_name = c.name;
  t.header.case_sha256 = c.sha256();
  t.header.case_text = c.source_text;
  t.box = Box{0.01, 0.005, true, true, 0.0, 0.006};
  const ParticleKind kinds[] = {ParticleKind::wall_bottom, ParticleKind::bed, ParticleKind::bed,
                                ParticleKind::intruder, ParticleKind::wall_top};
  auto& p = t.particles;
  p.material_names = {"glass", "steel"};
  for (std::size_t i = 0; i < std::size(kinds); ++i) {
    p.id.push_back(static_cast<std::int64_t>(i));
    p.kind.push_back(kinds[i]);
    p.radius.push_back(kinds[i] == ParticleKind::intruder ? 5e-4 : 2.5e-4);
    p.density.push_back(kinds[i] == ParticleKind::intruder ? 7800.0 : 2500.0);
    p.material.push_back(kinds[i] == ParticleKind::intruder ? 1 : 0);
  }
  const std::size_t n = p.size();
  for (std::size_t f = 0; f < frames; ++f) {
    Frame fr;
    fr.time = 0.01 * static_cast<double>(f);
    for (std::size_t i = 0; i < n; ++i) {
      const double y = 0.0012 * static_cast<double>(i) + 2.5e-4;
      fr.position.emplace_back(0.001 * static_cast<double>(i), y, 0.0025);
      fr.velocity.emplace_back(0.1 * y / 0.006, -1e-3 * static_cast<double>(f), 0.0);
      fr.angular_velocity.emplace_back(0.0, 0.0, 1.0);
    }
    t.frames.push_back(fr);
    if (with_contacts) {
      ContactList cl;
      cl.pair = {{0, 1}, {2, 3}};
      cl.overlap = {1e-6, 2e-6};
      cl.force_normal = {Vec3(0, 1e-3, 0), Vec3(0, 2e-3, 0)};
      cl.force_tangential = {Vec3(1e-4, 0, 0), Vec3::Zero()};
      t.contacts.push_back(cl);
    }
  }
  for (int k = 0; k < 4; ++k) {
    WallSample w;
    w.time = 0.005 * k;
    w.top_position = Vec3(0.0, 0.006, 0.0);
    w.top_force = Vec3(0.01, -0.5, 0.0);
    w.bottom_force = Vec3(-0.01, 0.5, 0.0);
    t.walls.push_back(w);
  }
  t.timing = Timing{100, 1e-5, 0.1, 0.01, 1, 1};
  return t;
}

}  // namespace dembench::fuzz
