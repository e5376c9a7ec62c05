# libFuzzer targets for every reader of outside input (docs/reliability.md, "Fuzzing").
# Built only with -DTUMBLE_FUZZ=ON and clang (usually with -DTUMBLE_SANITIZE=ON); run them
# with scripts/fuzz.sh. The top level adds -fsanitize=fuzzer-no-link to every library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TUMBLE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
foreach(target scene snapshot dump mesh)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE TUMBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_scene PRIVATE tumble_scenes)
target_link_libraries(fuzz_snapshot PRIVATE tumble_scenes)
target_link_libraries(fuzz_mesh PRIVATE tumble_scenes)
target_link_libraries(fuzz_dump PRIVATE tumble_analysis)

# Checkpoints (scenes/Checkpoint.*), with a seed maker (a real checkpoint's payload).
if(EXISTS ${PROJECT_SOURCE_DIR}/scenes/Checkpoint.hpp)
  add_executable(fuzz_checkpoint fuzz_checkpoint.cpp)
  target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_checkpoint PRIVATE tumble_scenes)
  add_executable(make_checkpoint_seed make_checkpoint_seed.cpp)
  target_compile_definitions(make_checkpoint_seed PRIVATE TUMBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(make_checkpoint_seed PRIVATE tumble_scenes)
endif()
