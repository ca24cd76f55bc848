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

// Contact force and torque, one line: the kick adds the body force, so a
// load is only ever summed from zero. The fourth lanes hold the
// integration's inverse mass and inertia (0 for both walls, which move as
// prescribed): the integration then streams three records and nothing
// else. A force pass that adds in place leaves them alone, since what it
// adds has a zero there; one that writes the loads whole writes them too.
struct alignas(64) Load {
  double fx, fy, fz, inv_mass;
  double tx, ty, tz, inv_inertia;
};

// The inverses again, for a force pass that writes each load whole without
// reading it first.
struct alignas(16) Inverse {
  double mass, inertia;
};

// A load before any contact adds to it; the inverses stay.
inline void clear_contacts(Load& l) {
  l.fx = 0.0;
  l.fy = 0.0;
  l.fz = 0.0;
  l.tx = 0.0;
  l.ty = 0.0;
  l.tz = 0.0;
}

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
