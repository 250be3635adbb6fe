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
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER}
                 "$<$<TARGET_EXISTS:_tetopt>:${TETOPT_PYTHON_INSTALL_DIR}>")

# The Python package (python/), through pytest on Debian's python3: one CTest
# test per file, so that they run in parallel. Skipped where the module is
# not built (no pybind11, or the sanitizer build).
if(TARGET _tetopt)
  file(GLOB TETOPT_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${TETOPT_PYTEST_FILES})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python:${name}
             COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python:${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TETOPT_CLI=$<TARGET_FILE:tetopt>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
