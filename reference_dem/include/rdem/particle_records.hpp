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

// Kinematics, the contact inverse mass (0 for frozen bodies) and the body
// force in y, one line.
struct alignas(64) Motion {
  double vx, vy, vz, cim;
  double wx, wy, wz, body_fy;
};

// Force and torque accumulators, one line: the contact forces alone, which
// the force pass writes whole (the integration adds the body force, so no
// pass has to reset them). The fourth lanes are zero.
struct alignas(64) Load {
  double fx, fy, fz, pad0;
  double tx, ty, tz, pad1;
};

// The integration's inverse mass and inertia (0 for both walls, which move
// as prescribed): apart from Load, so that the force pass need not read a
// Load to write it.
struct alignas(16) Inverse {
  double mass, inertia;
};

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
static_assert(sizeof(Motion) == 64 && sizeof(Load) == 64 && sizeof(Inverse) == 16);

}  // namespace rdem
