"""Conversion to and from meshio.Mesh: tet or hex cells, boundary
triangles or quads, and their tags (cell data "tag", as tetopt's VTK files
name it, and "medit:ref"; on reading also gmsh:physical, CellEntityIds and
tetgen:ref)."""
import numpy as _np

from ._tetopt import HexMesh, Mesh

_TAG_KEYS = ("tag", "medit:ref", "gmsh:physical", "CellEntityIds", "tetgen:ref")
_POINT_TAG_KEYS = ("vertex_tag", "medit:ref")


def _block_tags(mm, k):
    for key in _TAG_KEYS:
        data = mm.cell_data.get(key)
        if data is not None and k < len(data):
            return _np.asarray(data[k]).reshape(-1)
    return None


def _stack(parts, cols):
    return _np.concatenate(parts).reshape(-1, cols) if parts else None


def from_meshio(mm):
    """A Mesh (or HexMesh, if the cells are hexahedra) from a meshio.Mesh."""
    points = _np.asarray(mm.points, dtype=_np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"meshio mesh: points must have shape (n, 3), got {points.shape}")
    cells = {"tetra": [], "hexahedron": [], "triangle": [], "quad": []}
    tags = {name: [] for name in cells}
    for k, block in enumerate(mm.cells):
        if block.type not in cells:
            continue
        data = _np.asarray(block.data)
        cells[block.type].append(data)
        t = _block_tags(mm, k)
        tags[block.type].append(t if t is not None else _np.zeros(len(data), dtype=_np.int64))
    vertex_tags = None
    for key in _POINT_TAG_KEYS:
        if key in mm.point_data:
            vertex_tags = _np.asarray(mm.point_data[key]).reshape(-1)
            break
    if cells["tetra"] and cells["hexahedron"]:
        raise ValueError("meshio mesh holds tets and hexes; tetopt meshes hold one element type")
    if cells["hexahedron"]:
        return HexMesh(points, _stack(cells["hexahedron"], 8), boundary_quads=_stack(cells["quad"], 4),
                       boundary_tags=_np.concatenate(tags["quad"]) if tags["quad"] else None,
                       region_tags=_np.concatenate(tags["hexahedron"]), vertex_tags=vertex_tags)
    if not cells["tetra"]:
        raise ValueError("meshio mesh has no tetra or hexahedron cells")
    return Mesh(points, _stack(cells["tetra"], 4), boundary_faces=_stack(cells["triangle"], 3),
                boundary_tags=_np.concatenate(tags["triangle"]) if tags["triangle"] else None,
                region_tags=_np.concatenate(tags["tetra"]), vertex_tags=vertex_tags)


def to_meshio(mesh):
    """A meshio.Mesh of the mesh: boundary faces and cells, with their tags."""
    import meshio

    if isinstance(mesh, HexMesh):
        blocks = [("quad", mesh.boundary_quads), ("hexahedron", mesh.hexes)]
        tags = [mesh.boundary_tags, mesh.region_tags]
    else:
        blocks = [("triangle", mesh.boundary_faces), ("tetra", mesh.tets)]
        tags = [mesh.boundary_tags, mesh.region_tags]
    return meshio.Mesh(mesh.points, blocks, cell_data={"tag": tags},
                       point_data={"vertex_tag": mesh.vertex_tags})
