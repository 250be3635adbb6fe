# `tetopt study`: the paper's experiments, their tables beside the paper's,
# SVG histograms and the HTML report.
tetopt_mesh_layer(report PUBLIC tetopt_mesh_improve tetopt_mesh_swap tetopt_mesh_smooth tetopt_mesh_measure tetopt_mesh_core
                  PRIVATE tetopt_mesh_io nlohmann_json::nlohmann_json)
# The paper's tables (docs/reference/*.csv), compiled in as string literals
# (paper_reference.h), so reports need no file at run time.
file(READ ${PROJECT_SOURCE_DIR}/docs/reference/paper-tables.csv TETOPT_PAPER_TABLES_CSV)
file(READ ${PROJECT_SOURCE_DIR}/docs/reference/paper-timings.csv TETOPT_PAPER_TIMINGS_CSV)
configure_file(paper_reference_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/paper_reference_data.cpp @ONLY)
target_sources(tetopt_mesh_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/paper_reference_data.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/docs/reference/paper-tables.csv ${PROJECT_SOURCE_DIR}/docs/reference/paper-timings.csv)
