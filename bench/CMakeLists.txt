# Benchmarks: reported, never asserted. See docs/performance.md.
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE tumble_scenes CLI11::CLI11)
add_executable(bench_sync bench_sync.cpp)
target_link_libraries(bench_sync PRIVATE tumble_engine CLI11::CLI11)
find_package(Threads REQUIRED)
add_executable(bench_lines bench_lines.cpp)
target_link_libraries(bench_lines PRIVATE CLI11::CLI11 Threads::Threads)
target_include_directories(bench_lines PRIVATE ${PROJECT_SOURCE_DIR})
