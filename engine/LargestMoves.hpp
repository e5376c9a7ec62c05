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
#include <cmath>

namespace tumble {

struct LargestMoves {
  double first2 = 0;   // m^2, the largest squared move
  double second2 = 0;  // m^2, the second largest (<= first2)

  void add(double move2) {
    if (move2 > second2) {
      if (move2 > first2) {
        second2 = first2;
        first2 = move2;
      } else {
        second2 = move2;
      }
    }
  }
  void merge(const LargestMoves& other) {
    add(other.first2);
    add(other.second2);
  }
  // Whether a contact may have been missed: beads moved by up to these amounts and wall
  // points by up to wall_move_m since a build that kept every gap below skin_m.
  bool exceeds(double skin_m, double wall_move_m) const {
    const double first = std::sqrt(first2);
    return first + std::sqrt(second2) > skin_m || first + wall_move_m > skin_m;
  }
};

#pragma omp declare reduction(largest_moves : LargestMoves : omp_out.merge(omp_in)) initializer(omp_priv = LargestMoves{})

}  // namespace tumble
