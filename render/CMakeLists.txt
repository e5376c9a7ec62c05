# Off-screen layer images (OSMesa behind GlContext), PNG output. Reads const snapshots.
file(GLOB TUMBLE_RENDER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tumble_render STATIC ${TUMBLE_RENDER_SRC})
target_include_directories(tumble_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tumble_render PUBLIC tumble_scenes PRIVATE PkgConfig::OSMESA PNG::PNG)
