# State, stepping, contact table, kinematic bodies and the single Bullet adapter.
file(GLOB TUMBLE_ENGINE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tumble_module(tumble_engine "${TUMBLE_ENGINE_SRC}")
target_link_libraries(tumble_engine ${TUMBLE_PUBLIC} tumble_contact tumble_openmp ${TUMBLE_PRIVATE} tumble_bullet)
