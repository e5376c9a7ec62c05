#pragma once
// Triangle meshes of a 'slice' drum (Mesnier et al.): peripheral wall (shell), front and
// rear panels and straight radial baffles fixed to the wall, in the drum frame: axis z,
// origin on the axis in the mid-plane, front (glass) panel at z = +depth/2, rear (steel)
// panel at z = -depth/2. All generated triangles wind counter-clockwise seen from the bed,
// so their normals point into the bed (shell: towards the axis; front: -z; rear: +z;
// baffles: out of the plate).
#include "engine/TriangleMesh.hpp"

#include <string>
#include <vector>

namespace tumble {

struct DrumMeshSettings {
  double diameter_m = 0.300;           // inner diameter of the shell, m (> 0)
  double depth_m = 0.042;              // inner depth between the panels, m (> 0)
  int segments = 128;                  // shell facets around the circumference (>= 8)
  int baffles = 0;                     // number of baffles (>= 0), equidistant
  double baffle_height_m = 0.0;        // radial height from the wall inwards, m (0 < h < radius)
  double baffle_thickness_m = 0.002;   // tangential thickness, m (0 < t < circumference / baffles)
  double baffle_first_angle_rad = 0.0; // angle of baffle 0 from +x towards +y, rad (finite)
};

struct DrumMeshes {
  TriangleMesh shell;                  // open cylinder: 2 * segments vertices and triangles
  TriangleMesh front;                  // disk at z = +depth/2: segments + 1 vertices, segments triangles
  TriangleMesh rear;                   // disk at z = -depth/2: same
  std::vector<TriangleMesh> baffles;   // boxes: 8 vertices, 12 triangles each, convex
};

// Throws InputError (file "drum mesh settings", key = field name) naming the allowed range.
void validate(const DrumMeshSettings& settings);

// Shell vertices lie on the circle of radius diameter/2 (facets are chords, inside it);
// panel rims use the same points plus a centre vertex, so shell + panels is watertight.
// Baffle k stands at angle first + 2 pi k / baffles, its inner face at radius - height, its
// outer face embedded half a thickness beyond the radius (no gap to any facet), full depth.
DrumMeshes generate_drum_meshes(const DrumMeshSettings& settings);

// Writes shell.EXT, front.EXT, rear.EXT and, when there are baffles, baffles.obj (one OBJ
// object per baffle, named baffle_0, baffle_1, ...) into dir (created if missing).
// format: "stl" (binary STL), "obj" (no .mtl file) or "ply" (binary PLY).
// Files are in MILLIMETRES: read them back with metres_per_unit = 0.001.
// Throws InputError (file = the file being written) on an unknown format or a failed write.
void write_drum_meshes(const DrumMeshes& meshes, const std::string& dir, const std::string& format);

// Writes meshes into one file (one aiMesh / OBJ object each), coordinates multiplied by
// units_per_metre. format as above. Used by write_drum_meshes; handy for tests.
void write_meshes(const std::vector<TriangleMesh>& meshes, const std::string& path,
                  const std::string& format, double units_per_metre);

}  // namespace tumble
