# Off-screen layer images (OSMesa behind GlContext), PNG output. Reads const snapshots.
file(GLOB TUMBLE_RENDER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tumble_module(tumble_render "${TUMBLE_RENDER_SRC}")
target_link_libraries(tumble_render ${TUMBLE_PUBLIC} tumble_scenes ${TUMBLE_PRIVATE} PkgConfig::OSMESA PNG::PNG PkgConfig::CAIRO)
# JPEG frames for synthetic recordings are optional: without libjpeg, write_jpeg() throws.
find_package(JPEG QUIET)
if(JPEG_FOUND)
  target_link_libraries(tumble_render PRIVATE JPEG::JPEG)
  target_compile_definitions(tumble_render PRIVATE TUMBLE_HAVE_JPEG)
endif()
