# Examples: small programs that show the API in a few lines.
add_executable(custom_quality custom_quality.cpp)
target_link_libraries(custom_quality PRIVATE tetopt_mesh tetopt_quality tetopt_minimax)
add_executable(example_minimax_hello minimax_hello.cpp)
target_link_libraries(example_minimax_hello PRIVATE tetopt_minimax)
add_executable(custom_reconnect custom_reconnect.cpp)
target_link_libraries(custom_reconnect PRIVATE tetopt_mesh)
add_test(NAME example:custom_reconnect_raises_its_measure COMMAND custom_reconnect)
add_test(NAME example:custom_quality_raises_its_measure COMMAND custom_quality)
