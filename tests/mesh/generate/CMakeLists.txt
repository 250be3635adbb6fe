# tests of mesh/generate/
tetopt_add_test(test_random_mesh SOURCES test_random_mesh.cpp LIBS tetopt_mesh_generate tetopt_mesh_measure)
