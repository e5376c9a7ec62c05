# The command-line program: a thin layer of argument parsing, progress and exit codes.
# Each subcommand is one file (cmd_*.cpp) that registers itself in Command.hpp's list.
file(GLOB TUMBLE_APP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tumble ${TUMBLE_APP_SRC})
target_link_libraries(tumble PRIVATE tumble_scenes tumble_render tumble_analysis CLI11::CLI11)
