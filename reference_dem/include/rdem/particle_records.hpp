#pragma once
// Packed per-particle records. The force pass reads two records per
// neighbour and writes one, so a neighbour costs three cache lines instead
// of one per field: the layout, not the arithmetic, set the speed of the
// old structure-of-arrays kernel.
namespace rdem {

// Geometry: what the neighbour search and the overlap test need.
struct alignas(32) PosRad {
  double x, y, z, r;
};

// Kinematics plus the contact inverse mass (0 for frozen bodies), one line.
struct alignas(64) Motion {
  double vx, vy, vz, cim;
  double wx, wy, wz, pad;
};

// Force and torque accumulators, one line; the pads stay zero.
struct alignas(64) Load {
  double fx, fy, fz, pad0;
  double tx, ty, tz, pad1;
};

// A particle's load before any contact adds to it: its body force in y.
inline Load body_load(double fy) { return Load{0.0, fy, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}; }

inline void accumulate(Load& to, const Load& from) {
  to.fx += from.fx;
  to.fy += from.fy;
  to.fz += from.fz;
  to.tx += from.tx;
  to.ty += from.ty;
  to.tz += from.tz;
}

// The neighbour search reads PosRad as strided doubles.
static_assert(sizeof(PosRad) == 4 * sizeof(double));
static_assert(sizeof(Motion) == 64 && sizeof(Load) == 64);

}  // namespace rdem
