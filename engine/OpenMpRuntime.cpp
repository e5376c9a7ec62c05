#include "engine/OpenMpRuntime.hpp"

#include <dlfcn.h>

namespace tumble {

OpenMpRuntime openmp_runtime() {
  return dlsym(RTLD_DEFAULT, "__kmpc_fork_call") ? OpenMpRuntime::Llvm : OpenMpRuntime::Gnu;
}

const char* openmp_runtime_name(OpenMpRuntime runtime) {
  return runtime == OpenMpRuntime::Llvm ? "LLVM libomp" : "GNU libgomp";
}

bool two_openmp_runtimes_loaded() {
  void* gomp = dlopen("libgomp.so.1", RTLD_LAZY | RTLD_NOLOAD);  // a handle only if already loaded
  const bool both = gomp != nullptr && openmp_runtime() == OpenMpRuntime::Llvm;
  if (gomp) dlclose(gomp);
  return both;
}

OpenMpRuntime configured_openmp_runtime() {
#if defined(TUMBLE_OPENMP_LLVM)
  return OpenMpRuntime::Llvm;
#else
  return OpenMpRuntime::Gnu;
#endif
}

}  // namespace tumble
