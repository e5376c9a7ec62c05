#pragma once
// Hand-made snapshots for the render tests.
#include "scenes/Layer.hpp"
#include "scenes/Snapshot.hpp"

#include <Eigen/Core>

namespace tumble::render::test {

// A 100 mm x 20 mm drum; classes small (2 mm, orange) and large (3 mm, black).
inline Snapshot small_drum() {
  Snapshot s;
  s.scene_name = "test-drum";
  s.tumble_version = TUMBLE_VERSION;
  s.time_s = 1.5;
  s.rotation_time_s = 0.5;
  s.drum.inner_diameter_m = 0.100;
  s.drum.depth_m = 0.020;
  s.classes = {{"small", 0.002, "CA", kOrange}, {"large", 0.003, "PP", kGreen}};
  return s;
}

inline void add_bead(Snapshot& s, int cls, double x_mm, double y_mm, double z_mm) {
  const std::size_t i = s.size();
  s.resize(i + 1);
  s.id[i] = static_cast<std::int64_t>(i);
  s.cls[i] = cls;
  s.radius[i] = 0.5 * s.classes[cls].diameter_m;
  s.position[i] = Eigen::Vector3d(x_mm, y_mm, z_mm) * 1e-3;
  s.velocity[i].setZero();
  s.spin[i].setZero();
}

}  // namespace tumble::render::test
