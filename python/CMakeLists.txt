# The Python package `tetopt`: the pybind11 extension _tetopt and the pure
# Python files around it, laid out in ${CMAKE_CURRENT_BINARY_DIR} (build/python)
# so that PYTHONPATH=build/python finds the package after a build.
#
# Built against Debian's /usr/bin/python3 (a pyenv python3 earlier on PATH has
# none of the Debian modules); PYTHON_EXECUTABLE overrides it.
if(EXISTS /usr/bin/python3 AND NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the tetopt module")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "tetopt: pybind11 not found; the Python module is not built (scripts/setup.sh installs it)")
  return()
endif()

set(TETOPT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/tetopt)
pybind11_add_module(_tetopt NO_EXTRAS module.cpp bind_mesh.cpp bind_improve.cpp bind_minimax.cpp)
target_link_libraries(_tetopt PRIVATE tetopt_commands)
set_target_properties(_tetopt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TETOPT_PYTHON_PACKAGE_DIR})

file(GLOB TETOPT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tetopt/*.py)
set(copied)
foreach(source ${TETOPT_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${TETOPT_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${TETOPT_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${source})
  list(APPEND copied ${TETOPT_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(tetopt_python_files ALL DEPENDS ${copied})
add_dependencies(_tetopt tetopt_python_files)

# Where Debian's python3 looks for packages under the install prefix
# (/usr/local/lib/python3.11/dist-packages for the default prefix).
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c
                "import sys; print(f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/dist-packages')"
                OUTPUT_VARIABLE TETOPT_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TETOPT_PYTHON_INSTALL_DIR ${TETOPT_PYTHON_SITE} CACHE STRING
    "Install directory of the tetopt Python package, relative to the prefix")
install(TARGETS _tetopt LIBRARY DESTINATION ${TETOPT_PYTHON_INSTALL_DIR}/tetopt)
install(FILES ${TETOPT_PYTHON_SOURCES} DESTINATION ${TETOPT_PYTHON_INSTALL_DIR}/tetopt)
set(TETOPT_PYTHON_BUILT ON PARENT_SCOPE)
