#pragma once
// Which OpenMP runtime this process runs on, found at run time rather than assumed from the
// build: LLVM's libomp exports its own __kmpc_ entry points (besides GCC's GOMP_ ones), GCC's
// libgomp none. A GCC build links libomp unless configured with TUMBLE_OPENMP_RUNTIME=gnu
// (CMakeLists.txt); the benchmarks print the answer with their numbers, because a barrier
// costs a system call under one and not the other (bench/bench_sync.cpp).
namespace tumble {

enum class OpenMpRuntime { Gnu, Llvm };

OpenMpRuntime openmp_runtime();
const char* openmp_runtime_name(OpenMpRuntime runtime);  // "LLVM libomp" or "GNU libgomp"
// The runtime the build was configured for (TUMBLE_OPENMP_RUNTIME; a clang build: libomp).
OpenMpRuntime configured_openmp_runtime();
// Whether GCC's libgomp is loaded in this process besides libomp: two runtimes with two thread
// pools, each unaware of the other's (a link that pulled libgomp in through -fopenmp).
bool two_openmp_runtimes_loaded();

}  // namespace tumble
