# Indices, angle of repose, wall history, foreign dumps, plots (cairo).
file(GLOB TUMBLE_ANALYSIS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tumble_analysis STATIC ${TUMBLE_ANALYSIS_SRC})
target_include_directories(tumble_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tumble_analysis PUBLIC tumble_scenes PRIVATE PkgConfig::CAIRO nlohmann_json::nlohmann_json)
