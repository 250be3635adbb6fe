# Vertex smoothing: the element traits, the per-vertex smoothers, the
# colouring, the schedule and global smoothing. smooth_ceres.cpp and
# global_smooth.cpp are the only files that include Ceres; the library is static, so consumers need Ceres as well
# (find_dependency in cmake/tetoptConfig.cmake.in).
tetopt_mesh_layer(smooth PUBLIC tetopt_mesh_measure tetopt_mesh_core PRIVATE Ceres::ceres)
