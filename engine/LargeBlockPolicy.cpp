#include "engine/LargeBlockPolicy.hpp"

#include <cstdlib>
#include <cstring>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace tumble {

bool use_fixed_mmap_threshold() {
  static std::once_flag once;
  bool set = false;
  std::call_once(once, [&] {
#if defined(__GLIBC__)
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (std::getenv("MALLOC_MMAP_THRESHOLD_") || (tunables && std::strstr(tunables, "glibc.malloc.mmap_threshold"))) return;
    set = mallopt(M_MMAP_THRESHOLD, kLargeBlockBytes) == 1;
#endif
  });
  return set;
}

}  // namespace tumble
