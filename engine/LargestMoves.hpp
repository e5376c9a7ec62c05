#pragma once
// The rebuild rule's measure: the two largest squared bead moves since the last list build.
//
// A bead pair left out of the candidate lists was more than the skin apart (gap) at the
// build, and its gap has shrunk since by at most the sum of the two beads' moves: the lists
// hold every contact while the two largest moves of the bed add up to less than the skin.
// A bead-wall candidate was dropped only with a gap above the skin too, so the same holds
// for the largest bead move plus the largest move of a wall point. The textbook rule (rebuild
// once any bead has moved half the skin) rebuilds earlier whenever one bead outruns the rest,
// which a long bed, with more beads in its fastest tail, does more often.
#include <algorithm>
#include <cmath>
#include <limits>

namespace tumble {

struct LargestMoves {
  double first2 = 0;   // m^2, the largest squared move
  double second2 = 0;  // m^2, the second largest (<= first2)
  // With per-bead skins (engine/BeadSkins.hpp): the two largest excesses, move minus the
  // bead's own skin, m (negative while a bead is within its skin).
  double first_excess = -std::numeric_limits<double>::infinity();
  double second_excess = -std::numeric_limits<double>::infinity();

  void add(double move2) { keep_two_largest(move2, first2, second2); }
  void add_excess(double excess) { keep_two_largest(excess, first_excess, second_excess); }
  void merge(const LargestMoves& other) {
    add(other.first2);
    add(other.second2);
    add_excess(other.first_excess);
    add_excess(other.second_excess);
  }
  // Whether a contact may have been missed: beads moved by up to these amounts and wall
  // points by up to wall_move_m since a build that kept every gap below skin_m.
  bool exceeds(double skin_m, double wall_move_m) const {
    const double first = std::sqrt(first2);
    return first + std::sqrt(second2) > skin_m || first + wall_move_m > skin_m;
  }
  // The same with per-bead skins: a pair may have closed its gap once the two largest
  // excesses add up to more than zero; a bead-wall gap once the largest excess plus the walls'
  // move exceeds the walls' allowance wall_skin_m. (One bead: the second excess is -inf.)
  bool exceeds_bead_skins(double wall_skin_m, double wall_move_m) const {
    return first_excess + second_excess > 0 || first_excess + wall_move_m > wall_skin_m;
  }

 private:
  // Branch-free. A NaN value changes neither: std::min(NaN, first) is NaN, and std::max(x, NaN)
  // returns x.
  static void keep_two_largest(double value, double& first, double& second) {
    second = std::max(second, std::min(value, first));
    first = std::max(first, value);
  }
};

#pragma omp declare reduction(largest_moves : LargestMoves : omp_out.merge(omp_in)) initializer(omp_priv = LargestMoves{})

}  // namespace tumble
