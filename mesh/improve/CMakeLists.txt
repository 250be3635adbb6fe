# The whole pipeline of `tetopt improve`: swap, smooth, cycles, never worse.
tetopt_mesh_layer(improve PUBLIC tetopt_mesh_reconnect tetopt_mesh_swap tetopt_mesh_smooth tetopt_mesh_measure tetopt_mesh_core)
