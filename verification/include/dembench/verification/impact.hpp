#pragma once
// One impact of the Chung & Ooi (2011) tests: what theory predicts for a
// collision case, and what an engine's trajectory shows. Conventions (those
// of make_collision_state): body a at the origin, body b on +x, so the normal
// is x, the tangential direction y and spins are about z. The slip of the
// contact point of a relative to b is s = v_ay - v_by + R_a w_az + R_b w_bz.
#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::verification {

struct ImpactTheory {
  // Pair properties (design §4 mixing rules; a wall is a fixed body).
  double y_eff = 0, r_eff = 0, m_eff = 0, mu = 0, e = 0;
  double m_a = 0, m_b = 0, i_a = 0, i_b = 0, r_a = 0, r_b = 0;
  bool b_fixed = false;
  double v_n0 = 0;    // approach speed along the normal, > 0
  double slip0 = 0;   // initial slip of the contact point, m/s
  // Hertz (design §9); exact for e = 1 only.
  double delta_max = 0, force_max = 0, contact_time = 0;
  // Maw et al.'s scale of tangential effects: mu (1 + e) v_n0.
  double maw_scale = 0;
  // |slip0| / ((7/2) mu (1 + e) v_n0): above 1 the contact slides throughout
  // and rigid-body impact theory with a tangential impulse mu J_n is exact.
  double sliding_ratio = 0;
  // Post-impact values that rigid-body theory predicts under gross sliding.
  double v_ay = 0, w_az = 0, v_by = 0, w_bz = 0, slip_after = 0;
};

ImpactTheory impact_theory(const Case& c);

struct ImpactMeasurement {
  double restitution = 0;   // -(v_a - v_b)_x after / before
  double max_overlap = 0;   // m, from the positions of the frames
  double max_force = 0;     // N, largest |normal force| in the contact lists
  double contact_time = 0;  // s, between the zero crossings of the overlap (interpolated)
  Vec3 v_a = Vec3::Zero(), w_a = Vec3::Zero(), v_b = Vec3::Zero(), w_b = Vec3::Zero();  // after
  double slip_after = 0;    // m/s, same definition as ImpactTheory::slip0
  // Integral of |F_n| over the contact (from the contact lists) and the
  // tangential impulse on a (its momentum change along y): Coulomb sliding
  // means the second is mu times the first, whatever the normal force does.
  double abs_normal_impulse = 0;  // N s
  double tangential_impulse = 0;  // N s
  bool separated = false;   // the bodies were apart again in the last frame
};

// Reads the two-body trajectory of a collision case (an output frame every
// step or every few steps: the contact time is interpolated between frames).
ImpactMeasurement measure_impact(const Trajectory& t);

}  // namespace dembench::verification
