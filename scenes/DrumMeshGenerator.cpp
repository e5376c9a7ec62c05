#include "scenes/DrumMeshGenerator.hpp"

#include "scenes/InputError.hpp"

#include <Eigen/Geometry>
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

namespace tumble {
namespace {

const char* const kSettings = "drum mesh settings";

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Orients every triangle of a convex box so that its normal points away from the centroid.
void orient_outwards(TriangleMesh& m) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : m.vertices) c += v;
  c /= static_cast<double>(m.vertices.size());
  for (auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    if (n.dot((a + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0 - c) < 0.0) std::swap(t[1], t[2]);
  }
}

TriangleMesh baffle_box(const DrumMeshSettings& s, int k) {
  const double radius = 0.5 * s.diameter_m;
  const double phi = s.baffle_first_angle_rad + 2.0 * std::numbers::pi * k / s.baffles;
  const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0);   // radial
  const Eigen::Vector3d w(-std::sin(phi), std::cos(phi), 0.0);  // tangential
  const double r_in = radius - s.baffle_height_m;
  const double r_out = radius + 0.5 * s.baffle_thickness_m;     // embedded in the wall
  const double half_t = 0.5 * s.baffle_thickness_m, half_d = 0.5 * s.depth_m;
  TriangleMesh m;
  m.name = "baffle_" + std::to_string(k);
  // Vertex index = 4 * ir + 2 * is + iz (ir: inner/outer, is: -t/2/+t/2, iz: rear/front).
  for (double r : {r_in, r_out})
    for (double y : {-half_t, half_t})
      for (double z : {-half_d, half_d}) m.vertices.push_back(r * u + y * w + Eigen::Vector3d(0, 0, z));
  auto quad = [&m](int a, int b, int c, int d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  quad(0, 1, 3, 2);  // inner face (r = r_in)
  quad(4, 6, 7, 5);  // outer face (r = r_out)
  quad(0, 4, 5, 1);  // side y = -t/2
  quad(2, 3, 7, 6);  // side y = +t/2
  quad(0, 2, 6, 4);  // rear end z = -d/2
  quad(1, 5, 7, 3);  // front end z = +d/2
  orient_outwards(m);
  return m;
}

aiMesh* to_ai_mesh(const TriangleMesh& m, double units_per_metre) {
  auto* am = new aiMesh();
  am->mName = aiString(m.name);
  am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  am->mMaterialIndex = 0;
  am->mNumVertices = static_cast<unsigned>(m.vertices.size());
  am->mVertices = new aiVector3D[am->mNumVertices];
  for (unsigned i = 0; i < am->mNumVertices; ++i) {
    const Eigen::Vector3d p = m.vertices[i] * units_per_metre;
    am->mVertices[i] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()),
                                  static_cast<ai_real>(p.z()));
  }
  am->mNumFaces = static_cast<unsigned>(m.triangles.size());
  am->mFaces = new aiFace[am->mNumFaces];
  for (unsigned f = 0; f < am->mNumFaces; ++f) {
    aiFace& face = am->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) face.mIndices[k] = static_cast<unsigned>(m.triangles[f][k]);
  }
  return am;
}

}  // namespace

void validate(const DrumMeshSettings& s) {
  auto fail = [](const std::string& key, const std::string& what) {
    throw InputError(kSettings, 0, key, what);
  };
  if (!(s.diameter_m > 0.0) || !std::isfinite(s.diameter_m))
    fail("diameter_m", "must be a positive length in m, got " + num(s.diameter_m));
  if (!(s.depth_m > 0.0) || !std::isfinite(s.depth_m))
    fail("depth_m", "must be a positive length in m, got " + num(s.depth_m));
  if (s.segments < 8 || s.segments > 1 << 20)
    fail("segments", "must be in [8, 1048576], got " + std::to_string(s.segments));
  if (s.baffles < 0 || s.baffles > 1024)
    fail("baffles", "must be in [0, 1024], got " + std::to_string(s.baffles));
  if (s.baffles == 0) return;
  const double radius = 0.5 * s.diameter_m;
  if (!(s.baffle_height_m > 0.0) || !(s.baffle_height_m < radius))
    fail("baffle_height_m", "must be in (0, " + num(radius) + ") m (the radius), got " +
                                num(s.baffle_height_m));
  const double room = std::min(radius, 2.0 * std::numbers::pi * (radius - s.baffle_height_m) / s.baffles);
  if (!(s.baffle_thickness_m > 0.0) || !(s.baffle_thickness_m < room))
    fail("baffle_thickness_m", "must be in (0, " + num(room) +
                                   ") m (less than the radius and the spacing of the baffles' inner edges), got " +
                                   num(s.baffle_thickness_m));
  if (!std::isfinite(s.baffle_first_angle_rad))
    fail("baffle_first_angle_rad", "must be a finite angle in rad, got " + num(s.baffle_first_angle_rad));
}

