# tests of mesh/improve/
tetopt_add_test(test_improve SOURCES test_improve.cpp LIBS tetopt_mesh_improve tetopt_mesh_generate tetopt_mesh_core)
tetopt_add_test(test_never_worse SOURCES test_never_worse.cpp LIBS tetopt_mesh_improve tetopt_mesh_generate tetopt_mesh_io tetopt_mesh_core)
tetopt_add_test(test_placement SOURCES test_placement.cpp LIBS tetopt_mesh_improve tetopt_mesh_generate)
tetopt_add_test(test_properties SOURCES test_properties.cpp LIBS tetopt_mesh_smooth tetopt_mesh_swap tetopt_mesh_generate tetopt_mesh_core)
tetopt_add_test(test_run_limits SOURCES test_run_limits.cpp LIBS tetopt_mesh_smooth tetopt_mesh_swap tetopt_mesh_generate tetopt_mesh_core)
tetopt_add_test(test_lookahead SOURCES test_lookahead.cpp LIBS tetopt_mesh_improve tetopt_mesh_generate tetopt_mesh_io tetopt_mesh_core)
# A seed count of 0 would check nothing: the property tests refuse it.
add_test(NAME test_properties:a_zero_seed_count_is_refused
         COMMAND test_properties "every swap option keeps the guarantees on generated meshes")
set_tests_properties(test_properties:a_zero_seed_count_is_refused PROPERTIES
                     ENVIRONMENT TETOPT_PROPERTY_SEEDS=0
                     PASS_REGULAR_EXPRESSION "REQUIRE\\( seeds >= 1 \\)[^\n]*\n[^\n]*\n[^\n]*0 >= 1")
