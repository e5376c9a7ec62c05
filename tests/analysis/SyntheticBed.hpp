#pragma once
// Synthetic beds for the analysis tests: the paper's slice drum (300 mm x 42 mm), two classes
// (0: small 2 mm CA = index class, 1: large 3 mm CA), beads placed directly (overlaps allowed,
// the indices only read centres).
#include "scenes/Snapshot.hpp"

#include <random>

namespace tumble::test {

inline Snapshot empty_drum() {
  Snapshot s;
  s.scene_name = "synthetic";
  s.drum.inner_diameter_m = 0.300;
  s.drum.depth_m = 0.042;
  s.classes = {{"small", 0.002, "CA", {0xe8, 0x73, 0x1c}}, {"large", 0.003, "CA", {0x1c, 0x1c, 0x1c}}};
  s.index_class = 0;
  return s;
}

inline void add_bead(Snapshot& s, int cls, double x, double y, double z) {
  const std::size_t i = s.size();
  s.resize(i + 1);
  s.id[i] = static_cast<std::int64_t>(i + 1);
  s.cls[i] = cls;
  s.radius[i] = 0.5 * s.classes[cls].diameter_m;
  s.position[i] = Eigen::Vector3d(x, y, z);
  s.velocity[i].setZero();
  s.spin[i].setZero();
}

}  // namespace tumble::test
