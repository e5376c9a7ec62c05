#pragma once
// Wall-contact history (Mesnier et al., Fig. 10): per class, the share of beads that have never
// yet touched the peripheral wall at the snapshot's time, from the engine's first-contact
// times. A bead has touched by time t when first_wall_contact_s <= t (NaN = never).
#include "scenes/Snapshot.hpp"

#include <vector>

namespace tumble::analysis {

// One share per class of s.classes, in [0, 1]; NaN for a class with no bead.
std::vector<double> never_wall_share(const Snapshot& s);

// For foreign dumps, which carry no contact times: estimates first_wall_contact_s from the
// frames themselves (time order): the first frame time at which a bead's surface reaches the
// peripheral wall, |(x, y)| + r >= D/2 - tolerance_radii * r, tracked by bead id. Only as good
// as the frame spacing; contacts between frames are missed.
void estimate_wall_contacts(std::vector<Snapshot>& frames, double tolerance_radii = 0.05);

}  // namespace tumble::analysis
