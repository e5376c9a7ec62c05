// Mesh generation, writing, loading and checking (scenes/DrumMeshGenerator, scenes/MeshLoader).
#include "scenes/DrumMeshGenerator.hpp"
#include "scenes/InputError.hpp"
#include "scenes/MeshLoader.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using tumble::DrumMeshes;
using tumble::DrumMeshSettings;
using tumble::InputError;
using tumble::TriangleMesh;

namespace {

DrumMeshSettings paper_drum(int baffles, double height_m) {
  DrumMeshSettings s;
  s.diameter_m = 0.300;
  s.depth_m = 0.042;
  s.segments = 128;
  s.baffles = baffles;
  s.baffle_height_m = height_m;
  s.baffle_thickness_m = 0.002;
  return s;
}

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() /
               ("tumble_test_mesh_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Eigen::Vector3d normal(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Eigen::Vector3d& a = m.vertices[t[0]];
  return (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
}

Eigen::Vector3d centroid(const TriangleMesh& m, const std::array<int, 3>& t) {
  return (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
}

// Every vertex lies on or behind every face plane (normals outwards).
bool convex_outward(const TriangleMesh& m, double tol) {
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n = normal(m, t).normalized();
    for (const auto& v : m.vertices)
      if (n.dot(v - m.vertices[t[0]]) > tol) return false;
  }
  return true;
}

// The loaded mesh is the generated one: same vertex count, each loaded vertex within tol of
// a generated one (one to one), and the same triangles with the same winding.
void expect_same_geometry(const TriangleMesh& generated, const TriangleMesh& loaded, double tol) {
  ASSERT_EQ(loaded.vertices.size(), generated.vertices.size());
  ASSERT_EQ(loaded.triangles.size(), generated.triangles.size());
  std::vector<int> map(loaded.vertices.size(), -1);
  std::set<int> used;
  for (std::size_t i = 0; i < loaded.vertices.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = 0; j < generated.vertices.size(); ++j) {
      const double d = (loaded.vertices[i] - generated.vertices[j]).norm();
      if (d < best) { best = d; map[i] = static_cast<int>(j); }
    }
    EXPECT_LT(best, tol) << "loaded vertex " << i;
    used.insert(map[i]);
  }
  EXPECT_EQ(used.size(), generated.vertices.size());
  auto canonical = [](std::array<int, 3> t) {  // rotate the smallest index first, keep winding
    while (t[0] != std::min({t[0], t[1], t[2]})) t = {t[1], t[2], t[0]};
    return t;
  };
  std::set<std::array<int, 3>> want, got;
  for (const auto& t : generated.triangles) want.insert(canonical(t));
  for (const auto& t : loaded.triangles) got.insert(canonical({map[t[0]], map[t[1]], map[t[2]]}));
  EXPECT_EQ(got, want);
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Loading p throws InputError naming p, with `reason` in its message.
void expect_input_error_naming(const fs::path& p, const std::string& reason) {
  try {
    tumble::load_meshes(p.string(), 1.0);
    ADD_FAILURE() << "no InputError for " << p;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(DrumMeshGenerator, ShellVerticesLieOnTheRadiusAndFaceTheAxis) {
  const DrumMeshes d = tumble::generate_drum_meshes(paper_drum(0, 0.0));
  ASSERT_EQ(d.shell.vertices.size(), 256u);
  ASSERT_EQ(d.shell.triangles.size(), 256u);
  for (const auto& v : d.shell.vertices) {
    EXPECT_NEAR(std::hypot(v.x(), v.y()), 0.150, 1e-12);
    EXPECT_NEAR(std::fabs(v.z()), 0.021, 1e-15);
  }
  for (const auto& t : d.shell.triangles) {
    const Eigen::Vector3d c = centroid(d.shell, t);
    const Eigen::Vector3d n = normal(d.shell, t);
    EXPECT_LT(n.dot(Eigen::Vector3d(c.x(), c.y(), 0.0)), 0.0);  // towards the axis
    EXPECT_NEAR(n.z(), 0.0, 1e-15);
  }
  const auto r = tumble::check_mesh(d.shell);
  EXPECT_EQ(r.open_edges, 256);  // the two rims
  EXPECT_EQ(r.holes, 2);
  EXPECT_NEAR(r.widest_gap_m, 0.300, 1e-9);
}

TEST(DrumMeshGenerator, PanelsAreClosedDisksFacingTheBedAndCloseTheShell) {
  const DrumMeshes d = tumble::generate_drum_meshes(paper_drum(0, 0.0));
  for (const TriangleMesh* p : {&d.front, &d.rear}) {
    EXPECT_EQ(p->vertices.size(), 129u);
    EXPECT_EQ(p->triangles.size(), 128u);
    const double z = p == &d.front ? 0.021 : -0.021;
    for (const auto& v : p->vertices) EXPECT_EQ(v.z(), z);
    for (const auto& t : p->triangles) EXPECT_LT(normal(*p, t).z() * z, 0.0);  // into the bed
    const auto r = tumble::check_mesh(*p);
    EXPECT_EQ(r.open_edges, 128);  // only the rim: the disk has no inner hole
    EXPECT_EQ(r.nonmanifold_edges, 0);
    EXPECT_EQ(r.holes, 1);
  }
  const TriangleMesh drum = tumble::merge_meshes({d.shell, d.front, d.rear}, "drum");
  const auto r = tumble::check_mesh(drum);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.vertices, 258);
  EXPECT_EQ(r.widest_gap_m, 0.0);
}

TEST(DrumMeshGenerator, BafflesAreConvexBoxesFixedToTheWall) {
  const DrumMeshes d = tumble::generate_drum_meshes(paper_drum(8, 0.040));
  ASSERT_EQ(d.baffles.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    const TriangleMesh& b = d.baffles[k];
    EXPECT_EQ(b.name, "baffle_" + std::to_string(k));
    ASSERT_EQ(b.vertices.size(), 8u);
    ASSERT_EQ(b.triangles.size(), 12u);
    EXPECT_TRUE(convex_outward(b, 1e-12));
    EXPECT_TRUE(tumble::check_mesh(b).closed());
    const double phi = 2.0 * std::numbers::pi * k / 8;
    const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0), w(-std::sin(phi), std::cos(phi), 0.0);
    double rmin = 1e9, rmax = 0, zmin = 1e9, zmax = -1e9, wmax = 0;
    for (const auto& v : b.vertices) {
      rmin = std::min(rmin, v.dot(u));
      rmax = std::max(rmax, v.dot(u));
      wmax = std::max(wmax, std::fabs(v.dot(w)));
      zmin = std::min(zmin, v.z());
      zmax = std::max(zmax, v.z());
    }
    EXPECT_NEAR(rmin, 0.150 - 0.040, 1e-12);  // height measured from the wall
    EXPECT_GT(rmax, 0.150);                   // embedded in the wall: no gap to any facet
    EXPECT_NEAR(wmax, 0.001, 1e-12);          // 2 mm thick
    EXPECT_NEAR(zmin, -0.021, 1e-15);         // full depth
    EXPECT_NEAR(zmax, 0.021, 1e-15);
  }
}

TEST(DrumMeshGenerator, RejectsBadSettingsNamingTheField) {
  auto key_of = [](DrumMeshSettings s) -> std::string {
    try {
      tumble::generate_drum_meshes(s);
    } catch (const InputError& e) {
      return e.key();
    }
    return "";
  };
  DrumMeshSettings s = paper_drum(4, 0.015);
  EXPECT_EQ(key_of(s), "");
  s.diameter_m = -0.3;
  EXPECT_EQ(key_of(s), "diameter_m");
  s = paper_drum(4, 0.015);
  s.depth_m = 0.0;
  EXPECT_EQ(key_of(s), "depth_m");
  s = paper_drum(4, 0.015);
  s.segments = 7;
  EXPECT_EQ(key_of(s), "segments");
  s = paper_drum(4, 0.150);
  EXPECT_EQ(key_of(s), "baffle_height_m");
  s = paper_drum(4, 0.015);
  s.baffle_thickness_m = 0.0;
  EXPECT_EQ(key_of(s), "baffle_thickness_m");
  s = paper_drum(-1, 0.015);
  EXPECT_EQ(key_of(s), "baffles");
}

class MeshRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshRoundTrip, WrittenFilesLoadBackAsTheSameWeldedGeometry) {
  const std::string format = GetParam();
  const DrumMeshes d = tumble::generate_drum_meshes(paper_drum(4, 0.040));
  const fs::path dir = temp_dir("roundtrip_" + format);
  tumble::write_drum_meshes(d, dir.string(), format);
  // Float (STL: single precision) millimetres: 150 mm carries about 1e-5 mm of rounding.
  const double tol = 1e-8;
  for (const TriangleMesh* m : {&d.shell, &d.front, &d.rear}) {
    const fs::path p = dir / (m->name + "." + format);
    ASSERT_TRUE(fs::exists(p)) << p;
    const auto meshes = tumble::load_meshes(p.string(), 0.001);
    ASSERT_EQ(meshes.size(), 1u);
    expect_same_geometry(*m, meshes[0], tol);
    const TriangleMesh merged = tumble::load_mesh(p.string(), 0.001);
    EXPECT_EQ(merged.vertices.size(), m->vertices.size());
  }
  // OBJ baffles: one convex mesh per baffle.
  const auto baffles = tumble::load_meshes((dir / "baffles.obj").string(), 0.001);
  ASSERT_EQ(baffles.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(baffles[k].name, "baffle_" + std::to_string(k));
    EXPECT_TRUE(convex_outward(baffles[k], 1e-9));
    expect_same_geometry(d.baffles[k], baffles[k], tol);
  }
  EXPECT_EQ(tumble::load_mesh((dir / "baffles.obj").string(), 0.001).vertices.size(), 32u);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip, ::testing::Values("stl", "obj", "ply"));

TEST(MeshLoader, StlCylinderWeldsToTwoRings) {
  // An STL file repeats each corner for every facet (768 corners for 256 facets): welding
  // must bring the shell back to 2 x 128 vertices.
  const DrumMeshes d = tumble::generate_drum_meshes(paper_drum(0, 0.0));
  const fs::path dir = temp_dir("weld");
  tumble::write_meshes({d.shell}, (dir / "shell.stl").string(), "stl", 1000.0);
  EXPECT_EQ(fs::file_size(dir / "shell.stl"), 84u + 50u * 256u);  // binary STL
  const TriangleMesh m = tumble::load_mesh((dir / "shell.stl").string(), 0.001);
  EXPECT_EQ(m.vertices.size(), 256u);
  EXPECT_EQ(m.triangles.size(), 256u);
  fs::remove_all(dir);
}

TEST(MeshLoader, BadFilesThrowInputErrorNamingTheFile) {
  const fs::path dir = temp_dir("bad");
  expect_input_error_naming(dir / "missing.stl", "does not exist");
  write_text(dir / "empty.stl", "");
  expect_input_error_naming(dir / "empty.stl", "is empty");
  write_text(dir / "garbage.stl", "this is not a mesh at all\n\x01\x02\x03");
  expect_input_error_naming(dir / "garbage.stl", "cannot read");
  write_text(dir / "garbage.obj", "hello world\nnothing here\n");
  expect_input_error_naming(dir / "garbage.obj", "no triangles");
  write_text(dir / "degenerate.stl",
             "solid d\n"
             " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
             "  endloop\n endfacet\n"
             " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 2 0 0\n"
             "  endloop\n endfacet\n"
             "endsolid d\n");
  expect_input_error_naming(dir / "degenerate.stl", "triangle 1 is degenerate");
  write_text(dir / "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error_naming(dir / "nan.obj", "non-finite");
  write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\np 1\np 2\n");
  expect_input_error_naming(dir / "points.obj", "no triangles");
  fs::remove_all(dir);
}

TEST(MeshLoader, CheckMeshFindsTheHoleOfAMissingShellQuad) {
  const DrumMeshes d = tumble::generate_drum_meshes(paper_drum(0, 0.0));
  TriangleMesh shell = d.shell;
  shell.triangles.erase(shell.triangles.begin() + 20, shell.triangles.begin() + 22);  // quad 10
  // Shell alone: the quad's two rim edges vanish and its two axial edges open.
  const auto alone = tumble::check_mesh(shell);
  EXPECT_EQ(alone.open_edges, 256);
  EXPECT_EQ(alone.holes, 1);  // the hole joins both rims into one boundary
  // Closed by the panels, the hole is the only leak: its four edges.
  const auto r = tumble::check_mesh(tumble::merge_meshes({shell, d.front, d.rear}, "drum"));
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.open_edges, 4);
  EXPECT_EQ(r.holes, 1);
  const double chord = 2.0 * 0.150 * std::sin(std::numbers::pi / 128);
  EXPECT_NEAR(r.widest_gap_m, std::hypot(chord, 0.042), 1e-12);  // the quad's diagonal
}

TEST(MeshAssets, ShippedDrumsLoadClosedWithTheirBaffles) {
  const fs::path assets = fs::path(TUMBLE_SOURCE_DIR) / "assets";
  struct Case { std::string dir; int baffles; double height_m, diameter_m, depth_m; };
  for (const Case& c : {Case{"drum300/0B", 0, 0, 0.3, 0.042}, Case{"drum300/4SB", 4, 0.015, 0.3, 0.042},
                        Case{"drum300/4LB", 4, 0.040, 0.3, 0.042}, Case{"drum300/8SB", 8, 0.015, 0.3, 0.042},
                        Case{"drum300/8LB", 8, 0.040, 0.3, 0.042}, Case{"drum100", 0, 0, 0.1, 0.015}}) {
    SCOPED_TRACE(c.dir);
    const fs::path d = assets / c.dir;
    const TriangleMesh shell = tumble::load_mesh((d / "shell.stl").string(), 0.001);
    const TriangleMesh front = tumble::load_mesh((d / "front.stl").string(), 0.001);
    const TriangleMesh rear = tumble::load_mesh((d / "rear.stl").string(), 0.001);
    EXPECT_EQ(shell.vertices.size(), 256u);
    EXPECT_EQ(front.vertices.size(), 129u);
    EXPECT_EQ(rear.vertices.size(), 129u);
    for (const auto& v : shell.vertices) {
      EXPECT_NEAR(std::hypot(v.x(), v.y()), c.diameter_m / 2, 1e-7);
      EXPECT_NEAR(std::fabs(v.z()), c.depth_m / 2, 1e-8);
    }
    EXPECT_TRUE(tumble::check_mesh(tumble::merge_meshes({shell, front, rear}, "drum")).closed());
    if (c.baffles == 0) {
      EXPECT_FALSE(fs::exists(d / "baffles.obj"));
      continue;
    }
    const auto baffles = tumble::load_meshes((d / "baffles.obj").string(), 0.001);
    ASSERT_EQ(baffles.size(), static_cast<std::size_t>(c.baffles));
    for (const auto& b : baffles) {
      EXPECT_EQ(b.vertices.size(), 8u);
      EXPECT_TRUE(convex_outward(b, 1e-9));
      double rmin = 1e9;
      for (const auto& v : b.vertices) rmin = std::min(rmin, std::hypot(v.x(), v.y()));
      EXPECT_NEAR(rmin, std::hypot(c.diameter_m / 2 - c.height_m, 0.001), 1e-7);
    }
  }
}

TEST(MeshCommand, BadValuesExitTwo) {
  const std::string out = (fs::temp_directory_path() / ("tumble_test_mesh_cli_" + std::to_string(::getpid()))).string();
  auto status = [&](const std::string& args) {
    const int s = std::system((std::string(TUMBLE_BINARY) + " mesh drum " + args + " --out " + out + " 2>/dev/null").c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  EXPECT_EQ(status("--diameter -300 --depth 42"), 2);
  EXPECT_EQ(status("--diameter 300 --depth 42 --segments 4"), 2);
  EXPECT_EQ(status("--diameter 300 --depth 42 --baffles 4 --baffle-height 150"), 2);
  EXPECT_EQ(status("--diameter 300 --depth 42 --format dxf"), 2);
  EXPECT_EQ(status("--diameter 100 --depth 15 --segments 16"), 0);
  EXPECT_TRUE(fs::exists(fs::path(out) / "shell.stl"));
  fs::remove_all(out);
}
