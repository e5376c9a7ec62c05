#pragma once
// Triangle meshes from files (STL, OBJ, PLY) through assimp, the only assimp user besides
// DrumMeshGenerator's writer. Vertices are welded (identical positions become one vertex,
// normals and texture coordinates are dropped first so that they do not keep corners apart)
// and scaled to metres. Every problem with a file throws InputError naming the file.
#include "engine/TriangleMesh.hpp"

#include <string>
#include <vector>

namespace tumble {

// One TriangleMesh per aiMesh of the file (per object or group of an OBJ file, one for an
// STL or PLY file), named after the aiMesh (or "<file stem>_<index>" when unnamed).
// metres_per_unit: size of one file unit in metres (0.001 for the millimetre files that
// `tumble mesh` writes). Throws InputError (file = path) when the file is missing or
// unreadable, assimp cannot parse it, it holds no triangles, a coordinate is not finite, or
// a triangle has zero area (the message gives the mesh and the triangle index).
std::vector<TriangleMesh> load_meshes(const std::string& path, double metres_per_unit);

// All meshes of the file merged into one (vertices of different aiMeshes are not welded
// together), named after the file stem. Same errors as load_meshes.
TriangleMesh load_mesh(const std::string& path, double metres_per_unit);

// Concatenates meshes (vertex indices shifted); no welding. Name: `name`.
TriangleMesh merge_meshes(const std::vector<TriangleMesh>& meshes, const std::string& name);

// Closedness of a mesh, for refusing a leaking drum. Vertices closer than the weld
// tolerance count as one (so shell and panels merged from separate files close up).
struct MeshReport {
  int vertices = 0;            // after welding
  int triangles = 0;
  int open_edges = 0;          // edges used by exactly one triangle
  int nonmanifold_edges = 0;   // edges used by three or more triangles
  int holes = 0;               // connected groups of open edges
  // Largest distance, m, between two vertices of one group of open edges (0 when closed):
  // an upper bound on the size of a bead that can pass through any hole.
  double widest_gap_m = 0.0;
  bool closed() const { return open_edges == 0; }
};

// weld_tolerance_m: vertices closer than this (m) are one vertex; 1 um by default, well
// above the float rounding of millimetre STL files and well below any bead size.
MeshReport check_mesh(const TriangleMesh& mesh, double weld_tolerance_m = 1e-6);

}  // namespace tumble
