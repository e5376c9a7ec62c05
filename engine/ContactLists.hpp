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

// Bead-bead Verlet list, sorted by (i, j), i < j.
//
// History is stored per candidate as struct of arrays: the tangential spring always, the
// rolling spring only when the rolling law keeps one (keeps_rolling_spring; EPSD), so that
// laws without it cost no memory. A candidate that is not touching holds a zero history, so a
// rebuild carries only the touching ones over, in parallel, each into its slot of the new
// list; the old arrays stay as buffers, so a rebuild allocates nothing once the lists have
// reached their size.
struct BeadPairList {
  std::vector<std::pair<int, int>> pair;
  std::vector<Eigen::Vector3d> tangential_spring;  // xi, m
  std::vector<Eigen::Vector3d> rolling_spring;     // N m; empty unless keeps_rolling_spring
  bool keeps_rolling_spring = false;
  std::vector<std::uint8_t> touching;  // in contact at the last force evaluation
  // Pairs where a bead is the first: contiguous, the list is sorted.
  std::vector<int> first_start;   // size beads + 1
  // The force stage's results for the second bead of each pair whose second sides are not
  // summed in the sweep (engine/SecondSideSink.hpp: beads near a cut between two threads'
  // runs), stored in the order of the second beads (CSR second_start; within a bead by
  // increasing pair index), so that the accumulation stage reads them contiguously and sums
  // them in a fixed order; the force stage writes pair k's at second_slot[k]. Only the slots
  // of pairs touching at the last force evaluation hold this step's results (slot_pair finds
  // a slot's pair).
  struct SecondSide {
    Eigen::Vector3d force_on_i;   // N (j gets the opposite)
    Eigen::Vector3d torque_on_j;  // N m
  };
  std::vector<int> second_start;  // size beads + 1
  std::vector<SecondSide> second_side;
  std::vector<int> second_slot;    // per pair
  std::vector<int> slot_pair;      // per slot: its pair (the inverse of second_slot)
  std::vector<int> first_partner;  // per bead: the smallest first bead of its pairs as second
                                   // bead (itself if none)

  std::size_t size() const { return pair.size(); }
  ContactHistory history(std::size_t k) const {
    ContactHistory h;
    h.tangential_spring = tangential_spring[k];
    if (keeps_rolling_spring) h.rolling_spring = rolling_spring[k];
    return h;
  }
  void set_history(std::size_t k, const ContactHistory& h) {
    tangential_spring[k] = h.tangential_spring;
    if (keeps_rolling_spring) rolling_spring[k] = h.rolling_spring;
  }
  // Replaces the list by new_pairs (sorted), keeping the history of touching pairs in both.
  // new_pairs receives the old pair list (a buffer for the next rebuild).
  void rebuild(std::vector<std::pair<int, int>>& new_pairs, std::size_t beads);
  // Replaces the list by touching contacts only (sorted, with their history); the CSR offsets
  // are stale until the next rebuild. Used by bead remapping and checkpoint import.
  struct Touching {
    std::pair<int, int> pair;
    ContactHistory history;
  };
  void assign_touching(const std::vector<Touching>& contacts);
  // The touching contacts, in list order, into out (cleared first).
  void collect_touching(std::vector<Touching>& out) const;

 private:
  // The list before a rebuild, kept as buffers so that a rebuild allocates nothing.
  std::vector<std::uint8_t> old_touching_;
  std::vector<Eigen::Vector3d> old_tangential_spring_, old_rolling_spring_;
  std::vector<int> thread_fill_;  // counting-sort scratch, per thread and bead (reused)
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
  std::vector<int> triangle_start{0};     // mesh triangles near each candidate (CSR), or one
  std::vector<int> triangles;             // flat patch entry (engine/FlatPatch.hpp)
  std::vector<std::array<WallContactSlot, kSlots>> slots;
  std::vector<std::uint8_t> touching;     // its active slots (0 to kSlots): always the first ones
  std::vector<int> bead_start;            // CSR over beads, size beads + 1

  std::size_t size() const { return pair.size(); }
  // How many candidates stand for a flat patch, their plane alone (since the last rebuild).
  std::size_t flat_patches() const;
  // Replaces the list by the finder's candidates, keeping the slots of touching candidates in
  // both (the others hold no active slot). found receives the old lists (buffers, reused).
  void rebuild(WallCandidates& found, std::size_t beads);

  struct Touching {
    std::pair<int, int> pair;  // (bead, body)
    std::array<WallContactSlot, kSlots> slots;
  };
  // Replaces the list by touching candidates only (sorted by (bead, body)); the triangles and
  // the CSR offsets are stale until the next rebuild.
  void assign_touching(const std::vector<Touching>& contacts);
  void collect_touching(std::vector<Touching>& out) const;

 private:
  std::vector<std::array<WallContactSlot, kSlots>> old_slots_;  // rebuild's spare buffers
  std::vector<std::uint8_t> old_touching_;
};

// Applies an old -> new bead index map (-1 = removed; any permutation of the rest) to a
// sorted list, dropping removed beads; the list stays sorted and keeps every history.
void remap_beads(BeadPairList& list, const std::vector<int>& map);
void remap_beads(WallCandidateList& list, const std::vector<int>& map);

}  // namespace tumble
