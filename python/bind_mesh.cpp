// tetopt.Mesh and tetopt.HexMesh from NumPy arrays, their arrays back,
// read, write and quality.
//
// Arrays in: float64 points and int64 (or int32) cells are read in place
// through their strides and copied once, into the MeshData that Build then
// takes by move. Other numeric dtypes are converted first. Arrays out are
// new arrays (copies): the mesh owns its storage, and improve changes the
// number of tets.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "mesh/generate/random_mesh.h"
#include "mesh/io/mesh_io.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/measure/quality_report.h"
#include "python/bindings.h"

namespace tetopt::python {
namespace {

namespace py = pybind11;

std::string ShapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string DtypeText(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// obj as an array of `cols` columns (cols 0: one dimension) whose dtype kind
// is one of `kinds` ("f" floating, "iu" integer); ValueError otherwise.
py::array CheckedArray(py::handle obj, const char* name, int cols, const char* kinds) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::value_error(std::string(name) + " must be an array, got " + py::str(py::type::of(obj)).cast<std::string>());
  const char kind = a.dtype().kind();
  if (std::string(kinds).find(kind) == std::string::npos || kind == 'b')
    throw py::value_error(std::string(name) + " must be " + (kinds[0] == 'f' ? "a floating-point" : "an integer") +
                          " array, got dtype " + DtypeText(a));
  const bool ok = cols == 0 ? a.ndim() == 1 : a.ndim() == 2 && a.shape(1) == cols;
  if (!ok)
    throw py::value_error(std::string(name) + " must have shape " +
                          (cols == 0 ? std::string("(n,)") : "(n, " + std::to_string(cols) + ")") + ", got " +
                          ShapeText(a));
  return a;
}

std::vector<Eigen::Vector3d> ReadPoints(py::handle obj) {
  const py::array a = CheckedArray(obj, "points", 3, "fiu");
  const auto d = py::array_t<double, py::array::forcecast>::ensure(a);  // no copy for float64
  const auto r = d.unchecked<2>();
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) points[i] = Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2));
  return points;
}

// Rows of K vertex indices, each checked against the number of points.
template <std::size_t K, typename Int>
std::vector<std::array<Index, K>> ReadCellsAs(const py::array& a, const char* name, std::int64_t num_points) {
  const auto d = py::array_t<Int, py::array::forcecast>::ensure(a);
  const auto r = d.template unchecked<2>();
  std::vector<std::array<Index, K>> cells(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    for (std::size_t k = 0; k < K; ++k) {
      const auto v = static_cast<std::int64_t>(r(i, k));
      if (v < 0 || v >= num_points)
        throw py::value_error(std::string(name) + "[" + std::to_string(i) + ", " + std::to_string(k) + "] = " +
                              std::to_string(v) + " is out of range: there are " + std::to_string(num_points) +
                              " points (indices are 0-based)");
      cells[i][k] = static_cast<Index>(v);
    }
  }
  return cells;
}

template <std::size_t K>
std::vector<std::array<Index, K>> ReadCells(py::handle obj, const char* name, std::int64_t num_points) {
  const py::array a = CheckedArray(obj, name, K, "iu");
  if (a.dtype().kind() == 'i' && a.itemsize() == 4) return ReadCellsAs<K, std::int32_t>(a, name, num_points);
  return ReadCellsAs<K, std::int64_t>(a, name, num_points);
}

// An optional 1-D integer array of `expected` entries (empty if None).
std::vector<int> ReadTags(py::handle obj, const char* name, std::size_t expected) {
  if (obj.is_none()) return {};
  const py::array a = CheckedArray(obj, name, 0, "iu");
  if (static_cast<std::size_t>(a.shape(0)) != expected)
    throw py::value_error(std::string(name) + " must have " + std::to_string(expected) + " entries, got " +
                          std::to_string(a.shape(0)));
  const auto d = py::array_t<std::int64_t, py::array::forcecast>::ensure(a);
  const auto r = d.unchecked<1>();
  std::vector<int> tags(expected);
  for (py::ssize_t i = 0; i < r.shape(0); ++i) tags[i] = static_cast<int>(r(i));
  return tags;
}

