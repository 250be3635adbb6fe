# The tet and hex mesh, exact predicates, boundary facets, run limits,
# parallel loops: what every other layer builds on.
tetopt_mesh_layer(core PUBLIC tetopt_quality tetopt_minimax Eigen3::Eigen PRIVATE Boost::boost)
if(TETOPT_BUILD_FUZZ)
  # libFuzzer's coverage guidance: the mesh builders the readers feed.
  set_source_files_properties(tet_mesh.cpp hex_mesh.cpp PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
# OpenMP runs the colours of parallel smoothing (parallel_for.cpp, the only
# file with a pragma). GCC's libgomp comes with the compiler; without
# OpenMP (e.g. clang without libomp) everything runs on one thread.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(tetopt_mesh_core PRIVATE OpenMP::OpenMP_CXX)
  set(TETOPT_USE_OPENMP ON PARENT_SCOPE)
else()
  set(TETOPT_USE_OPENMP OFF PARENT_SCOPE)
endif()
