// The _tetopt extension module; the package python/tetopt/ wraps it.
#include <pybind11/pybind11.h>

#include "mesh/core/error.h"
#include "python/bindings.h"

PYBIND11_MODULE(_tetopt, m) {
  m.doc() = "tetopt's C++ core: meshes, improve and the minimax solver (use the tetopt package)";
  // tetopt::Error carries the CLI's one-line messages; as a ValueError
  // subclass it is caught by `except ValueError`.
  pybind11::register_exception<tetopt::Error>(m, "Error", PyExc_ValueError);
  tetopt::python::BindMeshes(m);
  tetopt::python::BindImprove(m);
  tetopt::python::BindMinimax(m);
}
