# The paper's random meshes, point location, hex grids.
tetopt_mesh_layer(generate PUBLIC tetopt_mesh_core)
