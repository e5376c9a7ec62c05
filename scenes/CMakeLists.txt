# Scene files -> settings, bead insertion, assimp meshes, snapshot files.
file(GLOB TUMBLE_SCENES_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tumble_module(tumble_scenes "${TUMBLE_SCENES_SRC}")
target_link_libraries(tumble_scenes ${TUMBLE_PUBLIC} tumble_engine ${TUMBLE_PRIVATE} assimp::assimp yaml-cpp)
