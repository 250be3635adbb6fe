# Examples: small programs that show the API in a few lines.
add_executable(custom_quality custom_quality.cpp)
target_link_libraries(custom_quality PRIVATE tetopt_mesh tetopt_quality tetopt_minimax)
add_executable(example_minimax_hello minimax_hello.cpp)
target_link_libraries(example_minimax_hello PRIVATE tetopt_minimax)
add_executable(custom_reconnect custom_reconnect.cpp)
target_link_libraries(custom_reconnect PRIVATE tetopt_mesh)
add_test(NAME example:custom_reconnect_raises_its_measure COMMAND custom_reconnect)
add_test(NAME example:custom_quality_raises_its_measure COMMAND custom_quality)
# The three points' smallest enclosing circle is their circumcircle: centre
# (2, 1), squared radius 5 (each point is at distance^2 5 from it).
add_test(NAME example:minimax_hello_finds_the_circumcentre COMMAND example_minimax_hello)
set_tests_properties(example:minimax_hello_finds_the_circumcentre PROPERTIES
                     PASS_REGULAR_EXPRESSION "center \\(2\\.000000, 1\\.000000\\), radius\\^2 5\\.000000")
# The Python example (python/): improves rand1 with each objective and plots
# the histograms (scripts/setup.sh installs matplotlib, so CI draws them).
if(TARGET _tetopt)
  add_test(NAME example:python_compare_objectives
           COMMAND ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/compare_objectives.py
                   -o ${CMAKE_CURRENT_BINARY_DIR}/compare_objectives.png --passes 2)
  set_tests_properties(example:python_compare_objectives PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    PASS_REGULAR_EXPRESSION "maxmin-sine .*wrote .*compare_objectives\\.png")
endif()
