#pragma once
// Stage 3 of the force pass for YADE's law (rdem/contact_law_yade.hpp), and
// the two extra moves it needs: each contact's last normal in before the
// law, and its new normal out after. The rest of the pass (filter, gather,
// scatter) is the common law's; the four coefficient slots and the history
// slot carry YADE's meanings (coefficients(), the elastic shear force).
#include "force_stages.hpp"
#include "rdem/contact_law_yade.hpp"

namespace rdem::force {

// The block's last normals, apart from ContactBlock: a larger block slowed
// the default law's pass by a fifth (kernel benchmark, this machine).
struct PreviousNormals {
  alignas(64) double x[kLanes], y[kLanes], z[kLanes];
};
struct NoPreviousNormals {};

// Over whole groups of four (the padded lanes repeat the last contact).
[[gnu::always_inline]] inline void gather_normals(const PassData& d, std::int64_t k0, int lanes,
                                                  const ContactBlock& b, PreviousNormals& p) {
  for (int q = 0; q < lanes; ++q) {
    const int at = b.at[q];
    const bool was = was_touching(b, at);
    const ShearSpring& s = d.normal_prev[k0 + at];
    p.x[q] = was ? s.x : 0.0;
    p.y[q] = was ? s.y : 0.0;
    p.z[q] = was ? s.z : 0.0;
  }
}

[[gnu::always_inline]] inline void scatter_normals(const PassData& d, std::int64_t k0, int m,
                                                   const ContactBlock& b) {
  for (int q = 0; q < m; ++q) d.normal_prev[k0 + b.at[q]] = ShearSpring{b.nx[q], b.ny[q], b.nz[q], 0.0};
}

// The law over m packed contacts; returns the blow-up flag.
template <bool UpdateHistory, bool Record>
[[gnu::always_inline]] inline int yade_law_block(ContactBlock& b, const PreviousNormals& p, int m, double dt,
                                                 double blow) {
  int bad = 0;
  for (int q = 0; q < m; ++q) {
    const double r = std::sqrt(b.rsq[q]);
    const double radsum = b.ri[q] + b.rj[q];
    const double cimsum = b.cims[q];
    const double inv = 1.0 / (radsum * cimsum * r);
    const double rinv = radsum * cimsum * inv;
    const double reff = b.ri[q] * b.rj[q] * cimsum * r * inv;
    const double meff = radsum * r * inv;
    const double n[3] = {b.dx[q] * rinv, b.dy[q] * rinv, b.dz[q] * rinv};
    const double overlap = radsum - r;
    bad |= overlap > blow * reff ? 1 : 0;
    const double vr[3] = {b.vrx[q], b.vry[q], b.vrz[q]};
    const double wi[3] = {b.wix[q], b.wiy[q], b.wiz[q]};
    const double wj[3] = {b.wjx[q], b.wjy[q], b.wjz[q]};
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    double vt[3];
    yade_law::tangential_velocity(vr, n, wi, wj, b.ri[q], b.rj[q], overlap, vt);
    const law::HertzCoefficients coef{b.kn[q], b.kt[q], b.damp[q], b.ratio[q]};
    const yade_law::NormalForce nf = yade_law::normal(coef, reff, meff, overlap, vn);
    const double n_old[3] = {p.x[q], p.y[q], p.z[q]};
    double f[3] = {b.shx[q], b.shy[q], b.shz[q]};
    yade_law::rotate_shear_force(f, n_old, n, wi, wj, dt);
    double ft[3];
    yade_law::tangential(f, vt, dt, nf.ks, nf.cs, b.mu[q], nf.fn, ft);
    if constexpr (UpdateHistory) {
      b.shx[q] = f[0];
      b.shy[q] = f[1];
      b.shz[q] = f[2];
    }
    b.fx[q] = nf.fn * n[0] + ft[0];
    b.fy[q] = nf.fn * n[1] + ft[1];
    b.fz[q] = nf.fn * n[2] + ft[2];
    const double ci = law::contact_radius(b.ri[q], overlap);
    const double cj = law::contact_radius(b.rj[q], overlap);
    const double c0 = n[1] * ft[2] - n[2] * ft[1];
    const double c1 = n[2] * ft[0] - n[0] * ft[2];
    const double c2 = n[0] * ft[1] - n[1] * ft[0];
    b.tix[q] = -(ci * c0);
    b.tiy[q] = -(ci * c1);
    b.tiz[q] = -(ci * c2);
    b.tjx[q] = -(cj * c0);
    b.tjy[q] = -(cj * c1);
    b.tjz[q] = -(cj * c2);
    b.nx[q] = n[0];
    b.ny[q] = n[1];
    b.nz[q] = n[2];
    if constexpr (Record) {
      b.overlap[q] = overlap;
      b.fn[q] = nf.fn;
      b.ftx[q] = ft[0];
      b.fty[q] = ft[1];
      b.ftz[q] = ft[2];
    }
  }
  return bad;
}

}  // namespace rdem::force
