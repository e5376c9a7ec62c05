// libFuzzer target: bytes -> snapshot file -> read_snapshot.
#include "FuzzInput.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tumble::fuzz::write_scratch(data, size, ".txt");
  try {
    (void)tumble::read_snapshot(path);
  } catch (const tumble::InputError&) {
  }
  return 0;
}
