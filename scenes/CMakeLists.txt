# Scene files -> settings, bead insertion, assimp meshes, snapshot files.
file(GLOB TUMBLE_SCENES_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tumble_scenes STATIC ${TUMBLE_SCENES_SRC})
target_include_directories(tumble_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tumble_scenes PUBLIC tumble_engine PRIVATE assimp::assimp yaml-cpp)
