#pragma once
// The common contact law (design §4), written as the small pieces LIGGGHTS
// composes (normal_model_hertz.h, tangential_model_history.h,
// surface_model_default.h). Each piece is inline so the force kernel is one
// loop the compiler can see through; each is unit-tested on its own.
#include <cmath>

namespace rdem::law {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kSqrtFiveSixths = 0.91287092917527685576;

// Y* = 1/((1-nu_i^2)/E_i + (1-nu_j^2)/E_j)
inline double effective_youngs(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / e_i + (1.0 - nu_j * nu_j) / e_j);
}

// G* = 1/(2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j)
inline double effective_shear(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / (2.0 * (2.0 - nu_i) * (1.0 + nu_i) / e_i + 2.0 * (2.0 - nu_j) * (1.0 + nu_j) / e_j);
}

// beta = ln e / sqrt(ln^2 e + pi^2); 0 for e = 1, negative below.
inline double damping_beta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + kPi * kPi);
}

inline double effective_radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }

// LIGGGHTS (pair_gran_base.h): a frozen partner contributes no inertia, so
// m* is the free body's own mass. (design §4 says the opposite; the source wins.)
inline double effective_mass(double m_i, double m_j, bool frozen_i, bool frozen_j) {
  if (frozen_j) return m_i;
  if (frozen_i) return m_j;
  return m_i * m_j / (m_i + m_j);
}

// The same rule in the form the force kernel uses: frozen bodies carry an
// inverse mass of zero, so m* = 1/(1/m_i + 1/m_j) needs no branch.
inline double effective_mass_from_inverse(double inv_m_i, double inv_m_j) {
  return 1.0 / (inv_m_i + inv_m_j);
}

// Contact radii used as lever arms (surface_model_default.h).
inline double contact_radius(double r, double overlap) { return r - 0.5 * overlap; }

struct NormalForce {
  double fn;       // scalar along n, positive = repulsive; not clamped at zero
  double kn;       // (4/3) Y* sqrt(R* delta)
  double gamma_n;  // -2 sqrt(5/6) beta sqrt(S_n m*)
  double kt;       // S_t = 8 G* sqrt(R* delta), needed by the tangential part
  double gamma_t;  // -2 sqrt(5/6) beta sqrt(S_t m*)
};

// vn = (v_i - v_j) . n, negative while approaching.
inline NormalForce hertz_normal(double y_eff, double g_eff, double beta, double r_eff,
                                double m_eff, double overlap, double vn) {
  const double sqrtval = std::sqrt(r_eff * overlap);
  const double sn = 2.0 * y_eff * sqrtval;
  const double st = 8.0 * g_eff * sqrtval;
  NormalForce f{};
  f.kn = (4.0 / 3.0) * y_eff * sqrtval;
  f.kt = st;
  f.gamma_n = -2.0 * kSqrtFiveSixths * beta * std::sqrt(sn * m_eff);
  f.gamma_t = -2.0 * kSqrtFiveSixths * beta * std::sqrt(st * m_eff);
  f.fn = f.kn * overlap - f.gamma_n * vn;
  return f;
}

// Per material pair constants of hertz_normal, so the kernel evaluates the
// same law with one square root fewer.
struct HertzCoefficients {
  double kn;       // (4/3) Y*
  double kt;       // 8 G*
  double damp_n;   // -2 sqrt(5/6) beta sqrt(2 Y*): gamma_n = damp_n sqrt(sqrt(R* delta) m*)
  double ratio_t;  // gamma_t / gamma_n = sqrt(S_t / S_n) = sqrt(4 G* / Y*)
};
inline HertzCoefficients hertz_coefficients(double y_eff, double g_eff, double beta) {
  return {(4.0 / 3.0) * y_eff, 8.0 * g_eff, -2.0 * kSqrtFiveSixths * beta * std::sqrt(2.0 * y_eff),
          std::sqrt(4.0 * g_eff / y_eff)};
}
inline NormalForce hertz_normal(const HertzCoefficients& c, double r_eff, double m_eff,
                                double overlap, double vn) {
  const double sqrtval = std::sqrt(r_eff * overlap);
  NormalForce f{};
  f.kn = c.kn * sqrtval;
  f.kt = c.kt * sqrtval;
  f.gamma_n = c.damp_n * std::sqrt(sqrtval * m_eff);
  f.gamma_t = c.ratio_t * f.gamma_n;
  f.fn = f.kn * overlap - f.gamma_n * vn;
  return f;
}

// Tangential history spring, updated in place (tangential_model_history.h):
// shear += vt dt, projected onto the tangent plane; F_t = -kt shear - gt vt,
// capped at mu |fn| by rescaling the spring (no damping while sliding).
// n and vt are 3-arrays; ft receives the force on i. Returns true if sliding.
// Both outcomes are computed and one is selected, with the same operations
// as the branch in LIGGGHTS: the force pass then has no branch and vectorises.
inline bool tangential_history(double* shear, const double* n, const double* vt, double dt,
                               double kt, double gamma_t, double mu, double fn,
                               bool update_history, double* ft) {
  if (update_history) {
    shear[0] += vt[0] * dt;
    shear[1] += vt[1] * dt;
    shear[2] += vt[2] * dt;
    const double rsht = shear[0] * n[0] + shear[1] * n[1] + shear[2] * n[2];
    shear[0] -= rsht * n[0];
    shear[1] -= rsht * n[1];
    shear[2] -= rsht * n[2];
  }
  const double shr2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
  const double ft_friction = mu * std::fabs(fn);
  // |kt shear| > mu |fn|, compared squared: the root matters only when sliding
  // (when shr2 = 0 the ratio is inf or NaN and is not selected).
  const bool sliding = kt * kt * shr2 > ft_friction * ft_friction;
  const double ratio = ft_friction / (kt * std::sqrt(shr2));
  for (int q = 0; q < 3; ++q) {
    const double spring = -kt * shear[q];
    const double capped = spring * ratio;
    const double sticking = spring - gamma_t * vt[q];
    const double slipped = -capped / kt;  // evaluated unconditionally: a select, not a branch
    ft[q] = sliding ? capped : sticking;
    if (update_history) shear[q] = sliding ? slipped : shear[q];
  }
  return sliding;
}

// Relative velocity at the contact, tangential part (surface_model_default.h):
// v_t = (v_i - v_j) - ((v_i - v_j).n) n - (c_i w_i + c_j w_j) x n.
inline void contact_tangential_velocity(const double* vr, const double* n, const double* wi,
                                        const double* wj, double ci, double cj, double* vt,
                                        double* vn_out) {
  const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double w0 = ci * wi[0] + cj * wj[0];
  const double w1 = ci * wi[1] + cj * wj[1];
  const double w2 = ci * wi[2] + cj * wj[2];
  // (w x n)
  const double c0 = w1 * n[2] - w2 * n[1];
  const double c1 = w2 * n[0] - w0 * n[2];
  const double c2 = w0 * n[1] - w1 * n[0];
  vt[0] = vr[0] - vn * n[0] - c0;
  vt[1] = vr[1] - vn * n[1] - c1;
  vt[2] = vr[2] - vn * n[2] - c2;
  *vn_out = vn;
}

// Torque on a body with lever arm c: -c n x F_t (same sign for i and j,
// because n and F_t both flip).
inline void contact_torque(double c, const double* n, const double* ft, double* torque) {
  torque[0] = -c * (n[1] * ft[2] - n[2] * ft[1]);
  torque[1] = -c * (n[2] * ft[0] - n[0] * ft[2]);
  torque[2] = -c * (n[0] * ft[1] - n[1] * ft[0]);
}

}  // namespace rdem::law
