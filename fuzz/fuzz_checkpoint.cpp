// libFuzzer target: checkpoint files (scenes/Checkpoint.hpp). The first byte picks the form:
//   even: the rest is the whole file, as it is (magic, format, size, checksum all fuzzed);
//   odd:  the rest is a payload, wrapped in a good header and checksum, so that the fuzzer
//         gets past the checksum into the payload decoder.
#include "scenes/Checkpoint.hpp"
#include "scenes/InputError.hpp"

#include <cstdint>
#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string rest(reinterpret_cast<const char*>(data + 1), size - 1);
  std::string bytes;
  if (data[0] % 2 == 0) {
    bytes = rest;
  } else {
    const std::uint32_t format = tumble::kCheckpointFormat;
    const std::uint64_t n = rest.size();
    const std::uint64_t sum = tumble::fnv1a64(rest.data(), rest.size());
    bytes = "TUMBLECK";
    bytes.append(reinterpret_cast<const char*>(&format), sizeof format);
    bytes.append(reinterpret_cast<const char*>(&n), sizeof n);
    bytes += rest;
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  }
  try {
    (void)tumble::decode_checkpoint(bytes, "fuzz.bin");
  } catch (const tumble::InputError&) {
  }
  return 0;
}
