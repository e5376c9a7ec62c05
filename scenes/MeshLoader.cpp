#include "scenes/MeshLoader.hpp"

#include "scenes/InputError.hpp"
#include "scenes/PlyCheck.hpp"

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>
#include <sstream>
#include <set>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <unordered_map>

namespace tumble {
namespace {

std::string stem_of(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

// Twice the area of a triangle is |(b-a) x (c-a)|; it counts as zero when it is below
// 1e-12 of the longest edge squared (exactly collinear or coincident points, up to
// double rounding), or when two corners share a vertex.
bool degenerate(const TriangleMesh& m, const std::array<int, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Eigen::Vector3d& a = m.vertices[t[0]];
  const Eigen::Vector3d& b = m.vertices[t[1]];
  const Eigen::Vector3d& c = m.vertices[t[2]];
  const double longest2 =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (longest2 == 0.0) return true;
  return (b - a).cross(c - a).norm() <= 1e-12 * longest2;
}

}  // namespace

std::vector<TriangleMesh> load_meshes(const std::string& path, double metres_per_unit) {
  if (!(metres_per_unit > 0.0) || !std::isfinite(metres_per_unit))
    throw InputError(path, 0, "", "mesh scale (metres per unit) must be a positive number, got " +
                                      std::to_string(metres_per_unit));
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path, 0, "", "mesh file does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "", "mesh path is a directory, not a file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, 0, "", "mesh file cannot be opened for reading");
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw InputError(path, 0, "", "mesh file is empty");
  }
  // Only the formats that are tested and fuzzed are read: for any other extension assimp
  // guesses the format from the bytes, and a reader picked that way is not checked here.
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".stl" && ext != ".obj" && ext != ".ply")
    throw InputError(path, 0, "", std::string("mesh format '").append(ext).append(
                                      "' is not supported: the file name must end in .stl, .obj or .ply"));
  if (ext == ".ply") check_ply_file(path);

  Assimp::Importer importer;
  // Drop normals (and everything else but positions and faces) before welding, so that
  // per-face normals of STL files do not keep coincident corners apart.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS);
  // SortByPType splits meshes that mix points, lines and triangles; the meshes without
  // triangles are skipped below (removing them in assimp would end in its less helpful
  // "No meshes remaining" error).
  const unsigned flags = aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                         aiProcess_Triangulate | aiProcess_SortByPType;
  // Read without post-processing first and check the faces: assimp's post-processing steps
  // abort the process on a face index beyond the vertex list (a malformed PLY found by
  // fuzz_mesh), so such a file must be refused before they run.
  const aiScene* raw = importer.ReadFile(path, 0);
  if (raw == nullptr)
    throw InputError(path, 0, "", std::string("cannot read mesh file: ") + importer.GetErrorString());
  for (unsigned mi = 0; mi < raw->mNumMeshes; ++mi) {
    const aiMesh* am = raw->mMeshes[mi];
    if (am == nullptr || (am->mNumVertices > 0 && am->mVertices == nullptr) || (am->mNumFaces > 0 && am->mFaces == nullptr))
      throw InputError(path, 0, "", "mesh " + std::to_string(mi) + " has no vertex or face data");
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr)
        throw InputError(path, 0, "", "mesh " + std::to_string(mi) + ": face " + std::to_string(f) + " has no vertices");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          throw InputError(path, 0, "", "mesh " + std::to_string(mi) + ": face " + std::to_string(f) + " refers to vertex " +
                                            std::to_string(face.mIndices[k]) + ", but the mesh has " +
                                            std::to_string(am->mNumVertices) + " vertices");
    }
  }
  const aiScene* scene = importer.ApplyPostProcessing(flags);
  if (scene == nullptr)
    throw InputError(path, 0, "", std::string("cannot read mesh file: ") + importer.GetErrorString());

  std::vector<TriangleMesh> meshes;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* am = scene->mMeshes[mi];
    TriangleMesh m;
    m.name = am->mName.length > 0 ? std::string(am->mName.C_Str())
                                  : stem_of(path) + "_" + std::to_string(mi);
    m.vertices.reserve(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      Eigen::Vector3d q(p.x, p.y, p.z);
      if (!q.allFinite())
        throw InputError(path, 0, "", "mesh '" + m.name + "': vertex " + std::to_string(v) +
                                          " has a non-finite coordinate");
      m.vertices.push_back(q * metres_per_unit);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // a point or line mesh: skipped below
      m.triangles.push_back({static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                             static_cast<int>(face.mIndices[2])});
    }
    if (m.triangles.empty()) continue;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (degenerate(m, m.triangles[t]))
        throw InputError(path, 0, "", "mesh '" + m.name + "': triangle " + std::to_string(t) +
                                          " is degenerate (zero area)");
    meshes.push_back(std::move(m));
  }
  if (meshes.empty()) throw InputError(path, 0, "", "mesh file holds no triangles");
  return meshes;
}

