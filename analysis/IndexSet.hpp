#pragma once
// Every index of one snapshot, computed in-process (a diagnosis driver calls this many times):
// GSI, FLSI, CLSI, RLSI (Eq. 4), FSB per layer, Lacey, contact mixing, DAR, never-wall shares.
#include "analysis/AngleOfRepose.hpp"
#include "analysis/ContactMixing.hpp"
#include "analysis/SegregationIndex.hpp"
#include "scenes/Snapshot.hpp"

#include <string>
#include <vector>

namespace tumble::analysis {

struct AnalysisSettings {
  SegregationSettings grid;
  AngleOfReposeSettings dar;
};

struct IndexSet {
  double time_s = 0;             // s, since the run started
  double rotation_time_s = 0;    // s, since the rotation started
  SegregationResult gsi;         // whole depth
  SegregationResult flsi;        // front layer (glass panel)
  SegregationResult clsi;        // centre layer
  SegregationResult rlsi;        // rear layer (steel panel)
  double fsb_whole = 0;          // index-class number fraction, whole bed (<C>)
  double fsb_front = 0;          // ... in the front layer (the paper's FSB)
  double fsb_centre = 0;
  double fsb_rear = 0;
  double lacey = 0;              // Lacey index on the GSI cells
  ContactMixing contact;         // contact mixing index
  AngleOfRepose dar;             // front layer
  std::vector<double> never_wall;  // per class, share never yet in contact with the wall
};

IndexSet compute_indices(const Snapshot& s, const AnalysisSettings& settings = {});

}  // namespace tumble::analysis
