# The commands (everything but main.cpp) are a library, so that the Python
# module (python/) runs `improve` through the very code the CLI runs.
file(GLOB TETOPT_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TETOPT_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(tetopt_commands STATIC ${TETOPT_COMMAND_SOURCES})
target_link_libraries(tetopt_commands PUBLIC tetopt_mesh CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(tetopt main.cpp)
target_link_libraries(tetopt PRIVATE tetopt_commands)
