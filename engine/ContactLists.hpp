#pragma once
// The engine's contact table: candidate lists built from the broadphase, with the history of
// every contact (keyed by the pair of beads, or by bead, wall body and normal direction),
// carried over when the lists are rebuilt. Never stored in Bullet.
#include "contact/ContactModel.hpp"
#include "engine/BulletContactFinder.hpp"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace tumble {

// Constants of one candidate pair that depend only on the two beads (filled by the World at
// each list build).
struct PairConstants {
  double radius_star = 0;       // R*, m
  double mass_star = 0;         // m*, kg
};

// Bead-bead Verlet list, sorted by (i, j), i < j.
struct BeadPairList {
  std::vector<std::pair<int, int>> pair;
  std::vector<PairConstants> constants;
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> touching;  // in contact at the last force evaluation
  // Per-step results of the force stage for the second bead, read by the accumulation stage.
  std::vector<Eigen::Vector3d> force_on_i;  // N (j gets the opposite)
  std::vector<Eigen::Vector3d> torque_on_j;
  // Pairs where a bead is the first (contiguous: the list is sorted) and where it is the
  // second (CSR of pair indices, increasing): deterministic sums.
  std::vector<int> first_start;   // size beads + 1
  std::vector<int> second_start;  // size beads + 1
  std::vector<int> second_entry;

  std::size_t size() const { return pair.size(); }
  // Replaces the list by new_pairs (sorted), keeping the history of pairs in both.
  void rebuild(std::vector<std::pair<int, int>>& new_pairs, std::size_t beads);
};

// One remembered contact of a bead with a wall body.
struct WallContactSlot {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // world frame, last step
  ContactHistory history;
  bool active = false;
};

// Bead-wall candidates, sorted by (bead, body); up to 4 contacts each (a bead in a corner).
struct WallCandidateList {
  static constexpr int kSlots = 4;
  std::vector<std::pair<int, int>> pair;  // (bead, body)
  std::vector<int> triangle_start{0};     // mesh triangles near each candidate (CSR)
  std::vector<int> triangles;
  std::vector<std::array<WallContactSlot, kSlots>> slots;
  std::vector<std::uint8_t> touching;     // any slot active
  std::vector<int> bead_start;            // CSR over beads, size beads + 1

  std::size_t size() const { return pair.size(); }
  // Replaces the list by the finder's candidates, keeping the slots of candidates in both.
  void rebuild(WallCandidates& found, std::size_t beads);
};

// Applies an old -> new bead index map (-1 = removed; any permutation of the rest) to a
// sorted list, dropping removed beads; the list stays sorted and keeps every history.
void remap_beads(BeadPairList& list, const std::vector<int>& map);
void remap_beads(WallCandidateList& list, const std::vector<int>& map);

}  // namespace tumble
