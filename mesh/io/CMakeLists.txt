# Readers and writers of every format, and the atomic file writer. Knows
# nothing of swapping or smoothing.
tetopt_mesh_layer(io PUBLIC tetopt_mesh_core)
if(TETOPT_BUILD_FUZZ)
  # libFuzzer's coverage guidance: the readers.
  set_source_files_properties(io_gmsh.cpp io_medit.cpp io_tetgen.cpp io_vtk.cpp io_vtu.cpp mesh_io.cpp
                              text_reader.cpp vtk_cells.cpp
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
