# The mesh library, in layers: one static library per folder, each linking
# only the layers below it (docs/ARCHITECTURE.md has the picture;
# scripts/check_layers.sh checks every include against the same order):
#
#   core                      TetMesh, HexMesh, exact predicates, facets, limits
#   io  measure  generate     file formats | quality reports | random meshes
#   swap  smooth              face swapping | vertex smoothing
#   reconnect                 edge removal, multi-face removal (on swap's context)
#   improve                   the swap-then-smooth pipeline, the quality schedule
#   report                    the study, its tables, histograms and HTML
#
# tetopt_mesh (tetopt::mesh) is all of them, for applications.

# tetopt_mesh_layer(NAME [PUBLIC libs...] [PRIVATE libs...]): the static
# library tetopt_mesh_NAME (tetopt::mesh_NAME) from this folder's sources.
function(tetopt_mesh_layer name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(tetopt_mesh_${name} STATIC ${sources})
  add_library(tetopt::mesh_${name} ALIAS tetopt_mesh_${name})
  set_target_properties(tetopt_mesh_${name} PROPERTIES EXPORT_NAME mesh_${name})
  target_include_directories(tetopt_mesh_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tetopt>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tetopt_mesh_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  set_property(GLOBAL APPEND PROPERTY TETOPT_MESH_LAYERS tetopt_mesh_${name})
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(measure)
add_subdirectory(generate)
add_subdirectory(swap)
add_subdirectory(reconnect)
add_subdirectory(smooth)
add_subdirectory(improve)
add_subdirectory(report)
set(TETOPT_USE_OPENMP ${TETOPT_USE_OPENMP} PARENT_SCOPE)

get_property(layers GLOBAL PROPERTY TETOPT_MESH_LAYERS)
add_library(tetopt_mesh INTERFACE)
add_library(tetopt::mesh ALIAS tetopt_mesh)
set_target_properties(tetopt_mesh PROPERTIES EXPORT_NAME mesh)
target_link_libraries(tetopt_mesh INTERFACE ${layers})
