#pragma once
// YADE 2023.02a's Hertz-Mindlin law (Ip2_FrictMat_FrictMat_MindlinPhys with
// Law2_ScGeom_MindlinPhys_Mindlin and Ig2_Sphere_Sphere_ScGeom, as Debian
// installs them), written in reference_dem's frame (n from j to i, forces on
// i) as small pieces, each tested against its formula (docs/contact_laws.md).
// The torque is the common law's (law::contact_torque, contact radii as
// lever arms) and is not repeated.
#include <cmath>

#include "rdem/contact_law.hpp"

namespace rdem::yade_law {

// Thornton et al. (2013), Eqs. (B6)-(B7): the damping ratio that YADE takes
// for a restitution e (0 for e = 1).
inline double thornton_damping_ratio(double e) {
  if (e == 1.0) return 0.0;
  constexpr double h[10] = {-6.918798, -16.41105, 146.8049,  -796.4559, 2928.711,
                            -7206.864, 11494.29,  -11342.18, 6276.757,  -1489.915};
  double s = h[9];
  for (int k = 8; k >= 0; --k) s = h[k] + e * s;
  const double alpha = e * s;
  return std::sqrt(1.0 / (1.0 - (1.0 + e) * (1.0 + e) * std::exp(alpha)) - 1.0);
}

// Per material pair, in the four slots of law::HertzCoefficients:
// kn = (4/3) Y* (kno = kn sqrt(R*)), kt = 8 G* (kso = kt sqrt(R*); the
// installed Ip2 builds G* from (2 - nu)/G of each side, which is design §4's
// G*), damp_n = beta_n and ratio_t = beta_s, both Thornton's ratio of e.
inline law::HertzCoefficients coefficients(double y_eff, double g_eff, double restitution) {
  const double beta = thornton_damping_ratio(restitution);
  return {(4.0 / 3.0) * y_eff, 8.0 * g_eff, beta, beta};
}

// ScGeom::getIncidentVel with avoidGranularRatcheting (the installed Ig2's
// default), tangential part: the full radii as lever arms, and the relative
// translation scaled by alpha = (r_i + r_j)/(r_i + r_j - delta), measured on
// YADE 2023.02a to 3e-14:
//   v_t = alpha (v_r - (v_r.n) n) - (r_i w_i + r_j w_j) x n,  v_r = v_i - v_j.
// The normal part, which the damping uses, is v_r.n unscaled.
inline void tangential_velocity(const double* vr, const double* n, const double* wi, const double* wj,
                                double ri, double rj, double overlap, double* vt) {
  const double alpha = (ri + rj) / (ri + rj - overlap);
  const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double w0 = ri * wi[0] + rj * wj[0];
  const double w1 = ri * wi[1] + rj * wj[1];
  const double w2 = ri * wi[2] + rj * wj[2];
  vt[0] = alpha * (vr[0] - vn * n[0]) - (w1 * n[2] - w2 * n[1]);
  vt[1] = alpha * (vr[1] - vn * n[1]) - (w2 * n[0] - w0 * n[2]);
  vt[2] = alpha * (vr[2] - vn * n[2]) - (w0 * n[1] - w1 * n[0]);
}

struct NormalForce {
  double fn;    // along n, on i; clamped at zero (never attractive)
  double ks;    // tangential stiffness kso sqrt(delta)
  double cs;    // tangential damping 2 beta_s sqrt(m* ks)
  bool clamped; // the viscous term would have made it attractive
};

// F_n = kno delta^1.5 - c_n v_n with c_n = 2 beta_n sqrt(m* (3/2) kno sqrt(delta)),
// set to zero where it would be negative. vn = (v_i - v_j).n, negative while
// approaching.
inline NormalForce normal(const law::HertzCoefficients& c, double r_eff, double m_eff,
                          double overlap, double vn) {
  const double sqrt_reff = std::sqrt(r_eff);
  const double sqrt_overlap = std::sqrt(overlap);
  const double kno = c.kn * sqrt_reff;
  const double kn_tangent = 1.5 * kno * sqrt_overlap;
  const double ks = c.kt * sqrt_reff * sqrt_overlap;
  const double cn = 2.0 * std::sqrt(m_eff * kn_tangent) * c.damp_n;
  const double cs = 2.0 * std::sqrt(m_eff * ks) * c.ratio_t;
  const double f = kno * overlap * sqrt_overlap - cn * vn;
  return {f < 0.0 ? 0.0 : f, ks, cs, f < 0.0};
}

// ScGeom::rotate: the stored shear force follows the contact plane, turned
// by n_old x n and by half a step of the pair's mean spin about n_old. Both
// are small-angle updates (F -= F x axis), not rotations; YADE never projects
// F back onto the plane. A fresh contact passes f = 0.
inline void rotate_shear_force(double* f, const double* n_old, const double* n, const double* wi,
                               const double* wj, double dt) {
  const double a0 = n_old[1] * n[2] - n_old[2] * n[1];
  const double a1 = n_old[2] * n[0] - n_old[0] * n[2];
  const double a2 = n_old[0] * n[1] - n_old[1] * n[0];
  double g0 = f[0] - (f[1] * a2 - f[2] * a1);
  double g1 = f[1] - (f[2] * a0 - f[0] * a2);
  double g2 = f[2] - (f[0] * a1 - f[1] * a0);
  const double angle = 0.5 * dt *
                       (n_old[0] * (wi[0] + wj[0]) + n_old[1] * (wi[1] + wj[1]) +
                        n_old[2] * (wi[2] + wj[2]));
  const double t0 = angle * n_old[0], t1 = angle * n_old[1], t2 = angle * n_old[2];
  f[0] = g0 - (g1 * t2 - g2 * t1);
  f[1] = g1 - (g2 * t0 - g0 * t2);
  f[2] = g2 - (g0 * t1 - g1 * t0);
}

// The incremental elastic shear force on i, updated in place:
// F += -ks v_t dt, then Coulomb's cap at mu F_n by rescaling F (no damping
// while sliding); while sticking the force is F - cs v_t. Returns true if
// sliding. Both outcomes are computed and one selected, so the loop has no
// branch.
inline bool tangential(double* f, const double* vt, double dt, double ks, double cs, double mu,
                       double fn, double* ft) {
  f[0] -= ks * vt[0] * dt;
  f[1] -= ks * vt[1] * dt;
  f[2] -= ks * vt[2] * dt;
  const double f2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  const double max_fs = fn * mu;
  const bool sliding = f2 > max_fs * max_fs;
  const double ratio = max_fs / std::sqrt(f2);  // inf or NaN only where not selected
  for (int q = 0; q < 3; ++q) {
    const double capped = f[q] * ratio;
    ft[q] = sliding ? capped : f[q] - cs * vt[q];
    f[q] = sliding ? capped : f[q];
  }
  return sliding;
}

}  // namespace rdem::yade_law
