# Off-screen layer images (OSMesa behind GlContext), PNG output. Reads const snapshots.
file(GLOB TUMBLE_RENDER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tumble_module(tumble_render "${TUMBLE_RENDER_SRC}")
target_link_libraries(tumble_render ${TUMBLE_PUBLIC} tumble_scenes ${TUMBLE_PRIVATE} PkgConfig::OSMESA PNG::PNG)
