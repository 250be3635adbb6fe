cmake_minimum_required(VERSION 3.25)
project(tetopt VERSION 0.1.0 LANGUAGES CXX)

# Layering (enforced by target links, visible in the folders):
#   minimax/  generic nonsmooth minimax solver      -> depends on Eigen only
#   quality/  element quality functors and patches  -> Eigen (+ minimax concepts)
#   mesh/     tet mesh, predicates, I/O, algorithms -> minimax, quality
#             (in layers: mesh/CMakeLists.txt, docs/ARCHITECTURE.md)
#   apps/     thin command-line front end           -> mesh
#   python/   the Python package, on apps' commands  -> apps, mesh

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TETOPT_BUILD_TESTS "Build the test suite" ON)
option(TETOPT_BUILD_BENCH "Build the benchmarks" ON)
option(TETOPT_BUILD_EXAMPLES "Build the examples" ON)
option(TETOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TETOPT_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies the sanitizers)" OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# ASan + UBSan for everything built here; any undefined behaviour aborts.
# _GLIBCXX_ASSERTIONS adds bounds checks to std::vector, std::array, etc.
# Misaligned-pointer checks are left out: they made the instrumented Eigen
# code about 40% slower to compile, which kept the suite out of CI, and
# x86-64 loads need no alignment (Eigen aligns its own types).
set(TETOPT_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize=alignment
    -fno-sanitize-recover=undefined)
if(TETOPT_SANITIZE OR TETOPT_BUILD_FUZZ)
  add_compile_options(${TETOPT_SANITIZER_FLAGS} -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
  add_link_options(${TETOPT_SANITIZER_FLAGS})
endif()
if(TETOPT_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TETOPT_BUILD_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation goes to the readers (mesh/CMakeLists.txt) and
  # the fuzz targets (fuzz/CMakeLists.txt) only, so that the sanitizer
  # preset can build the fuzz targets beside the test suite at no cost to it.
endif()

add_subdirectory(minimax)
add_subdirectory(quality)
add_subdirectory(mesh)
add_subdirectory(apps)
option(TETOPT_BUILD_PYTHON "Build the Python module (python/) when pybind11 is found" ON)
if(TETOPT_BUILD_PYTHON AND NOT TETOPT_SANITIZE AND NOT TETOPT_BUILD_FUZZ)
  add_subdirectory(python)
endif()
if(TETOPT_SANITIZE OR TETOPT_BUILD_FUZZ)
  # A sanitized static library needs the sanitizer runtimes in whatever links it.
  get_property(layers GLOBAL PROPERTY TETOPT_MESH_LAYERS)
  foreach(layer ${layers})
    target_link_options(${layer} INTERFACE ${TETOPT_SANITIZER_FLAGS})
  endforeach()
endif()

# Before the examples: add_test in a folder processed before enable_testing()
# registers nothing, and the examples are tests too.
if(TETOPT_BUILD_TESTS)
  enable_testing()
endif()
if(TETOPT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TETOPT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(TETOPT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TETOPT_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()

# Installation: headers, library, executable and a CMake package config so that
# another project can `find_package(tetopt CONFIG)` and link `tetopt::mesh`.
install(DIRECTORY minimax quality mesh
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tetopt
        FILES_MATCHING PATTERN "*.h")
get_property(TETOPT_MESH_LAYERS GLOBAL PROPERTY TETOPT_MESH_LAYERS)
install(TARGETS tetopt_minimax tetopt_quality tetopt_mesh ${TETOPT_MESH_LAYERS}
        EXPORT tetoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tetopt)
install(TARGETS tetopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT tetoptTargets NAMESPACE tetopt::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tetopt)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/tetoptConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tetoptConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tetopt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tetoptConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tetoptConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tetoptConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tetopt)
