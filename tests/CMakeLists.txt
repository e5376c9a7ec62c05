# One GoogleTest program per library, mirroring the source folders.
foreach(module contact engine scenes render analysis)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(_src)
    add_executable(test_${module} ${_src})
    target_link_libraries(test_${module} PRIVATE tumble_${module} GTest::gtest_main GTest::gmock)
    target_compile_definitions(test_${module} PRIVATE
      TUMBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TUMBLE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
    if(module STREQUAL "engine")
      # The contact-finding tests compare the Bullet adapter's internals with brute force.
      target_link_libraries(test_engine PRIVATE tumble_bullet)
    endif()
    add_dependencies(test_${module} tumble)   # some tests drive the real program
    target_compile_definitions(test_${module} PRIVATE TUMBLE_BINARY="$<TARGET_FILE:tumble>")
    gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")  # ctest runs tests side by side; tests that need 2 threads set them
  endif()
endforeach()

# bench_engine's measuring modes (several beds in turn, skins, a bad scene): what it prints
# and how it exits, never a speed.
add_test(NAME BenchEngine.SeveralBedsInTurnWithTwoSkinsAndABadScene
         COMMAND bash ${PROJECT_SOURCE_DIR}/bench/tests/bench_engine_smoke.sh $<TARGET_FILE:bench_engine> ${PROJECT_SOURCE_DIR})
set_tests_properties(BenchEngine.SeveralBedsInTurnWithTwoSkinsAndABadScene PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300)

# bench_cases prints its table of cases at once against a team, and refuses bad input; never a speed.
add_test(NAME BenchCases.PrintsItsTableAndRefusesBadInput
         COMMAND bash ${PROJECT_SOURCE_DIR}/bench/tests/bench_cases_smoke.sh $<TARGET_FILE:bench_cases> ${PROJECT_SOURCE_DIR})
set_tests_properties(BenchCases.PrintsItsTableAndRefusesBadInput PROPERTIES TIMEOUT 300)

# bench_sync prints its table of OpenMP costs and refuses a bad team size; never a speed.
add_test(NAME BenchSync.PrintsItsTableAndRefusesABadTeam
         COMMAND bash ${PROJECT_SOURCE_DIR}/bench/tests/bench_sync_smoke.sh $<TARGET_FILE:bench_sync>)
set_tests_properties(BenchSync.PrintsItsTableAndRefusesABadTeam PROPERTIES TIMEOUT 60)

# bench_lines prints its table of line costs between two CPUs and refuses bad CPUs; never a speed.
add_test(NAME BenchLines.PrintsItsTableAndRefusesBadCpus
         COMMAND bash ${PROJECT_SOURCE_DIR}/bench/tests/bench_lines_smoke.sh $<TARGET_FILE:bench_lines>)
set_tests_properties(BenchLines.PrintsItsTableAndRefusesBadCpus PROPERTIES TIMEOUT 60)