template <typename Tagged, std::size_t K>
std::vector<Tagged> ReadTaggedFaces(py::handle faces, py::handle tags, const char* name, const char* tag_name,
                                    std::int64_t num_points) {
  if (faces.is_none()) {
    if (!tags.is_none()) throw py::value_error(std::string(tag_name) + " given without " + name);
    return {};
  }
  const auto v = ReadCells<K>(faces, name, num_points);
  const std::vector<int> t = ReadTags(tags, tag_name, v.size());
  std::vector<Tagged> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = {v[i], t.empty() ? 0 : t[i]};
  return out;
}

template <typename T>
py::array_t<T> Array2(std::size_t rows, std::size_t cols) {
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

py::array_t<double> PointsArray(const std::vector<Eigen::Vector3d>& points) {
  auto a = Array2<double>(points.size(), 3);
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) w(i, k) = points[i][k];
  return a;
}

template <std::size_t K, typename Rows>
py::array_t<std::int64_t> IndexArray(const Rows& rows) {
  auto a = Array2<std::int64_t>(rows.size(), K);
  auto w = a.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < K; ++k) w(i, k) = rows[i][k];
  return a;
}

py::array_t<std::int64_t> TagArray(const std::vector<int>& tags) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(tags.size()));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < tags.size(); ++i) w(i) = tags[i];
  return a;
}

// Live tets in slot order, as the writers write them.
std::vector<Tet> LiveTets(const TetMesh& mesh) {
  std::vector<Tet> tets;
  tets.reserve(mesh.NumTets());
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)
    if (mesh.IsLive(t)) tets.push_back(mesh.TetVertices(t));
  return tets;
}

std::vector<int> LiveRegions(const TetMesh& mesh) {
  std::vector<int> regions;
  regions.reserve(mesh.NumTets());
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)
    if (mesh.IsLive(t)) regions.push_back(mesh.Region(t));
  return regions;
}

template <typename M>
std::vector<int> VertexTags(const M& mesh) {
  std::vector<int> tags(mesh.NumVertices());
  for (Index v = 0; v < mesh.NumVertices(); ++v) tags[v] = mesh.VertexTag(v);
  return tags;
}

py::object JsonToPython(const std::string& json) { return py::module_::import("json").attr("loads")(json); }

py::object Wrap(AnyMesh any, const std::string& path) {
  if (any.kind == ElementKind::kHex) return py::cast(PyHexMesh{std::move(any.hexes), path});
  return py::cast(PyTetMesh{std::move(any.tets), any.tet_report, path});
}

}  // namespace

