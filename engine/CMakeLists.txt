# State, stepping, contact table, kinematic bodies and the single Bullet adapter.
file(GLOB TUMBLE_ENGINE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tumble_engine STATIC ${TUMBLE_ENGINE_SRC})
target_include_directories(tumble_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tumble_engine PUBLIC tumble_contact OpenMP::OpenMP_CXX PRIVATE tumble_bullet)
