// PLY files are checked before assimp reads them (scenes/PlyCheck.hpp): assimp blocks for ever
// on some malformed headers and allocates without bound on some bodies.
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
    if (line > 0) {
      EXPECT_EQ(e.line(), line);
    }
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

TEST(PlyBody, AFaceListingAHugeCountIsRefusedBeforeAssimpAllocates) {
  // fuzz_mesh's case (CI, 17 December): 274 bytes whose fourth face claims 2.2e35 indices;
  // assimp's reader grew to 2.2 GB on it.
  const auto path = (std::filesystem::temp_directory_path() / "tumble_huge_list.ply").string();
  std::ofstream(path, std::ios::binary)
      << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n10 0 0\n0 10 0\n0 0 10\n"
         "3 0 2 1\n3 0 1 3\n3 0 3 2\n222222222222222222222222222222222222223 1 2 3\n";
  expect_refused(path, "face 3 lists 22222222222222222222...", 17);
  expect_refused(path, "a list holds 0 to 1000", 17);
}

TEST(PlyBody, ABodyShorterThanItsHeaderIsRefused) {
  const auto path = (std::filesystem::temp_directory_path() / "tumble_short_body.ply").string();
  std::ofstream(path, std::ios::binary)
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expect_refused(path, "ends before face 1 (the header promises 2)", 14);
  const auto few = (std::filesystem::temp_directory_path() / "tumble_few_indices.ply").string();
  std::ofstream(few, std::ios::binary)
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n";
  expect_refused(few, "lists 3 entries but holds fewer", 13);
}

namespace {
// A binary little-endian PLY triangle whose face list count is `count` (a uint), with
// `indices` indices written after it.
std::string write_binary_ply(const std::string& name, std::uint32_t count, int indices) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream f(path, std::ios::binary);
  f << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  f.write(reinterpret_cast<const char*>(v), sizeof v);
  const unsigned char c[4] = {static_cast<unsigned char>(count), static_cast<unsigned char>(count >> 8),
                              static_cast<unsigned char>(count >> 16), static_cast<unsigned char>(count >> 24)};
  f.write(reinterpret_cast<const char*>(c), 4);
  for (std::int32_t k = 0; k < indices; ++k) f.write(reinterpret_cast<const char*>(&k), 4);
  return path;
}
}  // namespace

TEST(PlyBody, BinaryListsAreCheckedToo) {
  EXPECT_EQ(load_mesh(write_binary_ply("tumble_bin_ok.ply", 3, 3), 1.0).triangles.size(), 1u);
  expect_refused(write_binary_ply("tumble_bin_huge.ply", 4000000000u, 3), "face 0 lists 4000000000 entries");
  expect_refused(write_binary_ply("tumble_bin_short.ply", 3, 2), "ends inside face 0");
}
