# tests of mesh/io/
# Replaces the global operator new, so it is its own executable.
tetopt_add_test(test_claimed_counts SOURCES test_claimed_counts.cpp LIBS tetopt_mesh_io tetopt_mesh_core)
tetopt_add_test(test_io SOURCES test_io.cpp LIBS tetopt_mesh_io tetopt_mesh_core)
tetopt_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS tetopt_mesh_io tetopt_mesh_core)
