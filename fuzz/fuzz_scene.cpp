// libFuzzer target: scene text -> parse_scene, then the set-up checks that need no meshes
// (time-step bound, bead counts). Includes resolve against scenes/ (paper-materials.yaml).
#include "scenes/BeadInsertion.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tumble::Scene scene = tumble::parse_scene(text, "fuzz.yaml", TUMBLE_SOURCE_DIR "/scenes");
    (void)tumble::choose_time_step(scene);
    (void)tumble::bead_counts(scene);
  } catch (const tumble::InputError&) {
  }
  return 0;
}
