# tests of mesh/generate/
tetopt_add_test(test_random_mesh SOURCES test_random_mesh.cpp LIBS tetopt_mesh_generate tetopt_mesh_measure)
tetopt_add_test(test_point_location SOURCES test_point_location.cpp LIBS tetopt_mesh_generate tetopt_mesh_core)
