# tests of mesh/report/
tetopt_add_test(test_study SOURCES test_study.cpp LIBS tetopt_mesh_report tetopt_mesh_generate tetopt_mesh_core)
tetopt_add_test(test_histogram_svg SOURCES test_histogram_svg.cpp LIBS tetopt_mesh_report tetopt_mesh_io)
