// libFuzzer target for the mesh loading path: bytes -> mesh file (the first byte picks the
// extension: STL, OBJ or PLY) -> load_meshes (assimp, welding, checks) -> merge -> check_mesh.
#include "FuzzInput.hpp"
#include "scenes/InputError.hpp"
#include "scenes/MeshLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const ext[] = {".stl", ".obj", ".ply"};
  const std::string path = tumble::fuzz::write_scratch(data + 1, size - 1, ext[data[0] % 3]);
  try {
    const auto meshes = tumble::load_meshes(path, 0.001);
    (void)tumble::check_mesh(tumble::merge_meshes(meshes, "fuzz"));
  } catch (const tumble::InputError&) {
  }
  return 0;
}
