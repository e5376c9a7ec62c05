#pragma once
// How another engine's output maps onto Tumble's drum frame (Snapshot.hpp: axis z, front glass
// panel at z = +depth/2, y up): drum extent and axis, bead classes per type, and the EDEM CSV
// column mapping. Read from a small YAML file (docs/analysis.md) and/or the command line.
#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tumble::analysis {

struct ForeignClass {
  std::string type;        // the type as written in the file ("1", or an EDEM type name)
  std::string name;        // Tumble class name, e.g. "small"
  double diameter_m = 0;   // m, nominal diameter (used when the file has no radius column)
  std::string material;    // e.g. "CA"
};

// EDEM CSV export: which header names hold which quantity. Empty name = column absent.
struct EdemColumns {
  char delimiter = ',';
  int header_line = 1;     // 1-based line holding the column names; data follow it
  std::map<std::string, std::string> columns{
      {"time", "Time"}, {"id", "ID"}, {"type", "Type"}, {"radius", "Radius"}, {"diameter", ""},
      {"x", "Position X"}, {"y", "Position Y"}, {"z", "Position Z"},
      {"vx", "Velocity X"}, {"vy", "Velocity Y"}, {"vz", "Velocity Z"},
      {"wx", "Angular Velocity X"}, {"wy", "Angular Velocity Y"}, {"wz", "Angular Velocity Z"}};
};

struct ForeignSettings {
  double drum_diameter_m = 0;      // m, inner diameter, > 0
  double drum_depth_m = 0;         // m, inner depth between the panels, > 0
  char axis = 'z';                 // file axis along the drum axis: x, y or z
  int front_sign = +1;             // +1: glass panel at the + end of that axis, -1: at the - end
  std::optional<std::string> up;   // file direction opposite gravity, e.g. "+y"; default +y
                                   // for axis z, else +z
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // drum centre (on the axis, mid-plane),
                                                     // file length units
  double length_unit_m = 1.0;      // m per file length unit (EDEM exports often in mm: 0.001)
  std::vector<ForeignClass> classes;   // empty: one class per type, diameter from the radii
  std::optional<std::string> index_class;  // class name; default the first class
  std::optional<double> timestep_s;    // s per LAMMPS step, for dumps without ITEM: TIME
  EdemColumns edem;
  std::string source = "command line";  // where the settings came from, for errors
};

// Reads the YAML settings file; InputError with file, line and key on bad content.
ForeignSettings load_foreign_settings(const std::string& path);

// Checks ranges (diameter, depth > 0, axis, up perpendicular to the axis, classes unique).
void validate(const ForeignSettings& s);

// Parses "TYPE:NAME:DIAMETER_M[:MATERIAL]" (command line --class); InputError on bad text.
ForeignClass parse_class_spec(const std::string& text);

// Rotation and offset from the file's frame to the drum frame: p_drum = R (p - centre) unit.
struct ForeignFrame {
  Eigen::Matrix3d rotation;   // rows: drum x, y, z in file axes
  Eigen::Vector3d centre;     // file units
  double unit_m = 1;
  explicit ForeignFrame(const ForeignSettings& s);
  Eigen::Vector3d position(const Eigen::Vector3d& p) const { return rotation * (p - centre) * unit_m; }
  Eigen::Vector3d vector(const Eigen::Vector3d& v) const { return rotation * v * unit_m; }
};

}  // namespace tumble::analysis
