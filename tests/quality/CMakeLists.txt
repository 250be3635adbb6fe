# tests for quality/ (see tests/CMakeLists.txt for tetopt_add_test)
tetopt_add_test(test_quality
  SOURCES atan2_upper_test.cpp tet_dihedral_test.cpp tet_aspect_test.cpp criterion_test.cpp vertex_patch_test.cpp
          hex_test.cpp patch_solve_test.cpp mean_ratio_test.cpp
  LIBS tetopt_quality)
