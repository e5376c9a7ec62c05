#pragma once
// A triangle mesh in a body frame: vertices in metres, triangles as vertex indices.
// Winding is not trusted by the engine (contacts are two-sided), but generated meshes
// wind counter-clockwise seen from inside the drum, so their normals point into the bed.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace tumble {

struct TriangleMesh {
  std::string name;                              // e.g. "shell", "front", "baffle_0"
  std::vector<Eigen::Vector3d> vertices;         // m, body frame
  std::vector<std::array<int, 3>> triangles;     // indices into vertices
};

}  // namespace tumble
