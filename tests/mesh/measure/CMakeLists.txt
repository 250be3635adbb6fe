# tests of mesh/measure/
tetopt_add_test(test_quality_report SOURCES test_quality_report.cpp LIBS tetopt_mesh_generate tetopt_mesh_measure nlohmann_json::nlohmann_json)
