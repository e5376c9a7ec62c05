# Contact laws: Eigen only. Nothing here knows Bullet or reads files.
file(GLOB TUMBLE_CONTACT_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tumble_contact STATIC ${TUMBLE_CONTACT_SRC})
target_include_directories(tumble_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tumble_contact PUBLIC Eigen3::Eigen)
