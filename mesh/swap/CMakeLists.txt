# Face swapping: classification, flips, criteria, constraints, the driver.
tetopt_mesh_layer(swap PUBLIC tetopt_mesh_core PRIVATE tetopt_mesh_measure nlohmann_json::nlohmann_json)
