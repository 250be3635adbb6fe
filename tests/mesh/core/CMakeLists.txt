# tests of mesh/core/
tetopt_add_test(test_degenerate SOURCES test_degenerate.cpp LIBS tetopt_mesh_swap tetopt_mesh_measure tetopt_mesh_io tetopt_mesh_core Boost::boost)
tetopt_add_test(test_expansion SOURCES test_expansion.cpp LIBS tetopt_mesh_core Boost::boost)
tetopt_add_test(test_predicates SOURCES test_predicates.cpp LIBS tetopt_mesh_core Boost::boost)
tetopt_add_test(test_tet_mesh SOURCES test_tet_mesh.cpp LIBS tetopt_mesh_generate tetopt_mesh_core)
