# libFuzzer targets, one per mesh reader (TETOPT_BUILD_FUZZ=ON, clang only;
# run them with scripts/fuzz.sh). The library is built with ASan + UBSan by
# the top-level CMakeLists.txt, its readers with coverage instrumentation by
# mesh/CMakeLists.txt.
foreach(format medit gmsh vtk vtu tetgen)
  add_executable(fuzz_${format} fuzz_${format}.cpp)
  target_link_libraries(fuzz_${format} PRIVATE tetopt_mesh)
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
