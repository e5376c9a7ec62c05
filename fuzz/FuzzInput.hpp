#pragma once
// Shared by the libFuzzer targets: the readers take paths, so each input is written to one
// scratch file per process (in TMPDIR) and read back. A reader may throw InputError (the
// documented way to refuse bad input); anything else escaping it (another exception, a
// crash, a sanitizer report, a hang, an allocation beyond -rss_limit_mb) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace tumble::fuzz {

inline std::string scratch_path(const std::string& ext) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/tumble-fuzz-" + std::to_string(::getpid()) + ext;
}

inline std::string write_scratch(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const std::string path = scratch_path(ext);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace tumble::fuzz
