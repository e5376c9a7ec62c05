#pragma once
// The per-bead pieces of a velocity-Verlet step (Verlet 1967; Allen & Tildesley, "Computer
// Simulation of Liquids", 2nd ed., eq. 3.11): the opening half kick and the drift, and the
// closing half kick with what it finds for observe() and for the next step's move check.
// They are shared by the stage functions (World::integrate_positions, integrate_velocities)
// and the pipelined sweep (World::run_stages_of_step), so each bead gets the same operations
// in the same order, and the same bits, whichever path runs it.
#include "contact/Lanes.hpp"  // TUMBLE_INLINE
#include "engine/BeadSkins.hpp"
#include "engine/BeadState.hpp"
#include "engine/LargestMoves.hpp"
#include "engine/PackedPosition.hpp"
#include "engine/WorldSettings.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace tumble {

// Half a step of velocity Verlet's kick, v += F/m h and w += T/I h (h = dt/2, s), through raw
// pointers: the compiler then keeps them in registers instead of reloading each vector's data
// pointer after every store.
struct HalfKick {
  Eigen::Vector3d* v;
  Eigen::Vector3d* w;
  const Eigen::Vector3d* force;
  const Eigen::Vector3d* torque;
  const double* inv_mass;
  const double* inv_inertia;
  double h;
  HalfKick(BeadState& b, double h_s)
      : v(b.v.data()), w(b.w.data()), force(b.force.data()), torque(b.torque.data()), inv_mass(b.inv_mass.data()),
        inv_inertia(b.inv_inertia.data()), h(h_s) {}
  TUMBLE_INLINE void operator()(std::size_t i) const {
    v[i] += force[i] * (inv_mass[i] * h);
    w[i] += torque[i] * (inv_inertia[i] * h);
  }
};

// The opening half kick and the drift of bead i, x += v dt, then the force stage's copy of its
// centre and radius (when centres is set), while its lines are in the cache: the kick has used
// the force and torque, which start again from zero.
struct Drift {
  HalfKick kick;
  Eigen::Vector3d* x;
  const double* radius;
  Eigen::Vector3d* force;
  Eigen::Vector3d* torque;
  PackedPosition* centres;  // nullptr: no copy
  double dt;                // s
  Drift(BeadState& b, double dt_s, PackedPosition* centres_out)
      : kick(b, 0.5 * dt_s), x(b.x.data()), radius(b.radius.data()), force(b.force.data()), torque(b.torque.data()),
        centres(centres_out), dt(dt_s) {}
  TUMBLE_INLINE void operator()(std::size_t i) const {
    kick(i);
    x[i] += kick.v[i] * dt;
    if (!centres) return;
    centres[i] = {x[i].x(), x[i].y(), x[i].z(), radius[i]};
    force[i].setZero();
    torque[i].setZero();
  }
};

// The rebuild rule's measure for bead i (engine/LargestMoves.hpp): its move since the list
// build, in the move frame against its own skin (per-bead skins), or squared (one skin).
struct MoveMeasure {
  const Eigen::Vector3d* at_build;  // the centres at the last list build, m
  const double* skin;               // per-bead skins, m; nullptr: one skin for all
  MoveFrame frame;                  // where the drum is when the move is checked
  TUMBLE_INLINE void add(std::size_t i, const Eigen::Vector3d& x, LargestMoves& moves) const {
    if (skin)
      moves.add_excess(frame.move(x, at_build[i]) - skin[i]);
    else
      moves.add((x - at_build[i]).squaredNorm());
  }
};

// Whether a bead is more than one diameter outside the containment cylinder (it left the drum).
inline bool outside_containment(const Containment& box, const Eigen::Vector3d& x, double radius) {
  const double margin = 2 * radius;
  const double limit = box.radius_m + margin;
  return x.x() * x.x() + x.y() * x.y() > limit * limit || std::abs(x.z()) > box.half_depth_m + margin;
}

// What the closing kicks find for observe(): the first bead with a non-finite state and
// whether any bead left the drum.
struct VelocityChecks {
  std::int64_t first_non_finite = std::numeric_limits<std::int64_t>::max();  // bead index
  bool any_outside = false;
  void merge(const VelocityChecks& o) {
    first_non_finite = std::min(first_non_finite, o.first_non_finite);
    any_outside = any_outside || o.any_outside;
  }
};

// The closing half kick of bead i, its checks, and the next step's move check: the centre that
// the next step's Drift will give it (the same operations on the same values: x + (v + F/m h)
// dt) against its build position. So a step knows before its drift whether it must build its
// lists, and its drift can run bead by bead ahead of its force stage (World::run_stages_of_step).
struct ClosingKick {
  HalfKick kick;
  const Eigen::Vector3d* x;
  const double* radius;
  Containment box;
  double dt;           // s, of the next step
  bool predict;        // the next move check is found (the lists have build positions)
  MoveMeasure next;    // ... against these
  TUMBLE_INLINE void operator()(std::size_t i, VelocityChecks& checks, LargestMoves& next_moves) const {
    kick(i);
    const Eigen::Vector3d& v = kick.v[i];
    const Eigen::Vector3d& w = kick.w[i];
    // a - a is 0 for a finite a and NaN otherwise: one test for the nine values, no branch.
    const double probe = ((x[i] - x[i]) + (v - v) + (w - w)).sum();
    if (std::isnan(probe)) checks.first_non_finite = std::min<std::int64_t>(checks.first_non_finite, i);
    if (box.radius_m > 0 && outside_containment(box, x[i], radius[i])) checks.any_outside = true;
    if (!predict) return;
    const Eigen::Vector3d v_next = v + kick.force[i] * (kick.inv_mass[i] * kick.h);
    const Eigen::Vector3d x_next = x[i] + v_next * dt;
    next.add(i, x_next, next_moves);
  }
};

}  // namespace tumble
