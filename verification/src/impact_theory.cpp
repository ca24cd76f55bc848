// Hertz theory and rigid-body impact theory for one collision case. The
// rigid-body part is exact only while the contact slides throughout (the
// tangential impulse is then mu times the normal one whatever the force
// history), which is why the criteria apply it above sliding_ratio 1 only.
#include <cmath>
#include <numbers>

#include "dembench/verification/impact.hpp"

namespace dembench::verification {

ImpactTheory impact_theory(const Case& c) {
  const auto& col = c.collision;
  const Material& ma = c.materials.at(col.a.material);
  const Material& mb = c.materials.at(col.b.material);
  ImpactTheory t;
  t.b_fixed = col.b_is_wall;
  t.r_a = col.a.radius;
  t.r_b = col.b_is_wall ? col.wall_radius : col.b.radius;
  auto mass = [](double r, double rho) { return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r; };
  t.m_a = mass(t.r_a, ma.density);
  t.m_b = mass(t.r_b, mb.density);
  t.i_a = 0.4 * t.m_a * t.r_a * t.r_a;
  t.i_b = 0.4 * t.m_b * t.r_b * t.r_b;
  t.y_eff = effective_youngs(ma, mb, c.contact.stiffness_scale);
  t.r_eff = t.r_a * t.r_b / (t.r_a + t.r_b);
  // design §4: a frozen wall particle keeps its own mass in m*.
  t.m_eff = t.m_a * t.m_b / (t.m_a + t.m_b);
  t.mu = pair_friction(ma, mb);
  t.e = c.contact.restitution;
  const Vec3 vb = col.b_is_wall ? Vec3::Zero() : col.b.velocity;
  const Vec3 wb = col.b_is_wall ? Vec3::Zero() : col.b.angular_velocity;
  t.v_n0 = col.a.velocity.x() - vb.x();
  t.slip0 = col.a.velocity.y() - vb.y() + t.r_a * col.a.angular_velocity.z() + t.r_b * wb.z();

  // Hertz: delta_max, F_max, t_c of design §9 (Johnson 1985, §11.1).
  const double v = t.v_n0;
  t.delta_max = std::pow(15.0 * t.m_eff * v * v / (16.0 * t.y_eff * std::sqrt(t.r_eff)), 0.4);
  t.force_max = 4.0 / 3.0 * t.y_eff * std::sqrt(t.r_eff) * std::pow(t.delta_max, 1.5);
  t.contact_time = hertz_contact_time(t.m_eff, t.r_eff, t.y_eff, v);

  // Rigid-body impact with Coulomb friction (Maw et al. 1976; Chung & Ooi
  // 2011 eq. for gross sliding). A fixed body has no inverse mass or inertia.
  t.maw_scale = t.mu * (1.0 + t.e) * v;
  const double inv_m_b = t.b_fixed ? 0.0 : 1.0 / t.m_b;
  const double inv_i_b = t.b_fixed ? 0.0 : t.r_b * t.r_b / t.i_b;
  const double j_n = (1.0 + t.e) * v / (1.0 / t.m_a + inv_m_b);
  // Slip change per unit tangential impulse; (7/2)(1/m_a + 1/m_b) for solid spheres.
  const double slip_per_impulse = 1.0 / t.m_a + inv_m_b + t.r_a * t.r_a / t.i_a + inv_i_b;
  const double stop_impulse = std::abs(t.slip0) / slip_per_impulse;
  t.sliding_ratio = t.mu > 0 ? stop_impulse / (t.mu * j_n) : 0.0;
  const double sign = t.slip0 > 0 ? 1.0 : (t.slip0 < 0 ? -1.0 : 0.0);
  const double j_t = -sign * t.mu * j_n;  // on a, along y
  t.v_ay = col.a.velocity.y() + j_t / t.m_a;
  t.w_az = col.a.angular_velocity.z() + t.r_a * j_t / t.i_a;
  t.v_by = vb.y() - j_t * inv_m_b;
  t.w_bz = wb.z() + (t.b_fixed ? 0.0 : t.r_b * j_t / t.i_b);
  t.slip_after = t.slip0 + j_t * slip_per_impulse;
  return t;
}

}  // namespace dembench::verification