void BindMeshes(py::module_& m) {
  py::class_<PyTetMesh>(m, "Mesh",
                        "A valid tetrahedral mesh: positively oriented tets (an all-negative input is flipped), "
                        "its boundary faces and tags. Array properties return new arrays (copies).")
      .def(py::init([](py::handle points, py::handle tets, py::handle boundary_faces, py::handle boundary_tags,
                       py::handle region_tags, py::handle vertex_tags) {
             MeshData data;
             data.points = ReadPoints(points);
             const auto n = static_cast<std::int64_t>(data.points.size());
             data.tets = ReadCells<4>(tets, "tets", n);
             data.regions = ReadTags(region_tags, "region_tags", data.tets.size());
             data.vertex_tags = ReadTags(vertex_tags, "vertex_tags", data.points.size());
             data.triangles =
                 ReadTaggedFaces<TaggedTriangle, 3>(boundary_faces, boundary_tags, "boundary_faces", "boundary_tags", n);
             PyTetMesh out;
             out.mesh = TetMesh::Build(std::move(data), &out.build);
             return out;
           }),
           py::arg("points"), py::arg("tets"), py::arg("boundary_faces") = py::none(),
           py::arg("boundary_tags") = py::none(), py::arg("region_tags") = py::none(),
           py::arg("vertex_tags") = py::none(),
           "points (n, 3) floating, tets (m, 4) integer, 0-based; optional tagged boundary triangles "
           "(k, 3) with tags (k,), region tags (m,) and vertex tags (n,). Validated as files are: "
           "ValueError names the first bad element.")
      .def_property_readonly("points", [](const PyTetMesh& p) { return PointsArray(p.mesh.Points()); },
                             "(n, 3) float64 coordinates (a copy)")
      .def_property_readonly("tets", [](const PyTetMesh& p) { return IndexArray<4>(LiveTets(p.mesh)); },
                             "(m, 4) int64 vertex indices, positively oriented (a copy)")
      .def_property_readonly("region_tags", [](const PyTetMesh& p) { return TagArray(LiveRegions(p.mesh)); },
                             "(m,) int64 region tag of each tet (a copy)")
      .def_property_readonly("vertex_tags", [](const PyTetMesh& p) { return TagArray(VertexTags(p.mesh)); },
                             "(n,) int64 vertex tags (a copy)")
      .def_property_readonly(
          "boundary_faces",
          [](const PyTetMesh& p) {
            std::vector<Triangle> faces(p.mesh.NumBoundaryFaces());
            for (Index b = 0; b < p.mesh.NumBoundaryFaces(); ++b) {
              const FaceRef f = p.mesh.Boundary(b).face;
              faces[b] = p.mesh.FaceVertices(FaceTet(f), FaceCorner(f));
            }
            return IndexArray<3>(faces);
          },
          "(k, 3) int64 boundary triangles, outward normals by the right-hand rule (a copy)")
      .def_property_readonly(
          "boundary_tags",
          [](const PyTetMesh& p) {
            std::vector<int> tags(p.mesh.NumBoundaryFaces());
            for (Index b = 0; b < p.mesh.NumBoundaryFaces(); ++b) tags[b] = p.mesh.Boundary(b).tag;
            return TagArray(tags);
          },
          "(k,) int64 tag of each boundary triangle (0 where the input had none)")
      .def_property_readonly("flipped", [](const PyTetMesh& p) { return p.build.flipped_all; },
                             "True if every input tet was negatively oriented and all were flipped")
      .def_property_readonly("source", [](const PyTetMesh& p) { return p.source; },
                             "The file the mesh was read from ('' if made from arrays)")
      .def_property_readonly("num_points", [](const PyTetMesh& p) { return p.mesh.NumVertices(); })
      .def_property_readonly("num_tets", [](const PyTetMesh& p) { return p.mesh.NumTets(); })
      .def("copy", [](const PyTetMesh& p) { return p; }, "An independent copy")
      .def("__repr__", [](const PyTetMesh& p) {
        return "tetopt.Mesh(" + std::to_string(p.mesh.NumVertices()) + " points, " +
               std::to_string(p.mesh.NumTets()) + " tets)";
      });

  py::class_<PyHexMesh>(m, "HexMesh", "A valid hexahedral mesh (VTK corner order). Array properties are copies.")
      .def(py::init([](py::handle points, py::handle hexes, py::handle boundary_quads, py::handle boundary_tags,
                       py::handle region_tags, py::handle vertex_tags) {
             MeshData data;
             data.points = ReadPoints(points);
             const auto n = static_cast<std::int64_t>(data.points.size());
             data.hexes = ReadCells<8>(hexes, "hexes", n);
             data.hex_regions = ReadTags(region_tags, "region_tags", data.hexes.size());
             data.vertex_tags = ReadTags(vertex_tags, "vertex_tags", data.points.size());
             data.quads = ReadTaggedFaces<TaggedQuad, 4>(boundary_quads, boundary_tags, "boundary_quads",
                                                         "boundary_tags", n);
             return PyHexMesh{HexMesh::Build(std::move(data)), ""};
           }),
           py::arg("points"), py::arg("hexes"), py::arg("boundary_quads") = py::none(),
           py::arg("boundary_tags") = py::none(), py::arg("region_tags") = py::none(),
           py::arg("vertex_tags") = py::none(),
           "points (n, 3) floating, hexes (m, 8) integer in VTK order, 0-based; validated as files are.")
      .def_property_readonly("points", [](const PyHexMesh& p) { return PointsArray(p.mesh.Points()); })
      .def_property_readonly("hexes",
                             [](const PyHexMesh& p) {
                               std::vector<HexCell> cells(p.mesh.NumHexes());
                               for (Index h = 0; h < p.mesh.NumHexes(); ++h) cells[h] = p.mesh.HexVertices(h);
                               return IndexArray<8>(cells);
                             })
      .def_property_readonly("region_tags",
                             [](const PyHexMesh& p) {
                               std::vector<int> tags(p.mesh.NumHexes());
                               for (Index h = 0; h < p.mesh.NumHexes(); ++h) tags[h] = p.mesh.Region(h);
                               return TagArray(tags);
                             })
      .def_property_readonly("vertex_tags", [](const PyHexMesh& p) { return TagArray(VertexTags(p.mesh)); })
      .def_property_readonly("boundary_quads",
                             [](const PyHexMesh& p) {
                               std::vector<Quad> quads;
                               for (const TaggedQuad& q : p.mesh.BoundaryQuads()) quads.push_back(q.v);
                               return IndexArray<4>(quads);
                             })
      .def_property_readonly("boundary_tags",
                             [](const PyHexMesh& p) {
                               std::vector<int> tags;
                               for (const TaggedQuad& q : p.mesh.BoundaryQuads()) tags.push_back(q.tag);
                               return TagArray(tags);
                             })
      .def_property_readonly("source", [](const PyHexMesh& p) { return p.source; })
      .def_property_readonly("num_points", [](const PyHexMesh& p) { return p.mesh.NumVertices(); })
      .def_property_readonly("num_hexes", [](const PyHexMesh& p) { return p.mesh.NumHexes(); })
      .def("copy", [](const PyHexMesh& p) { return p; }, "An independent copy")
      .def("__repr__", [](const PyHexMesh& p) {
        return "tetopt.HexMesh(" + std::to_string(p.mesh.NumVertices()) + " points, " +
               std::to_string(p.mesh.NumHexes()) + " hexes)";
      });

  m.def(
      "read",
      [](const std::string& path, std::optional<std::string> element) {
        std::optional<ElementKind> kind;
        if (element) {
          ElementKind k;
          if (!FromString(*element, &k)) throw py::value_error("element must be 'tet' or 'hex', got '" + *element + "'");
          kind = k;
        }
        AnyMesh any;
        {
          py::gil_scoped_release release;
          any = ReadAnyMesh(path, kind);
        }
        return Wrap(std::move(any), path);
      },
      py::arg("path"), py::arg("element") = py::none(),
      "Reads any format the CLI reads (.mesh .msh .vtk .vtu .node/.ele); a Mesh or a HexMesh. "
      "Errors raise tetopt.Error (a ValueError) with the CLI's message.");
  m.def(
      "generate",
      [](const std::string& kind, std::uint64_t seed, std::int64_t points, double snap) {
        RandomMeshOptions o;
        if (!FromString(kind, &o.kind)) throw py::value_error("unknown mesh kind '" + kind + "' (rand1, rand2, uniform)");
        if (points != 0 && points < 8) throw py::value_error("points must be at least 8 (the cube's corners), or 0");
        if (!(snap >= 0.0)) throw py::value_error("snap must be >= 0");
        o.seed = seed;
        o.num_points = points;
        o.snap_fraction = snap;
        PyTetMesh out;
        {
          py::gil_scoped_release release;
          out.mesh = GenerateRandomMesh(o);
        }
        return out;
      },
      py::arg("kind") = "rand1", py::arg("seed") = 1, py::arg("points") = 0, py::arg("snap") = 0.0,
      "The paper's random meshes of the unit cube, as `tetopt generate`: rand1 (uniform points), rand2 "
      "(clustered), uniform; points 0 and snap 0 are the paper's values.");
  m.def(
      "write",
      [](const PyTetMesh& p, const std::string& path, bool gmsh22) {
        py::gil_scoped_release release;
        WriteMesh(p.mesh, path, WriteOptions{gmsh22, {}});
      },
      py::arg("mesh"), py::arg("path"), py::arg("gmsh22") = false,
      "Writes a mesh atomically (a temporary file, then a rename); the format is the extension's.");
  m.def(
      "write",
      [](const PyHexMesh& p, const std::string& path, bool gmsh22) {
        py::gil_scoped_release release;
        WriteMesh(p.mesh, path, WriteOptions{gmsh22, {}});
      },
      py::arg("mesh"), py::arg("path"), py::arg("gmsh22") = false);
  m.def(
      "quality",
      [](const PyTetMesh& p, int threads) {
        if (threads < 1) throw py::value_error("threads must be >= 1");
        std::string json;
        {
          py::gil_scoped_release release;
          json = QualityReportJson(ComputeQualityReport(p.mesh, threads));
        }
        return JsonToPython(json);
      },
      py::arg("mesh"), py::arg("threads") = 1,
      "The quality report as a dict, with the keys of `tetopt quality --json` (angles in degrees).");
  m.def(
      "quality",
      [](const PyHexMesh& p, int) {
        std::string json;
        {
          py::gil_scoped_release release;
          json = QualityReportJson(ComputeQualityReport(p.mesh));
        }
        return JsonToPython(json);
      },
      py::arg("mesh"), py::arg("threads") = 1);
}

}  // namespace tetopt::python
