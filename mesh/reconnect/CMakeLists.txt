# Reconnection beyond face swaps: edge removal, multi-face removal and the
# worst-first pass that applies them (Klingner and Shewchuk's operations).
tetopt_mesh_layer(reconnect PUBLIC tetopt_mesh_swap tetopt_mesh_core)
