#pragma once
// From the common law's restitution e (design §4) to what LAMMPS 29Sep2021's
// `pair_style granular` takes, for `hertz/material` with `damping tsuji`
// and `tangential mindlin`.
//
// LAMMPS (pair_granular.cpp, its documentation's tsuji formula) turns the
// damping argument e_in into alpha(e_in) = 1.2728 - 4.2783 e_in + 11.087 e_in^2
// - 22.348 e_in^3 + 27.467 e_in^4 - 18.022 e_in^5 + 4.8218 e_in^6 and damps
// with eta_n = alpha sqrt(m* k_n), k_n = (4/3) Y* sqrt(R* delta). Design §4's
// gamma_n = 2 sqrt(5/6) (-beta) sqrt(S_n m*), S_n = 2 Y* sqrt(R* delta), is the
// same force when alpha = -sqrt(5) beta(e), beta = ln e / sqrt(ln^2 e + pi^2).
// Tsuji's polynomial is a fit, so alpha(e) != -sqrt(5) beta(e) (e_in = 0.5
// rebounds at 0.616): the adapter passes the e_in that solves
// alpha(e_in) = -sqrt(5) beta(e), found by bisection (alpha falls
// monotonically on [0, 1]).
//
// The tangential damping of `mindlin` is xgamma_t times the normal one;
// design §4's gamma_t / gamma_n = sqrt(S_t / S_n) = 2 sqrt(G* / Y*).
namespace dembench::lammps {

// LAMMPS's Tsuji polynomial alpha(e_in).
double tsuji_alpha(double e_in);

// The damping ratio design §4 asks for: -sqrt(5) beta(e); 0 at e = 1.
double design_alpha(double e);

// The damping argument that makes LAMMPS damp as design §4 does at `e`.
// Throws EngineError for e outside the range alpha can reach: e below
// kMinRestitution (alpha(0) = 1.2728 is the most damping it has) or between
// kMaxRestitution and 1 (alpha(1) = 3e-4 is the least). e = 1 is not asked
// here: the deck switches damping off (`damping velocity` 0) instead.
double tsuji_input(double e);

// The smallest and largest e < 1 tsuji_input accepts.
double min_restitution();
double max_restitution();

// The ratio of the tangential to the normal damping coefficient (mindlin's
// xgamma_t) for a pair with effective moduli Y* and G*: 2 sqrt(G* / Y*).
double tangential_damping_ratio(double youngs_eff, double shear_eff);

// The single Young's modulus and Poisson ratio whose self-pair LAMMPS mixes
// into exactly (Y*, G*) of a pair (hertz/material mixes a pair_coeff's one
// E and nu as if both spheres had them): nu from G*/Y* = (1-nu)/(2(2-nu)),
// E = 2 (1 - nu^2) Y*. For two equal materials these are that material's.
struct EquivalentMaterial {
  double youngs = 0.0;
  double poisson = 0.0;
};
EquivalentMaterial equivalent_material(double youngs_eff, double shear_eff);

}  // namespace dembench::lammps
