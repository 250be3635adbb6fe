# tests for mesh/, one folder per library layer (see tests/CMakeLists.txt for
# tetopt_add_test). The shared checks (mesh_invariants.h, exact_rational.h)
# live here.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(measure)
add_subdirectory(generate)
add_subdirectory(swap)
add_subdirectory(smooth)
add_subdirectory(reconnect)
add_subdirectory(improve)
add_subdirectory(report)
