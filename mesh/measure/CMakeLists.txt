# Quality measured over whole meshes: the paper's dihedral angle report, the
# hex scaled-Jacobian report, the floor of tets no smoother can move.
tetopt_mesh_layer(measure PUBLIC tetopt_mesh_core PRIVATE nlohmann_json::nlohmann_json)
