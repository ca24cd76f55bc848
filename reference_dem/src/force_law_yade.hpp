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

// Over whole groups of four (the padded lanes repeat the last contact);
// after the gather, which found each contact's place in normal_in.
[[gnu::always_inline]] inline void gather_normals(const PassData& d, int lanes, const ContactBlock& b,
                                                  PreviousNormals& p) {
  for (int q = 0; q < lanes; ++q) {
    const bool was = was_touching(b, b.at[q]);
    const ShearSpring& s = d.normal_in[b.from[q]];
    p.x[q] = was ? s.x : 0.0;
    p.y[q] = was ? s.y : 0.0;
    p.z[q] = was ? s.z : 0.0;
  }
}

// Every contact's normal goes out, as its spring does: the new one, or
// without a history update the last one (zero for a new contact).
template <bool UpdateHistory>
[[gnu::always_inline]] inline void scatter_normals(const PassData& d, int m, std::int64_t out,
                                                   const ContactBlock& b, const PreviousNormals& p) {
  for (int q = 0; q < m; ++q)
    d.normal_out[out + q] = UpdateHistory ? ShearSpring{b.nx[q], b.ny[q], b.nz[q], 0.0}
                                          : ShearSpring{p.x[q], p.y[q], p.z[q], 0.0};
}

// The law over m packed contacts; returns the blow-up flag.
template <bool UpdateHistory, bool Record>
[[gnu::always_inline]] inline int yade_law_block(ContactBlock& b, const PreviousNormals& p, int m, double dt,
                                                 double blow) {
  int bad = 0;
  for (int q = 0; q < m; ++q) {
    const ContactGeometry g = contact_geometry(b, q);
    bad |= g.overlap > blow * g.reff ? 1 : 0;
    const double vr[3] = {b.vrx[q], b.vry[q], b.vrz[q]};
    const double wi[3] = {b.wix[q], b.wiy[q], b.wiz[q]};
    const double wj[3] = {b.wjx[q], b.wjy[q], b.wjz[q]};
    const double vn = vr[0] * g.n[0] + vr[1] * g.n[1] + vr[2] * g.n[2];
    double vt[3];
    yade_law::tangential_velocity(vr, g.n, wi, wj, b.ri[q], b.rj[q], g.overlap, vt);
    const law::HertzCoefficients coef{b.kn[q], b.kt[q], b.damp[q], b.ratio[q]};
    const yade_law::NormalForce nf = yade_law::normal(coef, g.reff, g.meff, g.overlap, vn);
    const double n_old[3] = {p.x[q], p.y[q], p.z[q]};
    double f[3] = {b.shx[q], b.shy[q], b.shz[q]};
    yade_law::rotate_shear_force(f, n_old, g.n, wi, wj, dt);
    double ft[3];
    yade_law::tangential(f, vt, dt, nf.ks, nf.cs, b.mu[q], nf.fn, ft);
    if constexpr (UpdateHistory) {
      b.shx[q] = f[0];
      b.shy[q] = f[1];
      b.shz[q] = f[2];
    }
    // The new normal is kept for the next step's turn of the force.
    store_contact<Record, true>(b, q, g, nf.fn, ft, law::contact_radius(b.ri[q], g.overlap),
                                law::contact_radius(b.rj[q], g.overlap));
  }
  return bad;
}

}  // namespace rdem::force
