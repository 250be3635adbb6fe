# tests for minimax/ (see tests/CMakeLists.txt for tetopt_add_test)

# Known answers, the min-norm QP, and solver behaviour.
tetopt_add_test(test_minimax
  SOURCES known_answers_test.cpp min_norm_hull_test.cpp solver_test.cpp
  LIBS tetopt_minimax)

# No heap allocation in a warmed-up solve. Eigen's runtime check needs its
# assertions, so NDEBUG is dropped for this one target; it replaces the
# global operator new, so it is its own executable.
tetopt_add_test(test_minimax_alloc
  SOURCES no_allocation_test.cpp
  LIBS tetopt_minimax)
target_compile_definitions(test_minimax_alloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_minimax_alloc PRIVATE -UNDEBUG)

# The Ceres smooth baseline: the only test that links Ceres.
tetopt_add_test(test_minimax_ceres
  SOURCES ceres_smooth_test.cpp
  LIBS tetopt_minimax_ceres)

# The solver in an affine subspace (boundary sliding's 2-D and 1-D spaces).
tetopt_add_test(test_minimax_subspace
  SOURCES affine_subspace_test.cpp
  LIBS tetopt_minimax)

# The Luksan-Vlcek V-798 problems: gradients, quasi-Newton accuracy and cost.
tetopt_add_test(test_minimax_v798
  SOURCES luksan_vlcek_test.cpp
  LIBS tetopt_minimax)
