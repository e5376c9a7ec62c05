#pragma once
// Bead counts from the fill settings, and initial positions: an FCC lattice inside the drum
// (clear of the walls and baffles), filled from the bottom, the classes either randomly mixed
// or side by side (left and right, as in the paper's trials). Reproducible from the seed.
#include "engine/BeadState.hpp"
#include "engine/TriangleMesh.hpp"
#include "scenes/SceneSettings.hpp"

#include <cstdint>
#include <vector>

namespace tumble {

// Beads per class: exact counts, or the fill ratio's solid volume split by volume shares.
std::vector<std::int64_t> bead_counts(const Scene& scene);

// Initial beads (ids 0..N-1), at rest; or, with fill.from_snapshot, the snapshot's beads
// (ids 0..N-1 in its row order) with their radii, velocities and spins. baffles: convex baffle meshes in the drum frame at
// angle 0. Throws InputError (key fill) when the drum cannot hold the beads.
std::vector<BeadSpec> insert_beads(const Scene& scene, const std::vector<TriangleMesh>& baffles);

}  // namespace tumble