TriangleMesh merge_meshes(const std::vector<TriangleMesh>& meshes, const std::string& name) {
  TriangleMesh out;
  out.name = name;
  for (const TriangleMesh& m : meshes) {
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& t : m.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return out;
}

TriangleMesh load_mesh(const std::string& path, double metres_per_unit) {
  return merge_meshes(load_meshes(path, metres_per_unit), stem_of(path));
}

MeshReport check_mesh(const TriangleMesh& mesh, double weld_tolerance_m) {
  MeshReport r;
  r.triangles = static_cast<int>(mesh.triangles.size());
  const int n = static_cast<int>(mesh.vertices.size());

  // Weld: vertices in the same or a neighbouring cell of a grid of the tolerance's size,
  // and closer than the tolerance, map to the first such vertex.
  const double h = weld_tolerance_m > 0.0 ? weld_tolerance_m : 1e-12;
  using Cell = std::array<long long, 3>;
  std::map<Cell, std::vector<int>> grid;
  std::vector<int> rep(n);
  int distinct = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const Cell c{static_cast<long long>(std::floor(p.x() / h)), static_cast<long long>(std::floor(p.y() / h)),
                 static_cast<long long>(std::floor(p.z() / h))};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(Cell{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((mesh.vertices[j] - p).norm() <= weld_tolerance_m) { found = j; break; }
        }
    if (found >= 0) {
      rep[i] = rep[found];
    } else {
      rep[i] = i;
      grid[c].push_back(i);
      ++distinct;
    }
  }
  r.vertices = distinct;

  // Count the triangles on each undirected edge.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      int a = rep[t[k]], b = rep[t[(k + 1) % 3]];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }

  // Group open edges by shared vertices (union-find), then measure each group.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<int> boundary_vertices;
  for (const auto& [edge, count] : uses) {
    if (count >= 3) ++r.nonmanifold_edges;
    if (count != 1) continue;
    ++r.open_edges;
    boundary_vertices.push_back(edge.first);
    boundary_vertices.push_back(edge.second);
    parent[find(edge.first)] = find(edge.second);
  }
  std::sort(boundary_vertices.begin(), boundary_vertices.end());
  boundary_vertices.erase(std::unique(boundary_vertices.begin(), boundary_vertices.end()),
                          boundary_vertices.end());
  std::unordered_map<int, std::vector<int>> groups;
  for (int v : boundary_vertices) groups[find(v)].push_back(v);
  r.holes = static_cast<int>(groups.size());
  for (const auto& [root, vs] : groups)
    for (std::size_t i = 0; i < vs.size(); ++i)
      for (std::size_t j = i + 1; j < vs.size(); ++j)
        r.widest_gap_m = std::max(r.widest_gap_m, (mesh.vertices[vs[i]] - mesh.vertices[vs[j]]).norm());
  return r;
}

}  // namespace tumble
