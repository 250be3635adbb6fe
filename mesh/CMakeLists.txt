# The mesh library: data structure, exact predicates, file formats and the
# algorithms that work on whole meshes. Uses minimax/ and quality/.
file(GLOB TETOPT_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tetopt_mesh STATIC ${TETOPT_MESH_SOURCES})
if(TETOPT_BUILD_FUZZ)
  # libFuzzer's coverage guidance: the readers and the mesh builders they feed.
  set_source_files_properties(io_gmsh.cpp io_medit.cpp io_tetgen.cpp io_vtk.cpp io_vtu.cpp mesh_io.cpp
                              text_reader.cpp vtk_cells.cpp tet_mesh.cpp hex_mesh.cpp
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
add_library(tetopt::mesh ALIAS tetopt_mesh)
set_target_properties(tetopt_mesh PROPERTIES EXPORT_NAME mesh)
target_include_directories(tetopt_mesh PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tetopt>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tetopt_mesh
  PUBLIC tetopt_minimax tetopt_quality Eigen3::Eigen
  PRIVATE Boost::boost nlohmann_json::nlohmann_json)
# The Ceres smoothing baseline (mesh/smooth_ceres.cpp, the only file that
# includes Ceres). tetopt_mesh is static, so consumers need Ceres as well
# (find_dependency in cmake/tetoptConfig.cmake.in).
target_link_libraries(tetopt_mesh PRIVATE Ceres::ceres)
# The paper's tables (docs/reference/*.csv), compiled in as string literals
# (mesh/paper_reference.h), so reports need no file at run time.
file(READ ${PROJECT_SOURCE_DIR}/docs/reference/paper-tables.csv TETOPT_PAPER_TABLES_CSV)
file(READ ${PROJECT_SOURCE_DIR}/docs/reference/paper-timings.csv TETOPT_PAPER_TIMINGS_CSV)
configure_file(paper_reference_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/paper_reference_data.cpp @ONLY)
target_sources(tetopt_mesh PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/paper_reference_data.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/docs/reference/paper-tables.csv ${PROJECT_SOURCE_DIR}/docs/reference/paper-timings.csv)
# OpenMP runs the colours of parallel smoothing (mesh/parallel_for.cpp, the
# only file with a pragma). GCC's libgomp comes with the compiler; without
# OpenMP (e.g. clang without libomp) everything runs on one thread.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(tetopt_mesh PRIVATE OpenMP::OpenMP_CXX)
  set(TETOPT_USE_OPENMP ON PARENT_SCOPE)
else()
  set(TETOPT_USE_OPENMP OFF PARENT_SCOPE)
endif()
