#pragma once
// Segregation index of Mesnier et al., Eq. 4 (FACTS.md):
//   SI = sqrt( 1/(K-1) * sum_i (C_i - <C>)^2 )
// C_i is the number fraction of the index class (Snapshot::index_class) in grid cell i, <C>
// the index class's number fraction over the WHOLE bed (every bead of the snapshot), also for
// the layer indices: only then do the paper's bounds (FLSI max 0.77, GSI max 0.57 for the
// bi-size bed) come out.
//
// Grid: N x N square cells over the square frame that holds the drum's front face, side = the
// drum's inner diameter, centred on the axis (x, y in [-D/2, D/2], drum frame of Snapshot.hpp).
// A bead belongs to the cell holding its centre; a centre exactly on the frame's upper edge
// goes to the last cell; beads outside the frame are ignored. GSI cells span the whole depth;
// FLSI / CLSI / RLSI cells span one layer slab (scenes/Layer.hpp).
//
// Rule for empty and part-filled cells (docs/analysis.md): a cell counts when its bead solid
// volume V_i (sum of 4/3 pi r^3 of the beads it holds) is at least min_fill_fraction * V_max,
// V_max the largest of any cell of the same grid and layer (a full cell), and it holds at least
// min_beads beads. Empty cells lie outside the bed and say nothing about mixing; part-filled
// cells on the free surface and the wall hold few beads, so their C_i carries binomial noise of
// variance C(1-C)/n_i that would swamp the segregation signal. Volume, not count, measures the
// fill: a full cell of 3 mm beads holds (3/2)^3 = 3.4 times fewer beads than one of 2 mm beads,
// and must count in a segregated bed. K = number of counted cells.
#include "scenes/Layer.hpp"
#include "scenes/Snapshot.hpp"

#include <vector>

namespace tumble::analysis {

struct SegregationSettings {
  int grid_cells = 20;               // N, cells per side of the frame (paper: 20 -> K <= 400)
  double min_fill_fraction = 0.5;    // a cell counts from this share of V_max, [0, 1]
  int min_beads = 4;                 // and never with fewer beads than this, >= 1
};

// Bead counts per cell of one grid and layer, row-major: cell (ix, iy) at iy * N + ix,
// ix along +x (right), iy along +y (up).
struct GridCounts {
  int cells_per_side = 0;
  double cell_size_m = 0;            // m, side of one cell
  std::vector<int> beads;            // beads per cell
  std::vector<int> index_beads;      // index-class beads per cell
  std::vector<double> volume_m3;     // m^3, bead solid volume per cell
};

struct SegregationResult {
  double si = 0;               // Eq. 4, dimensionless; NaN when K < 2
  int cells_counted = 0;       // K
  int cells_occupied = 0;      // cells holding at least one bead
  double threshold_volume_m3 = 0;  // m^3, bead volume a cell needed to count
  double mean_fraction = 0;    // <C>, index-class number fraction of the whole bed
  double mean_beads_per_cell = 0;  // over the K counted cells
  long beads_counted = 0;      // beads in the counted cells
};

// Index-class number fraction over the whole bed (all beads), <C>. NaN for an empty bed.
double whole_bed_fraction(const Snapshot& s);

// Index-class number fraction among the beads of one layer (FSB of the paper for the front
// layer). NaN when the layer holds no bead.
double layer_fraction(const Snapshot& s, Layer layer);

// Counts the beads of `layer` (Layer::Whole: whole depth) on the N x N grid.
GridCounts grid_counts(const Snapshot& s, Layer layer, int cells_per_side);

// Which cells count under the rule above (same order as counts.beads), and the volume threshold.
std::vector<bool> counted_cells(const GridCounts& counts, const SegregationSettings& settings,
                                double* threshold_volume_m3 = nullptr);

// Eq. 4 from cell counts and <C>.
SegregationResult segregation_index(const GridCounts& counts, double mean_fraction,
                                    const SegregationSettings& settings);

// Eq. 4 for one layer (Layer::Whole = GSI) of a snapshot.
SegregationResult segregation_index(const Snapshot& s, Layer layer,
                                    const SegregationSettings& settings);

// Lacey index M = (s0^2 - s^2) / (s0^2 - sR^2) on the same counted cells (Lacey 1954):
// s0^2 = p(1-p) (fully segregated), sR^2 = p(1-p)/n (random, n = mean beads per counted
// cell), s^2 = SI^2 of the result (variance of C_i about p = <C>). 0 segregated, 1 random.
double lacey_index(const SegregationResult& r);

}  // namespace tumble::analysis
