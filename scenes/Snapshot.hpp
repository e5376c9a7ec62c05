#pragma once
// The state of a run at one instant, as written to and read from snapshot files
// (docs/snapshot-format.md). Everything a renderer, an analysis or a photo comparison needs.
//
// Frame (the "drum frame" of the lab, not rotating): the drum axis is z, the origin is on
// the axis in the mid-plane; the front (glass) panel is at z = +depth/2, the rear (steel)
// panel at z = -depth/2; gravity points along -y; seen from the front, x is to the right
// and y up (the frame of ../shared/formats/RECORDING.md).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace tumble {

struct SnapshotClass {
  std::string name;                    // e.g. "small"
  double diameter_m = 0;               // nominal diameter, m
  std::string material;                // material name, e.g. "CA"
  std::array<std::uint8_t, 3> colour{};  // sRGB
};

struct SnapshotDrum {
  double inner_diameter_m = 0;   // m
  double depth_m = 0;            // m, inner distance between the panels
  int baffles = 0;               // count of radial baffles
  double baffle_height_m = 0;    // m, radial height
  double baffle_thickness_m = 0; // m
  double angle_rad = 0;          // drum rotation angle about +z at this instant, rad
  double speed_rpm = 0;          // target speed, rev/min, positive = counter-clockwise from front
};

struct Snapshot {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  std::string scene_name;
  std::string tumble_version;
  double time_s = 0;           // simulated time since the start of the run, s
  double rotation_time_s = 0;  // time since the rotation started (negative before), s
  std::int64_t step = 0;
  SnapshotDrum drum;
  std::vector<SnapshotClass> classes;
  int index_class = 0;         // class whose number fraction defines segregation indices

  // Per bead, struct of arrays, all the same length.
  std::vector<std::int64_t> id;
  std::vector<int> cls;                         // index into classes
  std::vector<double> radius;                   // m
  std::vector<Eigen::Vector3d> position;        // m, drum frame
  std::vector<Eigen::Vector3d> velocity;        // m/s
  std::vector<Eigen::Vector3d> spin;            // rad/s
  std::vector<double> first_wall_contact_s;     // s since run start, NaN if never

  // Bead-bead contacts at this instant, as pairs of bead ids (may be empty).
  std::vector<std::pair<std::int64_t, std::int64_t>> contacts;

  std::size_t size() const { return id.size(); }
  void resize(std::size_t n);
};

}  // namespace tumble
