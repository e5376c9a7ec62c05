#pragma once
// Contact mixing index (after Zhang et al.): the share of bead-bead contacts that join beads
// of unlike classes, from Snapshot::contacts. For a random binary mix of number fractions p
// and 1-p the expected share is 2p(1-p); a fully segregated bed tends to 0.
#include "scenes/Snapshot.hpp"

namespace tumble::analysis {

struct ContactMixing {
  double unlike_share = 0;    // unlike contacts / all contacts; NaN when there are none
  double random_share = 0;    // 2 p (1-p) with p the index-class number fraction (binary beds)
  long contacts = 0;          // contacts whose two ids are both found in the snapshot
};

ContactMixing contact_mixing(const Snapshot& s);

}  // namespace tumble::analysis
