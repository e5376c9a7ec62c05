// libFuzzer target for the foreign readers. The first byte picks the reader:
//   0: LAMMPS / LIGGGHTS dump -> frames -> snapshots (types become classes from the radii)
//   1: EDEM CSV (default columns) -> frames -> snapshots
//   2: drum settings YAML (load_foreign_settings + validate)
// the rest is the file.
#include "FuzzInput.hpp"
#include "analysis/EdemCsv.hpp"
#include "analysis/ForeignSettings.hpp"
#include "analysis/LammpsDump.hpp"
#include "analysis/RawFrame.hpp"
#include "scenes/InputError.hpp"

using namespace tumble::analysis;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int which = data[0] % 3;
  const std::string path = tumble::fuzz::write_scratch(data + 1, size - 1, which == 2 ? ".yaml" : ".dump");
  ForeignSettings s;
  s.drum_diameter_m = 0.1;
  s.drum_depth_m = 0.015;
  s.timestep_s = 1e-5;
  try {
    if (which == 0) (void)read_lammps_dump(path, s);
    else if (which == 1) (void)read_edem_csv(path, s);
    else validate(load_foreign_settings(path));
  } catch (const tumble::InputError&) {
  }
  return 0;
}
