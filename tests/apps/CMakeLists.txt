# tests for apps/ (see tests/CMakeLists.txt for tetopt_add_test)
tetopt_add_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json Eigen3::Eigen Boost::boost)
target_compile_definitions(test_cli PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli tetopt)
tetopt_add_test(test_cli_smooth SOURCES test_cli_smooth.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_smooth PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli_smooth tetopt)
tetopt_add_test(test_cli_study SOURCES test_cli_study.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_study PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli_study tetopt)
# The stand-alone HTML report renders in headless Chromium. Without the
# chromium package it fails under CI=true and skips (exit 77) only locally.
add_test(NAME study:html_renders_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_html_chromium.sh $<TARGET_FILE:tetopt>
                 ${CMAKE_CURRENT_BINARY_DIR}/study_html)
set_tests_properties(study:html_renders_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
tetopt_add_test(test_cli_hex SOURCES test_cli_hex.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_hex PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli_hex tetopt)
# Peak memory per tet of the whole pipeline (issue 8); needs /usr/bin/time (package time).
add_test(NAME cli:memory_per_tet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/memory_check.sh $<TARGET_FILE:tetopt>
                 ${CMAKE_CURRENT_BINARY_DIR}/memory_check)
# AddressSanitizer's shadow memory and redzones make the figure meaningless.
if(TETOPT_SANITIZE)
  set_tests_properties(cli:memory_per_tet PROPERTIES DISABLED TRUE)
endif()
tetopt_add_test(test_cli_limits SOURCES test_cli_limits.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_limits PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli_limits tetopt)
# A missing chromium fails CI and skips loudly elsewhere; a crashing improve
# fails the memory check.
add_test(NAME cli:missing_tools_and_crashes_fail
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/missing_tool_test.sh $<TARGET_FILE:tetopt>
                 ${CMAKE_CURRENT_BINARY_DIR}/missing_tool)
tetopt_add_test(test_cli_flags SOURCES test_cli_flags.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_flags PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli_flags tetopt)
tetopt_add_test(test_cli_stages SOURCES test_cli_stages.cpp LIBS nlohmann_json::nlohmann_json tetopt_mesh_io tetopt_mesh_core)
target_compile_definitions(test_cli_stages PRIVATE TETOPT_EXE="$<TARGET_FILE:tetopt>")
add_dependencies(test_cli_stages tetopt)