DrumMeshes generate_drum_meshes(const DrumMeshSettings& s) {
  validate(s);
  const int n = s.segments;
  const double radius = 0.5 * s.diameter_m, half_d = 0.5 * s.depth_m;
  std::vector<Eigen::Vector2d> rim(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    rim[i] = Eigen::Vector2d(radius * std::cos(a), radius * std::sin(a));
  }
  DrumMeshes out;

  // Shell: vertex i on the rear ring (z = -d/2), n + i on the front ring (z = +d/2).
  // (a0, b0, b1) and (a0, b1, a1) have normals z x theta = -r: towards the axis.
  out.shell.name = "shell";
  for (double z : {-half_d, half_d})
    for (int i = 0; i < n; ++i) out.shell.vertices.emplace_back(rim[i].x(), rim[i].y(), z);
  for (int i = 0; i < n; ++i) {
    const int a0 = i, a1 = (i + 1) % n, b0 = n + i, b1 = n + (i + 1) % n;
    out.shell.triangles.push_back({a0, b0, b1});
    out.shell.triangles.push_back({a0, b1, a1});
  }

  // Panels: fans around a centre vertex (index n). Front normal -z, rear normal +z.
  auto panel = [&](const std::string& name, double z, bool towards_minus_z) {
    TriangleMesh m;
    m.name = name;
    for (int i = 0; i < n; ++i) m.vertices.emplace_back(rim[i].x(), rim[i].y(), z);
    m.vertices.emplace_back(0.0, 0.0, z);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      if (towards_minus_z)
        m.triangles.push_back({n, j, i});
      else
        m.triangles.push_back({n, i, j});
    }
    return m;
  };
  out.front = panel("front", half_d, true);
  out.rear = panel("rear", -half_d, false);

  for (int k = 0; k < s.baffles; ++k) out.baffles.push_back(baffle_box(s, k));
  return out;
}

void write_meshes(const std::vector<TriangleMesh>& meshes, const std::string& path,
                  const std::string& format, double units_per_metre) {
  std::string id;
  if (format == "stl") id = "stlb";
  else if (format == "obj") id = "objnomtl";
  else if (format == "ply") id = "plyb";
  else throw InputError(path, 0, "format", "unknown mesh format '" + format + "' (allowed: stl, obj, ply)");
  if (meshes.empty()) throw InputError(path, 0, "", "no meshes to write");

  aiScene scene;
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene.mNumMeshes = static_cast<unsigned>(meshes.size());
  scene.mMeshes = new aiMesh*[scene.mNumMeshes];
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) scene.mMeshes[i] = to_ai_mesh(meshes[i], units_per_metre);
  scene.mRootNode = new aiNode("root");
  aiNode* root = scene.mRootNode;
  root->mNumChildren = scene.mNumMeshes;
  root->mChildren = new aiNode*[root->mNumChildren];
  for (unsigned i = 0; i < root->mNumChildren; ++i) {
    auto* node = new aiNode(meshes[i].name);
    node->mParent = root;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    root->mChildren[i] = node;
  }

  Assimp::Exporter exporter;
  if (exporter.Export(&scene, id, path) != aiReturn_SUCCESS)
    throw InputError(path, 0, "", std::string("cannot write mesh file: ") + exporter.GetErrorString());
}

void write_drum_meshes(const DrumMeshes& meshes, const std::string& dir, const std::string& format) {
  if (format != "stl" && format != "obj" && format != "ply")
    throw InputError(dir, 0, "format", "unknown mesh format '" + format + "' (allowed: stl, obj, ply)");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the output directory: " + ec.message());
  const std::filesystem::path d(dir);
  constexpr double kMillimetresPerMetre = 1000.0;
  write_meshes({meshes.shell}, (d / ("shell." + format)).string(), format, kMillimetresPerMetre);
  write_meshes({meshes.front}, (d / ("front." + format)).string(), format, kMillimetresPerMetre);
  write_meshes({meshes.rear}, (d / ("rear." + format)).string(), format, kMillimetresPerMetre);
  if (!meshes.baffles.empty())
    write_meshes(meshes.baffles, (d / "baffles.obj").string(), "obj", kMillimetresPerMetre);
}

}  // namespace tumble
