# Indices, angle of repose, wall history, foreign dumps, plots (cairo).
file(GLOB TUMBLE_ANALYSIS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tumble_module(tumble_analysis "${TUMBLE_ANALYSIS_SRC}")
target_link_libraries(tumble_analysis ${TUMBLE_PUBLIC} tumble_scenes ${TUMBLE_PRIVATE} PkgConfig::CAIRO nlohmann_json::nlohmann_json)
