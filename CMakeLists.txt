cmake_minimum_required(VERSION 3.20)
project(Tumble VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -fno-math-errno lets sqrt compile to one instruction; results are unchanged (IEEE).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
# No fused multiply-adds behind our back (any build type, any -march): a batch of contacts
# and one contact at a time must give the same bits (contact/Lanes.hpp).
add_compile_options(-ffp-contract=off)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(TUMBLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TUMBLE_NATIVE "Compile for the CPU of the machine that builds (-march=native): the contact batches use its widest SIMD registers (contact/Lanes.hpp). OFF for a portable x86-64 binary (SSE2, 2 lanes)" ON)
if(TUMBLE_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
option(TUMBLE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
if(TUMBLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(TUMBLE_FUZZ "Build the libFuzzer targets in fuzz/ (clang only, scripts/fuzz.sh)" OFF)
if(TUMBLE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
# The OpenMP runtime. GCC's libgomp makes a futex system call at every barrier and region
# (its last thread to arrive wakes the others whether any sleeps or not), 1.4 us each on the
# development VM; LLVM's libomp waits by spinning on memory and makes none
# (bench/bench_sync.cpp; docs/performance.md, "The OpenMP runtime"). GCC's OpenMP code calls
# the GOMP_ entry points, which libomp provides, so a GCC build links libomp in place of
# libgomp: llvm (the default; Debian's libomp-14-dev) or gnu (the compiler's own). Clang's
# own runtime is libomp already.
set(TUMBLE_OPENMP_RUNTIME "llvm" CACHE STRING "OpenMP runtime of a GCC build: llvm (libomp) or gnu (libgomp)")
set_property(CACHE TUMBLE_OPENMP_RUNTIME PROPERTY STRINGS llvm gnu)
add_library(tumble_openmp INTERFACE)
if(NOT TUMBLE_OPENMP_RUNTIME MATCHES "^(llvm|gnu)$")
  message(FATAL_ERROR "TUMBLE_OPENMP_RUNTIME must be llvm or gnu, not '${TUMBLE_OPENMP_RUNTIME}'")
elseif(TUMBLE_OPENMP_RUNTIME STREQUAL "llvm" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  find_library(TUMBLE_LIBOMP NAMES omp PATHS /usr/lib/llvm-14/lib NO_DEFAULT_PATH)
  if(NOT TUMBLE_LIBOMP)
    message(FATAL_ERROR "TUMBLE_OPENMP_RUNTIME=llvm: libomp is not in /usr/lib/llvm-14/lib; run "
                        "scripts/install-deps.sh (it installs libomp-14-dev), point -DTUMBLE_LIBOMP= at a libomp.so, "
                        "or configure with -DTUMBLE_OPENMP_RUNTIME=gnu")
  endif()
  target_compile_options(tumble_openmp INTERFACE ${OpenMP_CXX_FLAGS})  # -fopenmp to compile only:
  target_link_libraries(tumble_openmp INTERFACE ${TUMBLE_LIBOMP})     # linking it would add libgomp
  target_compile_definitions(tumble_openmp INTERFACE TUMBLE_OPENMP_LLVM)
else()
  target_link_libraries(tumble_openmp INTERFACE OpenMP::OpenMP_CXX)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_definitions(tumble_openmp INTERFACE TUMBLE_OPENMP_LLVM)
  endif()
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND TUMBLE_OPENMP_RUNTIME STREQUAL "gnu")
  message(STATUS "Tumble: OpenMP runtime GNU libgomp (${CMAKE_CXX_COMPILER_ID})")
else()
  message(STATUS "Tumble: OpenMP runtime LLVM libomp (${CMAKE_CXX_COMPILER_ID})")
endif()
find_package(assimp REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Bullet, double precision. Debian ships float and float64 builds side by side; CMake's
# FindBullet picks the float one silently, which corrupts memory when mixed with double
# headers (see docs/architecture.md). Only the float64 libraries are used here.
pkg_check_modules(BULLET64 REQUIRED bullet-float64)
find_library(BULLET_COLLISION64 NAMES BulletCollision-float64 REQUIRED)
find_library(BULLET_LINEARMATH64 NAMES LinearMath-float64 REQUIRED)
add_library(tumble_bullet INTERFACE)
target_include_directories(tumble_bullet SYSTEM INTERFACE ${BULLET64_INCLUDE_DIRS})
target_compile_definitions(tumble_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(tumble_bullet INTERFACE ${BULLET_COLLISION64} ${BULLET_LINEARMATH64})

add_compile_definitions(TUMBLE_VERSION="${PROJECT_VERSION}")

# A module is a static library of its folder's .cpp files (an INTERFACE library while it has
# none). After tumble_module, TUMBLE_PUBLIC / TUMBLE_PRIVATE hold the right link keywords.
macro(tumble_module name sources)
  if("${sources}" STREQUAL "")
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    set(TUMBLE_PUBLIC INTERFACE)
    set(TUMBLE_PRIVATE INTERFACE)
  else()
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    set(TUMBLE_PUBLIC PUBLIC)
    set(TUMBLE_PRIVATE PRIVATE)
  endif()
endmacro()

add_subdirectory(contact)
add_subdirectory(engine)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(bench)
if(TUMBLE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TUMBLE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
