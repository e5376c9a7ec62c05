// Writes a seed for fuzz_checkpoint: the payload of a small real checkpoint (a few beads and
// contacts), prefixed by the byte 1 (wrapped form). Built with the fuzz targets; run by
// scripts/fuzz.sh when fuzz/corpus/checkpoint has no seed yet: make_checkpoint_seed FILE
#include "scenes/Checkpoint.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"

#include <fstream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const tumble::Scene scene = tumble::parse_scene(
      "include: paper-materials.yaml\n"
      "drum: {generate: {diameter_mm: 20, depth_mm: 6, segments: 8}}\n"
      "classes: [{name: a, diameter_mm: 3, material: CA}]\n"
      "fill: {counts: {a: 4}}\nrotation: {speed_rpm: 10}\nduration: {seconds: 1}\n",
      "seed.yaml", TUMBLE_SOURCE_DIR "/scenes");
  tumble::Simulation sim(scene, 1);
  for (int k = 0; k < 200; ++k) sim.world().step();
  tumble::Checkpoint c;
  c.tumble_version = TUMBLE_VERSION;
  c.scene_hash = tumble::scene_hash(scene);
  c.scene_file = "/seed.yaml";
  c.world = sim.world().export_state();
  const std::string file = tumble::encode_checkpoint(c);
  const std::string payload = file.substr(20, file.size() - 28);   // magic 8, format 4, size 8; checksum 8
  std::ofstream(argv[1], std::ios::binary) << '\x01' << payload;
  return 0;
}
