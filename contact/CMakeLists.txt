# Contact laws: Eigen only, header-only so the force loop inlines them.
# Nothing here knows Bullet or reads files.
add_library(tumble_contact INTERFACE)
target_include_directories(tumble_contact INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(tumble_contact INTERFACE Eigen3::Eigen)
