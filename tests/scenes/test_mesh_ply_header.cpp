// PLY headers are checked before assimp reads them (assimp blocks for ever on some).
#include "scenes/InputError.hpp"
#include "scenes/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace tumble;

namespace {
std::string write_ply(const std::string& name, const std::string& header_extra) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream f(path);
  f << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    << header_extra << "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    << "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  return path.string();
}

// load_mesh(path) must throw an InputError naming path, with `needle` in its message and,
// when line > 0, that line.
void expect_refused(const std::string& path, const std::string& needle, int line = 0) {
  try {
    load_mesh(path, 1.0);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    if (line > 0) EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(PlyHeader, WellFormedTriangleLoads) {
  const auto m = load_mesh(write_ply("tumble_ok.ply", ""), 1.0);
  EXPECT_EQ(m.triangles.size(), 1u);
}

TEST(PlyHeader, MalformedElementLineIsRefusedNotHung) {
  // The fuzzer's case: an element line with extra fields made assimp block in fread.
  expect_refused(write_ply("tumble_fav.ply", "element fav 1 0 0\n"), "element", 7);
}

TEST(PlyHeader, UnknownPropertyTypeAndMissingEndAreRefused) {
  EXPECT_THROW(load_mesh(write_ply("tumble_prop.ply", "element edge 1\nproperty quaternion q\n"), 1.0), InputError);
  const auto path = std::filesystem::temp_directory_path() / "tumble_noend.ply";
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 3\n";
  EXPECT_THROW(load_mesh(path.string(), 1.0), InputError);
}

TEST(PlyBody, FacesWithoutVerticesAreRefusedBeforeAssimpsPostProcessingAborts) {
  // fuzz_mesh's case: the header promises 4 faces, the body has 2 and then garbage; assimp's
  // reader makes empty faces of the rest and its post-processing called abort() on them.
  const auto path = (std::filesystem::temp_directory_path() / "tumble_bad_faces.ply").string();
  std::ofstream(path, std::ios::binary)
      << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n10 0 0\n0 10 0\n0 0 10\n"
         "3 0 2 1\n3 0 1 3\x02ply\nformat ascii 10.\nelement vertex 4\nproperty float x\nprope2rty\n3 0 3 2 f\n";
  expect_refused(path, "face");
}

TEST(PlyHeader, FileWithoutTheMagicLineIsRefusedNotHung) {
  // fuzz_mesh's case (CI): a '.ply' file starting 'pLy'. assimp picks its PLY reader by the
  // extension, skipped the header check (which only looked at files starting 'ply') and hung.
  const auto path = (std::filesystem::temp_directory_path() / "tumble_magic.ply").string();
  std::ofstream(path, std::ios::binary)
      << "pLy\nformat ascii 1.0\nelement  face 4\nproperty list uchar int\xffvertex_indices\nend_header\n3 0 1 2\n";
  expect_refused(path, "'ply'", 1);
}

TEST(MeshFormat, OnlyStlObjAndPlyAreRead) {
  // Any other extension would let assimp guess the reader from the bytes.
  const auto path = (std::filesystem::temp_directory_path() / "tumble_shell.mesh").string();
  std::ofstream(path) << "ply\nformat ascii 1.0\nend_header\n";
  expect_refused(path, ".stl, .obj or .ply");
  // The case of the extension does not matter.
  const auto upper = (std::filesystem::temp_directory_path() / "tumble_ok_upper.PLY").string();
  std::ofstream(upper) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(load_mesh(upper, 1.0).triangles.size(), 1u);
}
