include(Catch)

add_library(tetopt_catch_main STATIC catch_main.cpp)
target_link_libraries(tetopt_catch_main PUBLIC Catch2::Catch2)

# tetopt_add_test(NAME SOURCES... [LIBS ...]): one Catch2 executable whose
# test cases are registered with CTest one by one.
function(tetopt_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE tetopt_catch_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    TETOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TETOPT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    TETOPT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    $<$<BOOL:${TETOPT_SANITIZE}>:TETOPT_SANITIZED=1>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endfunction()

add_subdirectory(minimax)
add_subdirectory(quality)
add_subdirectory(mesh)
add_subdirectory(apps)

# No include crosses a layer the wrong way, and the check catches planted
# crossings (scripts/check_layers.sh, docs/ARCHITECTURE.md).
add_test(NAME layers:includes_follow_the_layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.sh ${PROJECT_SOURCE_DIR})

# Installs the build and compiles a consumer project against the package.
add_test(NAME install:find_package_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
