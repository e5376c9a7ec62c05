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
}  // namespace

TEST(PlyHeader, WellFormedTriangleLoads) {
  const auto m = load_mesh(write_ply("tumble_ok.ply", ""), 1.0);
  EXPECT_EQ(m.triangles.size(), 1u);
}

TEST(PlyHeader, MalformedElementLineIsRefusedNotHung) {
  // The fuzzer's case: an element line with extra fields made assimp block in fread.
  const std::string path = write_ply("tumble_fav.ply", "element fav 1 0 0\n");
  try {
    load_mesh(path, 1.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("element"), std::string::npos) << e.what();
  }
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
  try {
    load_mesh(path, 1.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("face"), std::string::npos) << e.what();
  }
}
