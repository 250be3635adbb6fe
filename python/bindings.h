// The pieces of the _tetopt extension module (python/tetopt/ is the
// package around it). Each Bind* adds one concern to the module.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

#include "mesh/core/hex_mesh.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt::python {

/// A tet mesh as Python holds it: the mesh, what Build reported, and the
/// file it came from (empty if it was made from arrays).
struct PyTetMesh {
  TetMesh mesh;
  BuildReport build;
  std::string source;
};

/// A hex mesh as Python holds it.
struct PyHexMesh {
  HexMesh mesh;
  std::string source;
};

/// Mesh, HexMesh, read, write and quality.
void BindMeshes(pybind11::module_& m);
/// improve and the list of its options.
void BindImprove(pybind11::module_& m);
/// minimize_max over the minimax solver.
void BindMinimax(pybind11::module_& m);

}  // namespace tetopt::python
