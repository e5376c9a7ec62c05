#pragma once
// Settings of a simulated world, with units. Scenes fill them; the World validates them once.
#include "contact/ContactModel.hpp"
#include "engine/BeadSkins.hpp"
#include "engine/BulletContactFinder.hpp"

#include <Eigen/Core>

#include <string>

namespace tumble {

// Where beads must stay. A bead whose centre is further than one diameter outside this
// cylinder (axis z, centred on the origin) has left the drum: it is counted and removed.
struct Containment {
  double radius_m = 0;      // m, 0 = no check
  double half_depth_m = 0;  // m
};

struct WorldSettings {
  double time_step_s = 0;                                   // s, > 0
  Eigen::Vector3d gravity_m_s2{0.0, -9.81, 0.0};            // m/s^2
  ContactModel model;                                       // the slots of the contact law
  ContactFinderSettings finder;                             // skin, merge angle
  PerBeadSkinSettings per_bead_skin;  // enabled: each bead's own skin, and finder.skin_m is
                                      // the walls' allowance (engine/BeadSkins.hpp)
  Containment containment;
  double max_overlap_ratio = 0.05;  // 1: an overlap above this fraction of the smaller
                                    // bead's diameter stops the run
  int threads = 0;                  // OpenMP threads, kept whichever thread steps the world
                                    // (World::step); 0 = the calling thread's OpenMP setting
  int reorder_every_rebuilds = 50;  // beads are sorted by grid cell (memory locality) at every
                                    // this many list builds; 0 = never
  bool prefetch_partners = true;    // the force stage requests its second beads' cache lines a
                                    // block ahead (speed only; engine/PartnerPrefetch.hpp)
  bool second_sides_in_sweep = true;  // the force stage sums the pairs' second sides into the
                                      // beads as it meets them; false: every bead's go to its
                                      // slots (the same bits; engine/SecondSideSink.hpp)
  bool pipelined_sweep = true;  // a step that builds no lists drifts each bead just ahead of the
                                // force stage's need and kicks it right after its sum, in one
                                // pass (the same bits as the stages one by one; World.hpp)
};

// Throws std::invalid_argument naming the setting that is out of range and what is allowed
// (the World's constructor calls it: drivers that fill WorldSettings themselves meet the same
// refusals as scene files, whose reader also names the file, line and key).
void validate(const WorldSettings& s);
// The message for a reorder interval out of range (also World::set_reorder_every_rebuilds).
std::string reorder_interval_error(int every);

}  // namespace tumble
